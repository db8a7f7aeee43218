// Parameters of the panel hydrodynamics ([hull] panelling and mesh, [hydro] drag, damping,
// added mass, quadrature), declared once in the parameter table. Header-only because the table
// is built in buoyscope_core (engine/core/hydro_params.cpp calls this), which must not link the
// physics library. Defaults: Sec. 4.6 panelling, Sec. 5.9 drag coefficients, heave radiation
// damping from Hulme (1982) at ka = 1 for the 0.25 m hemisphere (docs/physics.md).
#pragma once

#include <vector>

#include "core/param_decl.hpp"
#include "core/params.hpp"

namespace bs::hydro {

inline void declare_params(ParamTable& t) {
  using namespace decl;
  integer(t, "hull.radial_sections", 16, 3, 1024, "panels around the vertical axis (Sec. 4.6: 16)");
  integer(t, "hull.vertical_sections", 9, 1, 512,
          "panel bands from the keel to the equator (Sec. 4.6: 9)");
  choice(t, "hull.panel_fit", "equal-volume", {"equal-volume", "inscribed"},
         "procedural hull vertices: equal-volume (exact volume and waterplane area) or "
         "inscribed (vertices on the sphere)");
  real(t, "hull.scale", "", 1.0, 1e-9, 1e9, "mesh file: x_body = scale * x_file + offset");
  vec(t, "hull.offset", "m", {0.0, 0.0, 0.0}, -1e6, 1e6,
      "mesh file: added to the scaled coordinates (body origin = file point -offset/scale)");

  real(t, "hydro.drag_cd", "", 0.5, 0.0, 100.0,
       "translational drag coefficient on the projected wetted area (Sec. 5.9: 0.5)");
  real(t, "hydro.drag_rotation", "", 0.016, 0.0, 100.0,
       "rotational drag coefficient C in M = -1/2 rho C R_w^5 |w| w (Sec. 5.9: 0.016)");
  std::vector<double> B(36, 0.0);
  B[2 * 6 + 2] = 50.9;  // Hulme: B33 / (rho 2/3 pi a^3 w) = 0.2484 at ka = 1, a = 0.25 m
  vec(t, "hydro.damping", "SI", B, -1e12, 1e12,
      "linear radiation damping matrix B (6x6 row-major, body frame, about the body origin): "
      "F = -B nu");
  integer(t, "hydro.added_mass_interval", 10, 0, 1000000,
          "recompute the added mass every N steps (0 = once, at the start)");
  choice(t, "hydro.added_mass_plane", "local-tangent", {"local-tangent", "mean-surface"},
         "phi = 0 plane of the impulsive problem: tangent plane of the incident surface at the "
         "body origin, or z = 0");
  real(t, "hydro.far_field_factor", "", 3.0, 0.0, 1000.0,
       "source panels act as point sources beyond this many panel diameters (0 = always exact)");
  integer(t, "hydro.quadrature_degree", 2, 1, 5,
          "pressure quadrature on each triangle: 1 centroid, 2 three-point, >= 3 seven-point "
          "(degree 5)");
  flag(t, "hydro.fk_quadratic", true,
       "include -rho/2 |grad phi0|^2 in the Froude-Krylov pressure (eq. 4.16)");
}

}  // namespace bs::hydro
