// `buoyscope database`: what a hydrodynamic database file holds (BEMIO .h5 or Capytaine NetCDF),
// as JSON: frequencies, directions, A(w), B(w), A(inf), X(w, beta), C, the mass matrix, the
// natural frequencies and the impulse response's back-transform check. The reader the cummins
// and froude-krylov models use (engine/hydrodb/capytaine_nc.hpp read_database).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "hydrodb/capytaine_nc.hpp"

namespace bs::app {
namespace {

nlohmann::json matrix(const Mat6& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    a.push_back(row);
  }
  return a;
}

int run(Args& args) {
  const ProgressMode pmode = progress_mode(args);
  const std::string path = args.positional("FILE");
  args.finish();
  // The progress by steps (reading, the impulse response when the file has none, its
  // back-transform check): the last two cost about the same per time and frequency sample.
  Progress progress("database", 1.0, pmode, "");
  progress.note("reading " + path);
  progress.update(0);
  hydrodb::HydroDatabase db = hydrodb::read_database(path);
  const bool make_irf = db.irf.empty();
  const double w_irf = make_irf ? 0.45 : 0.0, w_read = 0.1;
  progress.note(make_irf ? "impulse response" : "back-transform check");
  progress.update(w_read);
  if (make_irf) {
    hydrodb::impulse_response(db, kPi / (8 * db.omega.back()), 20 * 2 * kPi / db.omega.front());
    progress.note("back-transform check");
    progress.update(w_read + w_irf);
  }
  nlohmann::json j;
  j["file"] = path;
  j["rho"] = db.rho;
  j["g"] = db.g;
  j["omega_rad_s"] = db.omega;
  std::vector<double> deg;
  for (double b : db.beta) deg.push_back(b / kDegToRad);
  j["wave_direction_deg"] = deg;
  j["added_mass_inf"] = matrix(db.added_mass_inf);
  j["stiffness"] = matrix(db.stiffness);
  j["mass_matrix"] = matrix(db.mass);
  j["displaced_volume_m3"] = db.volume;
  for (int k = 0; k < db.nw(); ++k) {
    j["added_mass"].push_back(matrix(db.added_mass[k]));
    j["damping"].push_back(matrix(db.damping[k]));
  }
  for (int b = 0; b < db.nb(); ++b) {
    nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
    for (int k = 0; k < db.nw(); ++k) {
      std::vector<double> r(6), i(6);
      for (int d = 0; d < 6; ++d)
        r[d] = db.excitation[b][k](d).real(), i[d] = db.excitation[b][k](d).imag();
      re.push_back(r);
      im.push_back(i);
    }
    j["excitation_re"].push_back(re);
    j["excitation_im"].push_back(im);
  }
  std::vector<double> wn(6);
  for (int d = 0; d < 6; ++d) wn[d] = hydrodb::natural_frequency(db, d);
  j["natural_frequency_rad_s"] = wn;
  j["irf_back_transform_error"] = hydrodb::check_impulse_response(db).max_relative_error;
  progress.note("");
  progress.finish();
  std::cout << j.dump(1) << "\n";
  return 0;
}

Register reg(Command{
    "database",
    "what a hydrodynamic database file holds (BEMIO .h5 or Capytaine NetCDF), as JSON",
    "FILE",
    "Reads FILE as the cummins model does (a BEMIO .h5 file, e.g. from `buoyscope "
    "bem`, or a Capytaine NetCDF dataset) and prints its coefficients, SI, e^{+i w "
    "t}, as JSON: omega_rad_s, wave_direction_deg, added_mass and damping [w][i][j], "
    "added_mass_inf, excitation_re/_im [beta][w][i], stiffness, mass_matrix, "
    "natural_frequency_rad_s, irf_back_transform_error.\n",
    {{"--progress", "MODE",
      "auto (default: a bar on a terminal, else a line per step), bar, plain or none: the "
      "progress by steps (reading, the impulse response when FILE has none, its back-transform "
      "check), on stderr"}},
    run});

}  // namespace
}  // namespace bs::app
