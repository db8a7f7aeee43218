// The [hydro] parameters of the panel hydrodynamics (drag, linear damping, added mass, pressure
// quadrature) and their mapping to the option structs, in one place for every model that uses
// them (froude-krylov, weak-scatterer). Defaults: Sec. 5.9 drag coefficients, heave radiation
// damping from Hulme (1982) at ka = 1 for the 0.25 m hemisphere (docs/physics.md).
#pragma once

#include "core/params.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"
#include "physics/model.hpp"

namespace bs::hydro {

// Group "hydro" (registered by hydro/register.cpp).
void declare_hydro_params(ParamTable& t);

// Pressure integration of the incident field: rho, g, hydro.fk_quadratic, quadrature_degree.
IncidentPressureOptions pressure_options(const Model& m);
// Viscous drag: rho, hydro.drag_cd, hydro.drag_rotation.
DragOptions drag_options(const Model& m);

}  // namespace bs::hydro
