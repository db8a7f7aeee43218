// Benchmark of the weak-scatterer BIM (scripts/bench): per-step time split into geometry +
// assembly, solve, free-surface update and loads for a range of unknown counts N (Case I waves,
// 0.9 Hz, 3.2 cm, the 0.25 m hull in a small forced surge/heave/pitch motion so that every
// matrix changes), with the reused-factorization solver and with a dense LU every evaluation,
// next to one OpenBLAS dgetrf (LAPACKE) and one Eigen PartialPivLU of the same matrix. Then
// the reference run (Case I, 0.9 Hz, 3.2 cm, Tp/100, 16 x 9 panels, 30 nodes per wavelength)
// through bs::Simulation for --ref-seconds of simulated time (default 3), extrapolated to 60 s.
// usage: bench_bim [--npw LIST] [--steps N] [--tol T] [--iterations K] [--ref-seconds S]
// (--tol, --iterations: the reuse solver's tolerance and GMRES iterations, defaults 1e-9, 8)
#include <Eigen/LU>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include "bim/forced.hpp"
#include "bim/linalg.hpp"
#include "bim/studies.hpp"
#include "core/params.hpp"
#include "geometry/hull.hpp"
#include "physics/simulation.hpp"

using namespace bs;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Split {
  double geo_asm = 0, solve = 0, fs = 0, loads = 0, total = 0;
  int N = 0;
  long factorizations = 0, sweeps = 0;
};

static double g_tol = 1e-9;
static int g_iter = 8;

static Split measure(int npw, bool reuse, int steps, MatX* matrix, bool mixed = false) {
  bim::StudyConfig c;
  c.radius = 0.25;
  c.freeboard = 0.10;
  c.nodes_per_wavelength = npw;
  c.reuse = reuse;
  c.mixed = mixed;
  c.tol = g_tol;
  c.max_iterations = g_iter;
  const double omega = 2 * kPi * 0.9;
  bim::BimOptions o = bim::make_options(c, omega);
  WaveSpec ws;
  ws.frequency_hz = 0.9;
  ws.amplitude = 0.032;
  ws.ramp_periods = 0.0;
  Waves waves(ws);
  geom::PanelMesh hull = geom::hemisphere_panels(0.25, 0.10, 16, 9, true);
  bim::WeakScatterer bim(o, waves, &hull);
  auto motion = [&](double t) {
    bim::ForcedState m;
    m.body.t = t;
    const double s = std::sin(omega * t), co = std::cos(omega * t);
    m.body.x = Vec3(-0.02 * s, 0, 0.02 * co);
    m.body.V = Vec3(-0.02 * omega * co, 0, -0.02 * omega * s);
    const double th = 0.2 * s;
    m.body.R = Eigen::AngleAxisd(th, Vec3::UnitY()).toRotationMatrix();
    m.body.W = Vec3(0, 0.2 * omega * co, 0);
    return m;
  };
  const double dt = 2 * kPi / omega / 100;
  bim::ForcedRun run(bim, motion, dt);
  for (int i = 0; i < 4; ++i) run.step();  // RK4 start (not timed)
  bim.reset_timings();
  const long f0 = bim.solver().stats().factorizations, s0 = bim.solver().stats().sweeps;
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) run.step();
  Split r;
  r.total = since(t0) / steps;
  const bim::BimTimings& t = bim.timings();
  r.geo_asm = (t.geometry + t.assembly) / steps;
  r.solve = t.solve / steps;
  r.fs = t.free_surface / steps;
  r.loads = t.loads / steps;
  r.N = bim.unknowns();
  r.factorizations = bim.solver().stats().factorizations - f0;
  r.sweeps = bim.solver().stats().sweeps - s0;
  if (matrix) *matrix = bim.influence();
  return r;
}

