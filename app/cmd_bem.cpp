// `buoyscope bem`: the frequency-domain hydrodynamic database of the scenario's own hull from
// forced weak-scatterer BIM runs, written as a WEC-Sim BEMIO HDF5 file
// (engine/studies/bem.hpp has the definitions, engine/hydrodb/bemio_h5.hpp the layout).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "hydrodb/bemio_h5.hpp"
#include "studies/bem.hpp"
#include "study_args.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Computes the database of the hull of SCENARIO ([hull]: hemisphere with freeboard or a mesh\n"
    "file, its mass properties, [hydro.bim] discretization) about the body origin at the\n"
    "calm-water equilibrium: at each frequency one forced-motion run per mode in calm water\n"
    "(x_j = A r(t) sin(w t)) gives column j of A(w) and B(w) (6x6, with A(inf)), one run with the\n"
    "hull held in regular waves per direction gives the exciting force X(w, beta) (amplitude\n"
    "and phase, crest at the origin at t = 0, e^{+i w t}) and the fixed-body mean drift force,\n"
    "and a run with the hull moving with its free-body RAO in those waves the free body's\n"
    "(near field; far field with --set hydro.bim.far_field_radius=N). Also written: the\n"
    "hydrostatic stiffness, mass matrix, free-body RAO, natural frequencies and the radiation\n"
    "impulse response K(t) from B(w) with its back-transform check. The file follows WEC-Sim's\n"
    "BEMIO layout and normalisation (A / rho, B / (rho w), X and C / (rho g), K / rho).\n"
    "--omega takes a list (2,3,4.5) or a range FROM:TO:N (N values, ends included).\n";

std::vector<double> omega_list(const std::string& s) {
  const size_t c1 = s.find(':');
  if (c1 == std::string::npos)
    return number_list("--omega", s, 0, 200, true, "a comma-separated list of rad/s in (0, 200]");
  const size_t c2 = s.find(':', c1 + 1);
  auto num = [&](const std::string& t) {
    char* end = nullptr;
    const double x = std::strtod(t.c_str(), &end);
    if (t.empty() || *end) throw InputError("--omega " + s + ": expected FROM:TO:N");
    return x;
  };
  if (c2 == std::string::npos) throw InputError("--omega " + s + ": expected FROM:TO:N");
  const double a = num(s.substr(0, c1)), b = num(s.substr(c1 + 1, c2 - c1 - 1));
  const double nd = num(s.substr(c2 + 1));
  const int n = static_cast<int>(nd);
  if (!(a > 0) || !(b > a) || b > 200 || n != nd || n < 2 || n > 1000)
    throw InputError("--omega " + s + ": need 0 < FROM < TO <= 200 rad/s and 2 <= N <= 1000");
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = a + (b - a) * i / (n - 1);
  return w;
}

std::array<bool, 6> mode_list(const std::string& s) {
  std::array<bool, 6> on{};
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) {
    int j = -1;
    for (int k = 0; k < 6; ++k)
      if (item == hydrodb::kModeNames[k]) j = k;
    if (j < 0)
      throw InputError("--modes " + s + ": '" + item +
                       "' is not one of surge, sway, heave, roll, pitch, yaw");
    on[j] = true;
  }
  return on;
}

