// Froude-Krylov model speed: time per load evaluation and per added-mass update at several
// panellings, and the default scenario (Case I, 60 s, Tp/100) with hydro.model =
// "froude-krylov" against real time on one core. Target (issue 3): >= 20x real time.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>

#include "core/params.hpp"
#include "hydro/fk_model.hpp"
#include "physics/simulation.hpp"

using namespace bs;
using Clock = std::chrono::steady_clock;

static double seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

int main(int argc, char** argv) {
  const std::string scenario = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";
  Scenario base = Scenario::load_file(scenario);
  base.set("hydro.model", std::string("froude-krylov"), "bench");
  base.set("hydro.database", std::string(), "bench");  // the model as these lines were written
  std::printf("panels      eval_us   added_mass_ms  wet_panels\n");
  for (auto [nr, nv] : {std::pair{16, 9}, std::pair{24, 14}, std::pair{32, 18}}) {
    Scenario p = base;
    p.set("hull.radial_sections", std::int64_t(nr), "bench");
    p.set("hull.vertical_sections", std::int64_t(nv), "bench");
    Model m = Model::build(p, scenario);
    hydro::FroudeKrylovModel fk(m);
    BodyKinematics b;
    b.t = 10.0;
    b.position = Vec3(0.01, 0, 0.02);
    b.orientation = quat_from_euler(0.05, 0.1, 0);
    b.R = b.orientation.toRotationMatrix();
    b.v = Vec3(0.1, 0, 0.05);
    b.w = Vec3(0, 0.3, 0);
    HydroOutput out;
    fk.evaluate(b, nullptr, out, nullptr);
    const int n = 2000;
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) {
      b.t += 1e-3;
      fk.evaluate(b, nullptr, out, nullptr);
    }
    double te = seconds(t0) / n;
    t0 = Clock::now();
    const int na = 20;
    for (int i = 0; i < na; ++i) fk.compute_added_mass(b);
    double ta = seconds(t0) / na;
    std::printf("%3dx%-3d  %9.1f   %12.2f  %8d\n", nr, nv, 1e6 * te, 1e3 * ta,
                fk.last_wet_surface().count());
  }
  // Default scenario, 60 s, for a few added-mass intervals.
  std::vector<long> intervals = {1, 10, 0};
  if (argc > 1) intervals = {std::atol(argv[1])};
  for (long iv : intervals) {
    Scenario p = base;
    p.set("hydro.added_mass_interval", std::int64_t(iv), "bench");
    auto model = std::make_shared<const Model>(Model::build(p, scenario));
    Simulation sim(model);
    auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    sim.advance_to(model->duration, 0.0, [](const Sample&) {});
    const double wall = seconds(t0), cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf(
        "default scenario, froude-krylov, added_mass_interval %ld: %.1f s simulated in "
        "%.2f s wall / %.2f s CPU = %.1fx real time by wall, %.1fx by CPU (%ld steps)\n",
        iv, model->duration, wall, cpu, model->duration / wall, model->duration / cpu,
        sim.state().step);
  }
  return 0;
}
