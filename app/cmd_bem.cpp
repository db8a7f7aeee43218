// `buoyscope bem`: the frequency-domain hydrodynamic database of the scenario's own hull from
// forced weak-scatterer BIM runs, written as a WEC-Sim BEMIO HDF5 file
// (engine/studies/bem.hpp has the definitions, engine/hydrodb/bemio_h5.hpp the layout).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/crc32.hpp"
#include "core/error.hpp"
#include "core/process.hpp"
#include "hydrodb/bemio_h5.hpp"
#include "studies/bem.hpp"
#include "study_args.hpp"
#include "sweep/mpi_runner.hpp"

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
    "(near field; far field from the linear waves on an annulus of the free surface beyond 2\n"
    "hull radii, Maruo's momentum conservation; a momentum-flux probe as well with --set\n"
    "hydro.bim.far_field_radius=N). Also written: the\n"
    "hydrostatic stiffness, mass matrix, free-body RAO, natural frequencies and the radiation\n"
    "impulse response K(t) from B(w) with its back-transform check. The file follows WEC-Sim's\n"
    "BEMIO layout and normalisation (A / rho, B / (rho w), X and C / (rho g), K / rho).\n"
    "--omega takes a list (2,3,4.5) or a range FROM:TO:N (N values, ends included).\n"
    "Each frequency's results are kept in OUT.parts/ as soon as it is done (removed once OUT is\n"
    "written), so an interrupted run resumes where it stopped. Frequencies run in parallel with\n"
    "-j N (worker processes), under mpirun (one share per rank, rank 0 writes OUT), or as Slurm\n"
    "array tasks (--part $SLURM_ARRAY_TASK_ID/M, then one run without --part writes OUT).\n";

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

// One frequency's part file (OUT.parts/w-INDEX.h5): what a run has finished, kept until the
// database is written, so that an interrupted, parallel or distributed run resumes per frequency.
// Its `source` names the settings digest; a part of other settings is not reused.
struct Parts {
  std::string dir, digest;
  std::string file(size_t i) const { return dir + "/w-" + std::to_string(i) + ".h5"; }
  std::string source() const { return "buoyscope bem part " + digest; }
  // The part of frequency i when it exists and was made with these settings.
  bool load(size_t i, hydrodb::HydroDatabase& db) const {
    if (!std::filesystem::exists(file(i))) return false;
    try {
      db = hydrodb::read_bemio(file(i));
    } catch (const InputError& e) {
      std::fprintf(stderr, "bem: ignoring %s (%s)\n", file(i).c_str(), e.what());
      return false;
    }
    return db.made_by == source() && db.nw() == 1;
  }
};

// The settings a database depends on: the resolved scenario (without its output folder) and
// every option of the request.
std::string settings_digest(const Scenario& p, const studies::BemRequest& r) {
  std::ostringstream o;
  o << p.to_toml(false) << "|" << r.axisymmetric << r.free_drift << "|" << r.amplitude << ","
    << r.rotation << "," << r.wave_amplitude << "|" << r.periods << "," << r.fit_periods << ","
    << r.steps_per_period << "|";
  for (double b : r.beta) o << b << ",";
  for (bool m : r.modes) o << m;
  const std::string t = o.str();
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", crc32(t.data(), t.size()));
  return hex;
}

// Runs the frequencies i with i % parts == part that have no part file yet, each written as
// soon as it is done; with `kept`, every part of the share as read from its file goes there
// (the ones found and the ones made, so that the database is the same whichever ran them).
// Returns how many were found. `resumed` (--resume: the --out file) gives what it has of a
// frequency, so only the rest runs.
int run_part(const Model& m, const studies::BemRequest& req, const std::vector<double>& omega,
             int part, int parts, const Parts& P, const hydrodb::HydroDatabase* resumed,
             std::vector<hydrodb::HydroDatabase>* kept = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  int found = 0;
  for (size_t i = static_cast<size_t>(part); i < omega.size(); i += static_cast<size_t>(parts)) {
    hydrodb::HydroDatabase have;
    if (P.load(i, have)) {
      ++found;
      if (kept) kept->push_back(std::move(have));
      continue;
    }
    studies::BemRequest one = req;
    one.omega = {omega[i]};
    one.previous.clear();
    if (resumed) one.previous.push_back(resumed);
    auto progress = [&](const studies::BemProgress& pr) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "bem [part %d/%d, w %zu of %zu: %d/%d] %s: %.1f s (elapsed %.0f s)\n",
                   part, parts, i + 1, omega.size(), pr.done, pr.total, pr.what.c_str(), pr.wall_s,
                   el);
    };
    hydrodb::HydroDatabase db = studies::compute_database(m, one, progress);
    db.source = P.source();
    hydrodb::write_bemio(db, P.file(i));
    if (kept && P.load(i, have)) kept->push_back(std::move(have));
  }
  return found;
}

// -j N: N worker processes of this program, one part each; their stderr in OUT.parts/part-K.log.
void run_workers(const std::vector<std::string>& base_args, int jobs, const Parts& P) {
  // One thread per worker (OpenBLAS and the BIM assembly follow OPENBLAS_NUM_THREADS), unless
  // the user set it: N workers on N cores, as a sweep's.
  std::vector<std::string> env;
  if (!std::getenv("OPENBLAS_NUM_THREADS")) env.emplace_back("OPENBLAS_NUM_THREADS=1");
  std::vector<Child> workers;  // a worker still running when this throws is stopped (SIGTERM)
  for (int k = 0; k < jobs; ++k) {
    SpawnOptions o;
    o.argv = base_args;
    o.argv.insert(o.argv.end(), {"--part", std::to_string(k) + "/" + std::to_string(jobs)});
    o.env = env;
    o.err = Redirect::File(P.dir + "/part-" + std::to_string(k) + ".log");
    try {
      workers.push_back(spawn(o));
    } catch (const SpawnError& e) {
      throw InputError("bem -j: cannot start a worker (" + e.cause() + ")");
    }
  }
  std::string failed;
  for (size_t k = 0; k < workers.size(); ++k) {
    if (!workers[k].wait().ok())
      failed +=
          " part " + std::to_string(k) + " (" + P.dir + "/part-" + std::to_string(k) + ".log)";
  }
  if (!failed.empty())
    throw ModelError("bem -j: a worker failed:" + failed +
                     "; the finished frequencies are kept in " + P.dir + " (a rerun resumes)");
}

