// Registration of the physics layer: hydro.model (its choices come from the registry) and the two
// built-in models, none and prescribed, with the prescribed model's parameter.
#include "core/param_decl.hpp"
#include "physics/basic_models.hpp"
#include "physics/hydro_registry.hpp"

namespace bs {
namespace {

void declare_physics_params(ParamTable& t) {
  std::vector<std::string> names;
  for (const auto& m : hydro_models()) names.push_back(m.name);
  decl::choice(t, "hydro.model", "none", names, hydro_model_help());
}

void declare_prescribed_params(ParamTable& t) {
  decl::real(t, "hydro.pitch_phase_lag_deg", "deg", 90.0, -360.0, 360.0,
             "prescribed model: lag of hull pitch behind the wave slope");
}

const bool registered = [] {
  register_param_group({10, "physics", &declare_physics_params});
  register_hydro_model({"none", "vacuum + gravity + external load", 0, false, nullptr, 0,
                        [](const Model&) { return std::make_unique<VacuumModel>(); }});
  register_hydro_model({"prescribed", "Ch. 2", 1, false, &declare_prescribed_params, 11,
                        [](const Model& m) { return std::make_unique<PrescribedModel>(m); }});
  return true;
}();

}  // namespace
}  // namespace bs
