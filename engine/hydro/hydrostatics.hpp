// Calm-water hydrostatics of a hull at a pose, from its wet polygons below z = 0 by the
// divergence theorem (exact for polyhedra; the waterplane lid at z = 0 drops out):
//   V = int_wet z n_z dS,  V x_B = int_wet x z n_z dS,  V z_B = int_wet z^2/2 n_z dS,
//   A_wp = -int_wet n_z dS,  int_wp f(x, y) dA = -int_wet f n_z dS,
// and the linear restoring matrix about the body origin O in inertial axes (x' = x - O):
//   C33 = rho g A_wp, C34 = rho g int y' dA, C35 = -rho g int x' dA,
//   C44 = rho g (int y'^2 dA + V z'_B) - m g z'_G, C55 = rho g (int x'^2 dA + V z'_B) - m g z'_G,
//   C45 = -rho g int x' y' dA, C46 = -rho g V x'_B + m g x'_G, C56 = -rho g V y'_B + m g y'_G.
// Checked against: hemisphere and box values in closed form (tests/hydro/hydrostatics_test.cpp).
#pragma once

#include "core/types.hpp"
#include "geometry/panels.hpp"
#include "hydro/clip.hpp"

namespace bs {
struct Model;
}

namespace bs::hydro {

struct Hydrostatics {
  double volume = 0, wetted_area = 0, waterplane_area = 0;
  Vec3 buoyancy_centre = Vec3::Zero();        // inertial
  Vec2 waterplane_centroid = Vec2::Zero();    // inertial
  double wp_ixx = 0, wp_iyy = 0, wp_ixy = 0;  // int y'^2, int x'^2, int x'y' dA about O
  Mat6 stiffness = Mat6::Zero();              // C, about O, inertial axes
};

// wet: polygons below z = 0 (inertial). origin: body origin; cg: centre of gravity (inertial);
// mass: total mass.
Hydrostatics calm_water_hydrostatics(const WetSurface& wet, const Vec3& origin, double rho,
                                     double g, double mass, const Vec3& cg);

// Heave of the body origin (the rest of the pose fixed) at which rho V = mass in calm water.
// Throws InputError when the hull cannot carry the mass (fully submerged or zero).
struct Equilibrium {
  double heave = 0;  // body origin z at equilibrium
  double draft = 0;  // depth of the lowest hull point below the waterline
  int iterations = 0;
};
Equilibrium equilibrium_heave(const geom::PanelMesh& hull_body, const Mat3& R, const Vec3& position,
                              double rho, double mass);
// The same for a model: its hull, initial orientation and x, y, water density and total mass
// (HydroModelInfo::equilibrium_heave of the panel models).
double model_equilibrium_heave(const Model& m);

}  // namespace bs::hydro