int run(Args& args) {
  auto out = args.value("--out");
  auto omega_s = args.value("--omega");
  auto beta_s = args.value("--beta");
  auto modes_s = args.value("--modes");
  auto amp = args.number("--amplitude", 1e-6, 0.5);
  auto rot = args.number("--rotation", 1e-6, 0.5);
  auto wave = args.number("--wave-amplitude", 1e-6, 0.5);
  auto periods = args.integer("--periods", 3, 1000);
  auto fit = args.integer("--fit-periods", 1, 1000);
  auto spp = args.integer("--steps-per-period", 8, 100000);
  const bool axi = args.flag("--axisymmetric");
  const bool no_free = args.flag("--no-free-drift");
  const bool resume = args.flag("--resume");
  auto sets = args.values("--set");
  const std::string scenario = args.positional("SCENARIO.toml");
  args.finish();
  if (!out) throw InputError("bem: --out FILE.h5 is required");
  if (!omega_s) throw InputError("bem: --omega LIST (rad/s) is required");
  studies::BemRequest req;
  req.omega = omega_list(*omega_s);
  if (beta_s) {
    req.beta = number_list("--beta", *beta_s, -360, 360, false, "a list of degrees in [-360, 360]");
    for (double& b : req.beta) b *= kDegToRad;
  }
  if (modes_s) req.modes = mode_list(*modes_s);
  req.axisymmetric = axi;
  req.free_drift = !no_free;
  if (amp) req.amplitude = *amp;
  if (rot) req.rotation = *rot;
  if (wave) req.wave_amplitude = *wave;
  if (periods) req.periods = static_cast<int>(*periods);
  if (fit) req.fit_periods = static_cast<int>(*fit);
  if (spp) req.steps_per_period = static_cast<int>(*spp);
  if (req.fit_periods >= req.periods - req.ramp_periods + 1)
    throw InputError("bem: --fit-periods must leave the 2 ramp periods out of --periods");
  Scenario p = load_scenario(scenario, sets);
  const Model m = Model::build(p, scenario);
  hydrodb::HydroDatabase previous;
  if (resume && std::filesystem::exists(*out)) {
    previous = hydrodb::read_bemio(*out);
    req.previous = &previous;
    std::fprintf(stderr, "bem: resuming from %s (%d frequencies there)\n", out->c_str(),
                 previous.nw());
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](const studies::BemProgress& pr) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "bem [%d/%d] %s: %.1f s (elapsed %.0f s, about %.0f s left)\n", pr.done,
                 pr.total, pr.what.c_str(), pr.wall_s, el, el / pr.done * (pr.total - pr.done));
  };
  hydrodb::HydroDatabase db = studies::compute_database(m, req, progress);
  db.source = "buoyscope bem " + scenario;
  hydrodb::write_bemio(db, *out);
  const hydrodb::IrfCheck chk = hydrodb::check_impulse_response(db);
  std::fprintf(stderr,
               "bem: K(t) on %zu steps reproduces B(w) within %.2f %% of its largest value\n",
               db.irf_t.size(), 100 * chk.max_relative_error);
  std::cerr << "wrote " << *out << "\n";
  return 0;
}

Register reg(Command{
    "bem",
    "the hull's frequency-domain database (A, B, X, C, RAO, K(t), drift) from the BIM (BEMIO .h5)",
    "SCENARIO.toml",
    kDescription,
    {{"--out", "FILE.h5", "the database file (required; written when complete)"},
     {"--omega", "LIST|FROM:TO:N", "wave frequencies, rad/s (required)"},
     {"--beta", "LIST", "wave directions, degrees (default 0: waves along +x)"},
     {"--modes", "LIST",
      "radiation modes to force (default all six: surge,sway,heave,roll,pitch,yaw)"},
     {"--axisymmetric", "",
      "the hull is a body of revolution about z: force surge, heave and pitch only, sway and roll "
      "by symmetry, yaw zero (half the runs)"},
     {"--resume", "",
      "keep the frequencies the --out file already has (same directions); run only the rest and "
      "what those lack (the free-body drift)"},
     {"--no-free-drift", "",
      "skip the free-body drift run (the hull moving with its RAO in the waves) per frequency"},
     {"--amplitude", "A", "forced translation amplitude / hull radius (default 0.02)"},
     {"--rotation", "RAD", "forced rotation amplitude, rad (default 0.02)"},
     {"--wave-amplitude", "H", "diffraction wave amplitude / hull radius (default 0.01)"},
     {"--periods", "N", "periods per run (default 8: 2 ramp, the last fit-periods fitted)"},
     {"--fit-periods", "N", "periods fitted (default 3)"},
     {"--steps-per-period", "N",
      "time steps per period (default 100; raised to the grid's stability limit)"},
     set_option()},
    run});

}  // namespace
}  // namespace bs::app
