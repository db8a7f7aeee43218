// Viscous drag on the instantaneous wetted surface (Sec. 5.9, App. C.2), in one of three forms:
//   normal (hydro.drag_model = "normal"): every wet panel takes the cross-flow drag of its own
//     normal relative velocity, dF = -1/2 rho Cd A |u_n| u_n n, u_n = n . u_r, whichever side it
//     faces. Odd in u_r panel by panel, so an oscillation of zero mean on a fixed wetted surface
//     gives no mean force; a full sphere translating takes the panel form's drag (sum |n.e|^3 A
//     = pi R^2 = its front area), a hemisphere bowl in heave half of the panel form's downward
//     drag both ways (the same mean dissipation over a cycle), a sphere turning about its centre
//     none;
//   panel (hydro.drag_model = "panel"): every wet panel facing into its own relative flow takes
//     dF = -1/2 rho Cd A (n . u_r)+ u_r, u_r = V_body(c) - u0(c) at its centroid c, moment
//     (c - origin) x dF. For a translating body this is exactly the centroid form below (the
//     front panels' n . e A add up to the projected area); for a body turning about a point its
//     panels move tangentially and take no drag (a sphere turning about its centre pushes no
//     water), and each panel sees its own orbital velocity;
//   centroid (hydro.drag_model = "centroid"):
//   translation: F = -1/2 rho Cd A_p |u_r| u_r, applied at the wetted-area centroid c_w, with
//     u_r = V_body(c_w) - u0(c_w) (body velocity there minus the incident orbital velocity) and
//     A_p = projected area of the wetted surface on a plane normal to u_r, evaluated as
//     max(sum_{n.e>0} (n.e) A, sum_{n.e<0} -(n.e) A), e = u_r / |u_r| (both sums agree for closed
//     surfaces; for an open wetted bowl this is its shadow whichever way it moves);
//   rotation: M = -1/2 rho C_rot R_w^5 |w| w, R_w = sqrt(A_wet / (2 pi)) (the hull radius when
//     the hemisphere is wet to the equator, -> 0 as the hull leaves the water).
// The rotational term M = -1/2 rho C_rot R_w^5 |w| w is added in both forms.
// Checked against: projected areas of a hemisphere bowl and a box, the formulas evaluated by hand,
// the two forms equal in translation and the panel form free of drag for a sphere turning about
// its centre (tests/hydro/drag_test.cpp).
#pragma once

#include "core/types.hpp"
#include "hydro/clip.hpp"
#include "physics/waves.hpp"

namespace bs::hydro {

enum class DragModel { Panel, Centroid, Normal };

struct DragOptions {
  double rho = 1000;
  double cd = 0.5;       // translational drag coefficient
  double c_rot = 0.016;  // rotational drag coefficient
  DragModel model = DragModel::Centroid;
};

struct DragResult {
  Vec6 wrench = Vec6::Zero();  // inertial axes, about the body origin
  double projected_area = 0;
  Vec3 relative_velocity = Vec3::Zero();
  Vec3 centroid = Vec3::Zero();
};

// Projected area of `wet` normal to unit direction e.
double projected_area(const WetSurface& wet, const Vec3& e);

// `origin`: body origin (inertial); v_origin and w: inertial velocity of the origin and angular
// velocity (inertial axes). waves may be null (still water).
DragResult viscous_drag(const WetSurface& wet, const Vec3& origin, const Vec3& v_origin,
                        const Vec3& w, const Waves* waves, double t, const DragOptions& opt);

}  // namespace bs::hydro
