// A model run to its duration with the analysis fed as `simulate` feeds it (window ends exact).
#pragma once

#include <memory>

#include "physics/analysis.hpp"
#include "physics/simulation.hpp"

namespace bs::test {

inline RunAnalysis run_and_analyse(const std::shared_ptr<const Model>& model) {
  Simulation sim(model);
  RunAnalysis a(*model, model->duration);
  a.set_load_parts(sim.load_parts());
  auto on = [&](const Sample& s) { a.add(s); };
  sim.advance_to(a.window().t0, model->output_rate, on, true);
  const Sample s0 = sim.sample_at(a.window().t0);
  sim.advance_to(model->duration, model->output_rate, on);
  a.set_window_ends(s0, sim.sample_at(model->duration));
  return a;
}

}  // namespace bs::test