std::pair<int, int> part_of(const std::string& s) {
  int k = -1, n = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 0 || k >= n)
    throw InputError("--part " + s + ": allowed: K/M with whole numbers 0 <= K < M (e.g. 1/4)");
  return {k, n};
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
  auto jobs = args.integer("-j", 1, 256);
  auto part_s = args.value("--part");
  const bool axi = args.flag("--axisymmetric");
  const bool no_free = args.flag("--no-free-drift");
  const bool resume = args.flag("--resume");
  auto sets = args.values("--set");
  const std::string scenario = args.positional("SCENARIO.toml");
  args.finish();
  if (!out) throw InputError("bem: --out FILE.h5 is required");
  if (!omega_s) throw InputError("bem: --omega LIST (rad/s) is required");
  if (part_s && jobs) throw InputError("bem: --part and -j exclude each other");
  studies::BemRequest req;
  req.omega = omega_list(*omega_s);
  std::sort(req.omega.begin(), req.omega.end());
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
  Parts P{*out + ".parts", settings_digest(p, req)};
  make_dir(P.dir);
  std::optional<hydrodb::HydroDatabase> resumed;
  if (resume && std::filesystem::exists(*out)) {
    resumed = hydrodb::read_bemio(*out);
    std::fprintf(stderr, "bem: resuming from %s (%d frequencies there)\n", out->c_str(),
                 resumed->nw());
  }
  const hydrodb::HydroDatabase* from_out = resumed ? &*resumed : nullptr;
  // The frequencies run as parts: this process (one part, --part K/M: a Slurm array task),
  // -j N worker processes, or the ranks of mpirun; each frequency's results are kept in
  // OUT.parts as soon as it is done.
  if (part_s) {
    const auto [k, n] = part_of(*part_s);
    run_part(m, req, req.omega, k, n, P, from_out);
    std::fprintf(stderr, "bem: part %d/%d done (%s)\n", k, n, P.dir.c_str());
    return 0;
  }
  const int ranks = sweep::mpi_launch_size();
  if (ranks > 1) {
    sweep::MpiWorld world;
    run_part(m, req, req.omega, world.rank(), world.size(), P, from_out);
    world.gather("");  // every rank has finished its frequencies
    if (world.rank() != 0) return 0;
  } else if (jobs && *jobs > 1) {
    const std::string exe = executable_path();
    if (exe.empty()) throw InputError("bem -j: cannot find the buoyscope executable");
    std::vector<std::string> base = {exe, "bem", scenario, "--out", *out, "--omega", *omega_s};
    if (beta_s) base.insert(base.end(), {"--beta", *beta_s});
    if (modes_s) base.insert(base.end(), {"--modes", *modes_s});
    if (axi) base.push_back("--axisymmetric");
    if (no_free) base.push_back("--no-free-drift");
    if (resume) base.push_back("--resume");
    auto num = [](double x) {
      char b[32];
      std::snprintf(b, sizeof b, "%.17g", x);
      return std::string(b);
    };
    if (amp) base.insert(base.end(), {"--amplitude", num(*amp)});
    if (rot) base.insert(base.end(), {"--rotation", num(*rot)});
    if (wave) base.insert(base.end(), {"--wave-amplitude", num(*wave)});
    if (periods) base.insert(base.end(), {"--periods", std::to_string(*periods)});
    if (fit) base.insert(base.end(), {"--fit-periods", std::to_string(*fit)});
    if (spp) base.insert(base.end(), {"--steps-per-period", std::to_string(*spp)});
    for (const auto& s : sets) base.insert(base.end(), {"--set", s});
    run_workers(base, static_cast<int>(*jobs), P);
  }
  // Gather: the parts (and the --out file with --resume); what is still missing runs here, kept
  // per frequency as well (an interrupt loses one frequency).
  std::vector<hydrodb::HydroDatabase> kept;
  if (resumed) kept.push_back(*resumed);
  const bool parallel = ranks > 1 || (jobs && *jobs > 1);
  const int from_parts = run_part(m, req, req.omega, 0, 1, P, from_out, &kept);
  if (from_parts > 0 && !parallel)
    std::fprintf(stderr, "bem: resuming %d of %zu frequencies from %s\n", from_parts,
                 req.omega.size(), P.dir.c_str());
  for (const auto& k : kept) req.previous.push_back(&k);
  hydrodb::HydroDatabase db = studies::compute_database(m, req, nullptr);
  db.source = "buoyscope bem " + scenario;
  hydrodb::write_bemio(db, *out);
  std::filesystem::remove_all(P.dir);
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
      "what those lack (the free-body drift). The frequencies an interrupted run finished (in "
      "OUT.parts/, same settings) are always kept"},
     {"-j", "N",
      "run the frequencies in N worker processes (OUT.parts/part-K.log), then write --out"},
     {"--part", "K/M",
      "run only the frequencies i with i % M == K into OUT.parts/ (a Slurm array task, by hand); "
      "a later run without --part writes --out from the parts"},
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