int main(int argc, char** argv) {
  std::string npws = "10,15,20,30";
  int steps = 20;
  double ref_seconds = 3.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--npw") && i + 1 < argc)
      npws = argv[++i];
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tol") && i + 1 < argc)
      g_tol = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--iterations") && i + 1 < argc)
      g_iter = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--ref-seconds") && i + 1 < argc)
      ref_seconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: bench_bim [--npw LIST] [--steps N] [--tol T] [--iterations K] "
                   "[--ref-seconds S]\n");
      return 2;
    }
  }
  std::printf("BIM per-step time (AB4 step = 1 evaluation), %d steps after the RK4 start\n", steps);
  std::printf("%5s %6s | %-7s %9s %9s %9s %9s %9s %6s %7s | %9s %9s\n", "npw", "N", "solver",
              "geo+asm", "solve", "fs", "loads", "step", "LUs", "sweeps", "dgetrf", "EigenLU");
  std::istringstream in(npws);
  std::string item;
  while (std::getline(in, item, ',')) {
    const int npw = std::atoi(item.c_str());
    MatX A;
    Split r = measure(npw, true, steps, &A);
    Split d = measure(npw, false, steps, nullptr);
    bim::DenseLU lu;
    auto t0 = Clock::now();
    lu.factor(A);
    const double t_lu = since(t0);
    t0 = Clock::now();
    Eigen::PartialPivLU<MatX> elu(A);
    const double t_elu = since(t0);
    std::printf("%5d %6d | %-7s %9.4f %9.4f %9.4f %9.4f %9.4f %6ld %7ld | %9.4f %9.4f\n", npw, r.N,
                "reuse", r.geo_asm, r.solve, r.fs, r.loads, r.total, r.factorizations, r.sweeps,
                t_lu, t_elu);
    std::printf("%5d %6d | %-7s %9.4f %9.4f %9.4f %9.4f %9.4f %6ld %7ld |\n", npw, d.N, "denseLU",
                d.geo_asm, d.solve, d.fs, d.loads, d.total, d.factorizations, d.sweeps);
    std::printf("      solve time ratio dense/reuse: %.2f, step ratio %.2f\n", d.solve / r.solve,
                d.total / r.total);
    Split x = measure(npw, false, steps, nullptr, true);
    bim::SingleLU slu;
    t0 = Clock::now();
    slu.factor(A);
    const double t_slu = since(t0);
    std::printf("%5d %6d | %-7s %9.4f %9.4f %9.4f %9.4f %9.4f %6ld %7ld | %9.4f (sgetrf)\n", npw,
                x.N, "mixed", x.geo_asm, x.solve, x.fs, x.loads, x.total, x.factorizations,
                x.sweeps, t_slu);
    std::printf("      solve time ratio dense/mixed: %.2f, step ratio %.2f\n", d.solve / x.solve,
                d.total / x.total);
    std::fflush(stdout);
  }
  if (ref_seconds > 0) {
    // The default settings first (the line scripts read), then each way of treating the loads
    // inside clutch-event steps and each linear solver, side by side.
    struct Variant {
      const char* label;
      std::vector<std::pair<std::string, std::string>> set;
    };
    const std::vector<Variant> variants = {
        {"default", {}},
        {"event_hydro=evaluated solver=dense-lu",
         {{"solver.event_hydro", "evaluated"}, {"hydro.bim.solver", "dense-lu"}}},
        {"event_hydro=interpolated solver=dense-lu",
         {{"solver.event_hydro", "interpolated"}, {"hydro.bim.solver", "dense-lu"}}},
        {"event_hydro=interpolated solver=mixed",
         {{"solver.event_hydro", "interpolated"}, {"hydro.bim.solver", "mixed"}}},
    };
    for (const Variant& v : variants) {
      Scenario p =
          Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
      p.set("hydro.model", std::string("weak-scatterer"));
      p.set("solver.duration", ref_seconds);
      for (const auto& kv : v.set) p.set(kv.first, kv.second);
      auto model = std::make_shared<const Model>(Model::build(p, "default.toml"));
      Simulation sim(model);
      const auto t0 = Clock::now();
      sim.advance_to(ref_seconds, 0, nullptr);
      const double s = since(t0);
      const double steps = static_cast<double>(sim.state().step);
      const Simulation::Counters& n = sim.counters();
      if (&v == &variants.front())
        std::printf(
            "reference run (Case I 0.9 Hz 3.2 cm, Tp/100, 16x9, 30 npw): %.1f s simulated in "
            "%.1f s wall (%.3f s per step) -> 60 s run about %.0f s (%.1f min)\n",
            ref_seconds, s, s / steps, 60.0 * s / ref_seconds, s / ref_seconds);
      std::printf(
          "reference run variant %-42s: %.1f s wall, %.4f s per step, %.2f evaluations per "
          "step, %ld clutch events, %ld interpolated derivatives, x %.3f m, pto energy %.6f J "
          "-> 60 s about %.0f s\n",
          v.label, s, s / steps, n.evaluations / steps, n.events, n.interpolated,
          sim.state().y[StateLayout::X], sim.state().y[StateLayout::E_PTO], 60.0 * s / ref_seconds);
      std::fflush(stdout);
    }
  }
  return 0;
}
