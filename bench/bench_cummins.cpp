// The fidelity ladder's speed: the cummins model's real-time factor on the shipped Case I
// scenario (60 s, the shipped database, body-exact restoring) beside froude-krylov, and the wall
// time of `bem` per frequency on the Case III hull (default discretization, axisymmetric: three
// forced runs and one diffraction run). Output lines (kept stable for scripts):
//   cummins_realtime_factor SCENARIO DURATION_S: X   (simulated seconds per wall second)
//   froude_krylov_realtime_factor SCENARIO DURATION_S: X
//   bem_wall_s_per_frequency case3 OMEGA: X (N runs)
// Usage: bench_cummins [--no-bem]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>

#include "physics/simulation.hpp"
#include "studies/bem.hpp"

using namespace bs;
using Clock = std::chrono::steady_clock;

namespace {
const std::string kDir = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/";

double realtime_factor(const std::string& file, const std::string& model, double duration) {
  Scenario p = Scenario::load_file(kDir + file);
  p.set("hydro.model", model);
  p.set("solver.duration", duration);
  // cummins with the shipped database; froude-krylov without one (as when this line was written).
  p.set("hydro.database",
        model == "cummins" ? std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/databases/case3-hull.h5"
                           : std::string());
  auto m = std::make_shared<const Model>(Model::build(p, kDir + file));
  Simulation sim(m);
  const auto t0 = Clock::now();
  sim.advance_to(duration, 0, nullptr);
  return duration / std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) try {
  const bool bem = !(argc > 1 && std::strcmp(argv[1], "--no-bem") == 0);
  std::printf("cummins_realtime_factor case1-pendulum-1kg 60: %.1f\n",
              realtime_factor("case1-pendulum-1kg.toml", "cummins", 60));
  std::printf("froude_krylov_realtime_factor case1-pendulum-1kg 60: %.1f\n",
              realtime_factor("case1-pendulum-1kg.toml", "froude-krylov", 60));
  if (!bem) return 0;
  const Scenario p = Scenario::load_file(kDir + "case3-no-pendulum.toml");
  const Model m = Model::build(p, kDir + "case3-no-pendulum.toml");
  studies::BemRequest req;
  req.omega = {5.0};
  req.axisymmetric = true;
  req.periods = 6;
  int runs = 0;
  const auto t0 = Clock::now();
  studies::compute_database(m, req, [&](const studies::BemProgress& pr) { runs = pr.done; });
  std::printf("bem_wall_s_per_frequency case3 5: %.1f (%d runs)\n",
              std::chrono::duration<double>(Clock::now() - t0).count(), runs);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_cummins: %s\n", e.what());
  return 2;
}
