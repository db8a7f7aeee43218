// Parameters of the panel hydrodynamics ([hull] panelling and mesh, [hydro] drag, damping,
// added mass, quadrature), declared once in the parameter table.
#pragma once

#include "core/params.hpp"

namespace bs::hydro {

void declare_params(ParamTable& t);

}  // namespace bs::hydro
