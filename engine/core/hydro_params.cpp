// Declarations of the [hydro] parameters shared by every hydrodynamic model. Model-specific
// parameters ([hydro] coefficients, [hydro.bim]) are declared next to their models.
#include "core/param_decl.hpp"
#include "hydro/hydro_params.hpp"

namespace bs {

void declare_hydro_params(ParamTable& t) {
  using namespace decl;
  choice(t, "hydro.model", "none", {"none", "prescribed", "froude-krylov"},
         "hydrodynamic model: none (vacuum + gravity + external load), prescribed (Ch. 2), "
         "froude-krylov (body-exact hydrostatics + Froude-Krylov, panel added mass, drag)");
  real(t, "hydro.pitch_phase_lag_deg", "deg", 90.0, -360.0, 360.0,
       "prescribed model: lag of hull pitch behind the wave slope");
  hydro::declare_params(t);
}

}  // namespace bs
