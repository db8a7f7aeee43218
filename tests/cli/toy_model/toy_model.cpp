// A hydro model of the tests' own, to check docs/architecture.md "Adding a hydro model": this
// folder and the tests' CMakeLists.txt are all it takes. "toy" is a linear spring in heave: the
// buoyancy of the floating hull at rest (M g up, M the total mass) minus a stiffness K times the
// heave and a damping D times the heave velocity, with a constant heave added mass A. Its
// parameters are hydro.toy.stiffness, hydro.toy.damping and hydro.toy.added_mass.
#include "core/param_decl.hpp"
#include "physics/hydro_registry.hpp"
#include "physics/model.hpp"

namespace {

class ToyModel final : public bs::HydroModel {
 public:
  explicit ToyModel(const bs::Model& m)
      : weight_(m.total_mass() * m.gravity),
        K_(m.params.real("hydro.toy.stiffness")),
        D_(m.params.real("hydro.toy.damping")),
        A_(m.params.real("hydro.toy.added_mass")) {}
  std::string name() const override { return "toy"; }
  void evaluate(const bs::BodyKinematics& b, const double*, bs::HydroOutput& out,
                double*) override {
    out = bs::HydroOutput{};
    const double wz = (b.R * b.v).z();  // inertial heave velocity
    const bs::Vec3 f(0, 0, weight_ - K_ * b.position.z() - D_ * wz);
    out.wrench.head<3>() = b.R.transpose() * f;
    out.added_mass(2, 2) = A_;
  }

 private:
  double weight_, K_, D_, A_;
};

void declare_toy_params(bs::ParamTable& t) {
  using namespace bs::decl;
  real(t, "hydro.toy.stiffness", "N/m", 2000.0, 0.0, 1e9, "toy model: heave stiffness K");
  real(t, "hydro.toy.damping", "N s/m", 0.0, 0.0, 1e9, "toy model: heave damping D");
  real(t, "hydro.toy.added_mass", "kg", 0.0, 0.0, 1e9, "toy model: heave added mass A");
}

// The one registration line.
const bool registered =
    (bs::register_hydro_model({"toy", "linear heave spring of the tests", 100, true,
                               &declare_toy_params, 100,
                               [](const bs::Model& m) { return std::make_unique<ToyModel>(m); }}),
     true);

}  // namespace
