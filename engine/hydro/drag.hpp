// Viscous drag on the instantaneous wetted surface (Sec. 5.9, App. C.2):
//   translation: F = -1/2 rho Cd A_p |u_r| u_r, applied at the wetted-area centroid c_w, with
//     u_r = V_body(c_w) - u0(c_w) (body velocity there minus the incident orbital velocity) and
//     A_p = projected area of the wetted surface on a plane normal to u_r, evaluated as
//     max(sum_{n.e>0} (n.e) A, sum_{n.e<0} -(n.e) A), e = u_r / |u_r| (both sums agree for closed
//     surfaces; for an open wetted bowl this is its shadow whichever way it moves);
//   rotation: M = -1/2 rho C_rot R_w^5 |w| w, R_w = sqrt(A_wet / (2 pi)) (the hull radius when
//     the hemisphere is wet to the equator, -> 0 as the hull leaves the water).
// Checked against: projected areas of a hemisphere bowl and a box, and the formulas evaluated by
// hand (tests/hydro/test_drag.cpp).
#pragma once

#include "core/types.hpp"
#include "hydro/clip.hpp"
#include "physics/waves.hpp"

namespace bs::hydro {

struct DragOptions {
  double rho = 1000;
  double cd = 0.5;       // translational drag coefficient
  double c_rot = 0.016;  // rotational drag coefficient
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
