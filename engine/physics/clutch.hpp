// The hysteresis clutch as a hybrid system (docs/physics.md "Clutch stick/slip"): the pendulum is
// locked to the hull while the torque that holds it stays within the clutch torque, and slips
// against a constant resisting torque otherwise. This file is the policy alone: which mode a
// state starts in, when a mode ends (the event function), which mode follows, and the PTO torque
// of each mode. Simulation locates the events and switches; the explorer session uses the same
// rules when a live change hands a state to a new model.
#pragma once

#include "physics/model.hpp"

namespace bs {

enum class ClutchMode { Free, Locked, Slipping };

struct ClutchState {
  ClutchMode mode = ClutchMode::Free;
  int dir = 0;  // +1 / -1 while slipping (sign of the relative rate)
};

class ClutchPolicy {
 public:
  ClutchPolicy(const PtoProps& pto, bool pendulum)
      : hysteresis_(pendulum && pto.type == PtoType::Hysteresis), pto_(pto), pendulum_(pendulum) {}

  bool hysteresis() const { return hysteresis_; }

  // The mode of a state with relative rate `rate`; `hold` is the torque that would hold the
  // pendulum (asked only at rate 0). Free unless the PTO is a clutch.
  template <class HoldTorque>
  ClutchState initial(double rate, HoldTorque&& hold) const {
    if (!hysteresis_) return {};
    if (rate != 0) return {ClutchMode::Slipping, rate > 0 ? 1 : -1};
    return after_stop(hold());
  }

  // The mode after a slipping pendulum stopped (rate 0) where `hold` holds it.
  ClutchState after_stop(double hold) const {
    if (std::abs(hold) <= pto_.torque) return {ClutchMode::Locked, 0};
    return {ClutchMode::Slipping, hold > 0 ? -1 : 1};
  }
  // The mode after a locked pendulum broke loose under holding torque `hold`.
  ClutchState after_breakaway(double hold) const {
    return {ClutchMode::Slipping, hold > 0 ? -1 : 1};
  }

  // Event function of the current mode: positive while the mode lasts, crossing zero where it
  // ends (slipping: the rate reverses; locked: the holding torque exceeds the clutch).
  double event(const ClutchState& c, double rate, double hold) const {
    if (c.mode == ClutchMode::Slipping) return rate * c.dir;
    return pto_.torque - std::abs(hold);
  }
  bool has_events(const ClutchState& c) const { return hysteresis_ && c.mode != ClutchMode::Free; }

  // PTO torque on the pendulum (relative to the hull) in a mode that is not locked.
  double free_torque(const ClutchState& c, double rate) const {
    if (!pendulum_) return 0.0;
    if (pto_.type == PtoType::Linear) return -pto_.damping * rate;
    if (pto_.type == PtoType::Hysteresis) return -pto_.torque * c.dir;
    return 0.0;
  }
  // The torque in any mode: the holding torque while locked.
  double torque(const ClutchState& c, double rate, double hold) const {
    return c.mode == ClutchMode::Locked ? hold : free_torque(c, rate);
  }

 private:
  bool hysteresis_;
  PtoProps pto_;
  bool pendulum_;
};

}  // namespace bs
