// Registration of the hydro layer: the [hydro] parameters of the panel models and the
// froude-krylov model.
#include "hydro/fk_model.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/options.hpp"
#include "physics/hydro_registry.hpp"

namespace bs::hydro {
namespace {

const bool registered = [] {
  register_param_group({30, "hydro", &declare_hydro_params});
  register_hydro_model(
      {"froude-krylov", "body-exact hydrostatics + Froude-Krylov, panel added mass, drag", 2, true,
       nullptr, 0, [](const Model& m) { return std::make_unique<FroudeKrylovModel>(m); },
       &model_equilibrium_heave});
  return true;
}();

}  // namespace
}  // namespace bs::hydro
