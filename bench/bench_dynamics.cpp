// Benchmark: steps per second of the 7-DOF vacuum case (assets/scenarios/vacuum-pitch-moment)
// with AB4 and RK4, and of the default scenario with its hydro model; times relative to real time.
#include <chrono>
#include <cstdio>

#include "core/params.hpp"
#include "physics/simulation.hpp"

using namespace bs;

static void bench(const char* label, Scenario p, double duration) {
  p.set("solver.duration", duration);
  auto model = std::make_shared<const Model>(Model::build(p, label));
  Simulation sim(model);
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance_to(duration, 0, nullptr);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps = static_cast<double>(sim.state().step);
  std::printf("%-36s %9.0f steps  %8.3f s  %12.0f steps/s  %8.1fx real time\n", label, steps, s,
              steps / s, duration / s);
}

int main() {
  const std::string dir = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/";
  Scenario vac = Scenario::load_file(dir + "vacuum-pitch-moment.toml");
  bench("vacuum 7-DOF, AB4, dt 2 ms", vac, 200.0);
  vac.set("solver.integrator", std::string("rk4"));
  bench("vacuum 7-DOF, RK4, dt 2 ms", vac, 200.0);
  Scenario def = Scenario::load_file(dir + "default.toml");
  // The line of the froude-krylov default (as written then, no database), then the shipped one.
  Scenario fk = def;
  fk.set("hydro.model", std::string("froude-krylov"));
  fk.set("hydro.database", std::string());
  bench("default scenario (froude-krylov)", fk, 60.0);
  if (def.text("hydro.model") != "froude-krylov")
    bench(("default scenario (" + def.text("hydro.model") + ")").c_str(), def, 60.0);
  return 0;
}
