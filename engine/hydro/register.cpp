// Registration of the hydro layer: the [hydro] parameters of the panel models and the
// froude-krylov model.
#include "hydro/cummins_model.hpp"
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
  register_hydro_model(
      {"cummins",
       "Cummins' equation from a BEM database (hydro.database): A(inf), K(t) memory, excitation, "
       "body-exact or linear restoring, drag",
       3, true, &CumminsModel::declare_params, 31,
       [](const Model& m) { return std::make_unique<CumminsModel>(m); }, &model_equilibrium_heave});
  return true;
}();

}  // namespace
}  // namespace bs::hydro
