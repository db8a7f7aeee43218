// Snapshots of a scenario at given times, by simulating: advance_to(t) then snapshot_at(t), so
// the picture at t does not depend on the solver step or the output rate. Times must not go
// backwards, except that going back restarts the simulation from t = 0.
#pragma once

#include <memory>

#include "physics/model.hpp"
#include "physics/simulation.hpp"

namespace bs::capture {

class SimulationSource {
 public:
  explicit SimulationSource(std::shared_ptr<const Model> model);
  FrameSnapshot at(double t);
  const Model& model() const { return *model_; }

 private:
  std::shared_ptr<const Model> model_;
  std::unique_ptr<Simulation> sim_;
  double last_t_ = -1;
};

}  // namespace bs::capture
