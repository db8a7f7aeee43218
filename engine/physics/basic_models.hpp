// The two simplest hydro models: "none" (vacuum: gravity and the external load only) and
// "prescribed" (Ch. 2: hull surge/heave follow the linear wave kinematics with RAO 1, in phase;
// pitch amplitude = wave slope k a, lagging by hydro.pitch_phase_lag_deg; only the pendulum is
// integrated). docs/physics.md "Prescribed hull motion". Registered by physics/register.cpp.
#pragma once

#include "physics/hydro_model.hpp"
#include "physics/model.hpp"

namespace bs {

class VacuumModel final : public HydroModel {
 public:
  std::string name() const override { return "none"; }
  void evaluate(const BodyKinematics&, const double*, HydroOutput& out, double*) override {
    out = HydroOutput{};
  }
};

class PrescribedModel final : public HydroModel {
 public:
  explicit PrescribedModel(const Model& m);
  std::string name() const override { return "prescribed"; }
  void evaluate(const BodyKinematics&, const double*, HydroOutput& out, double*) override {
    out = HydroOutput{};
  }
  bool prescribes_hull() const override { return true; }
  PrescribedMotion prescribed(double t) const override;

 private:
  Waves waves_;
  Vec3 x0_;
  double lag_;
};

}  // namespace bs
