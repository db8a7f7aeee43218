// Body-exact hydrostatic + Froude-Krylov loads (eq. 4.16): the incident-wave pressure
//   p = p_HS + p_FK,  p_HS = -rho g z,  p_FK = -rho (d phi0/dt + 1/2 |grad phi0|^2)
// integrated over the wet polygons (clipped at z = eta0(x, y, t)) with a triangle rule:
//   F = -int p n dS,  M = -int p (x - origin) x n dS   (n out of the body).
// Checked against: Archimedes (closed wet volume), the linear heave Froude-Krylov force on the
// fixed hemisphere by independent axisymmetric quadrature (tests/hydro/froude_krylov_test.cpp).
#pragma once

#include <functional>
#include <vector>

#include "core/types.hpp"
#include "hydro/clip.hpp"
#include "physics/waves.hpp"
#include "scene/snapshot.hpp"

namespace bs::hydro {

struct PressureLoads {
  Vec6 hydrostatic = Vec6::Zero();    // from -rho g z
  Vec6 froude_krylov = Vec6::Zero();  // from the incident dynamic pressure
  Vec6 total() const { return hydrostatic + froude_krylov; }
};

struct IncidentPressureOptions {
  double rho = 1000, g = 9.81;
  bool quadratic = true;  // include -rho/2 |grad phi0|^2
  int degree = 2;         // triangle rule degree (1, 2 or 5)
};

// The incident field's pressure at one time: the one place where p_HS and p_FK are written down
// (the loads below, the wetted-panel pressures of every model's snapshot). The terms that do not
// depend on the point are computed once (Waves::at, specialised to phi_t and |grad phi0|^2;
// tests/hydro/froude_krylov_test.cpp compares the two). One component (a regular wave) is
// evaluated as a regular wave always was; an irregular sea sums phi_t and grad phi0 over its
// components before squaring.
class IncidentPressure {
 public:
  IncidentPressure(const Waves& waves, double t, const IncidentPressureOptions& opt);
  double hydrostatic(const Vec3& x) const { return -rho_ * g_ * x.z(); }
  double froude_krylov(const Vec3& x) const;
  double total(const Vec3& x) const { return hydrostatic(x) + froude_krylov(x); }

 private:
  double froude_krylov_sum(const Vec3& x) const;

  double rho_, g_;
  bool on_, quadratic_, deep_;
  double k_, w_, h_, t_, c0_, r_, rd_, den_, ph_ = 0;
  Vec2 dir_;
  // More than one component: per component k d_x, k d_y, k, w t - phase, c0 = g a / w, w, den.
  struct Comp {
    double kx, ky, k, wt, c0, w, den;
  };
  std::vector<Comp> comps_;
};

// Loads on `wet` (inertial frame) about `origin`, inertial axes.
// snap.wetted: the panels of `wet` with the incident pressure (hydrostatic included) at t.
void wetted_panels(const WetSurface& wet, const Waves& waves, double t,
                   const IncidentPressureOptions& opt, FrameSnapshot& snap);

PressureLoads incident_pressure_loads(const WetSurface& wet, const Waves& waves, double t,
                                      const Vec3& origin, const IncidentPressureOptions& opt);

// Any pressure field p(x) integrated the same way.
Vec6 integrate_pressure(const WetSurface& wet, const std::function<double(const Vec3&)>& p,
                        const Vec3& origin, int degree);

}  // namespace bs::hydro
