// Simulated snapshots at exact times (see scene_source.hpp).
#include "capture/scene_source.hpp"

#include <cmath>

#include "core/error.hpp"

namespace bs::capture {

SimulationSource::SimulationSource(std::shared_ptr<const Model> model) : model_(std::move(model)) {}

FrameSnapshot SimulationSource::at(double t) {
  if (!sim_ || t < last_t_) sim_ = std::make_unique<Simulation>(model_);
  last_t_ = t;
  sim_->advance_to(t, 0.0, {});
  FrameSnapshot s = sim_->snapshot_at(t);
  if (!std::isfinite(s.position.norm()) || !std::isfinite(s.eta7))
    throw InputError(model_->source + ": the simulation diverged before t = " + std::to_string(t) +
                     " s (non-finite state); try a smaller solver.dt");
  return s;
}

}  // namespace bs::capture
