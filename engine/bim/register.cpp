// Registration of the bim layer: the weak-scatterer model and its [hydro.bim] parameters.
#include "bim/bim_model.hpp"
#include "bim/studies.hpp"
#include "hydro/hydrostatics.hpp"
#include "physics/hydro_registry.hpp"

namespace bs::bim {
namespace {

const bool registered = [] {
  register_hydro_model(
      {"weak-scatterer", "Ch. 4 desingularized BIM with weak-scatterer free surface", 3, true,
       &declare_bim_params, 41, [](const Model& m) { return make_weak_scatterer_model(m); },
       &hydro::model_equilibrium_heave});
  return true;
}();

}  // namespace
}  // namespace bs::bim
