// Radiation and diffraction of the floating hemisphere on a COARSE discretization (unit tier):
// heave added mass and damping at ka = 1 against Hulme (1982, the CSV in the reference folder),
// the impulsive (infinite-frequency) added mass against the exact 0.5, and the Haskind
// relation between the diffraction exciting force and the radiation damping computed by the
// same code. The coarse tolerances here are wider than the (5 % / 10 %), which the
// full-resolution versions in validate/ check; docs/validation.md lists both measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bim/forced.hpp"
#include "bim/hulme.hpp"
#include "bim/maruo.hpp"
#include "bim/studies.hpp"
#include "core/error.hpp"
#include "geometry/hull.hpp"

namespace bs::bim {
namespace {

using test::hulme;

StudyConfig coarse() {
  StudyConfig c;
  c.radius = 1.0;
  c.freeboard = 0.4;
  c.radial = 12;
  c.vertical = 6;
  c.nodes_per_wavelength = 10;
  c.inner_radius = 0.5;
  c.beach_width = 1.0;
  c.near_spacing = 0.25;
  c.periods = 6;
  c.fit_periods = 3;
  c.steps_per_period = 60;
  return c;
}

TEST(Radiation, CoarseHeaveAgainstHulmeAndHaskind) {
  auto h = hulme();
  ASSERT_TRUE(h.count(1.0));
  const double A_ref = h[1.0].first, B_ref = h[1.0].second;
  StudyConfig c = coarse();
  RadiationResult r = run_radiation(c, "heave", 1.0, 0.02);
  std::printf(
      "coarse heave ka 1: A %.4f (Hulme %.4f, %+.1f %%), B %.4f (Hulme %.4f, %+.1f %%), "
      "A_inf %.4f (exact 0.5), N %d, %.1f s\n",
      r.added_mass, A_ref, 100 * (r.added_mass / A_ref - 1), r.damping, B_ref,
      100 * (r.damping / B_ref - 1), r.added_mass_inf, r.unknowns, r.wall_s);
  EXPECT_NEAR(r.added_mass, A_ref, 0.15 * A_ref);
  EXPECT_NEAR(r.damping, B_ref, 0.15 * B_ref);
  EXPECT_NEAR(r.added_mass_inf, 0.5, 0.05);

  DiffractionResult d = run_diffraction(c, 1.0, 0.01);
  const double rho = c.rho, g = c.g, w = d.omega;
  const double B_haskind = w * w * w * d.heave_amp * d.heave_amp / (2 * rho * g * g * g);
  const double norm = rho * 2.0 / 3.0 * kPi * w;
  std::printf(
      "coarse diffraction ka 1: |X3| %.1f N/m (FK alone %.1f), phase %.1f deg; Haskind "
      "B %.4f vs radiation B %.4f (%+.1f %%)\n",
      d.heave_amp, d.heave_fk_amp, d.heave_phase_deg, B_haskind / norm, r.damping,
      100 * (B_haskind / norm / r.damping - 1));
  EXPECT_NEAR(B_haskind / norm, r.damping, 0.10 * r.damping);
}

// Mean drift force on the fixed hemisphere: the near-field pressure integral the model applies,
// with the two quadratic terms the weak-scatterer pressure leaves out (waterline band of the
// disturbance, -rho/2 |grad phi_1|^2), against the far-field momentum flux through a control
// circle of the same solution (Maruo). The two are independent evaluations of one quantity; the
// full-resolution table over ka is in docs/validation.md.
TEST(Diffraction, CoarseMeanDriftNearFieldMatchesFarField) {
  StudyConfig c = coarse();
  c.inner_radius = 0.6;
  c.far_field_radius = 3.0;
  const double a = 0.01;
  DiffractionResult d = run_diffraction(c, 1.0, a);
  const double scale = c.rho * c.g * a * a * c.radius;  // F / (rho g a^2 R)
  const double near = d.mean_force / scale;
  const double quad = (d.mean_waterline + d.mean_velocity_squared) / scale;
  const double far = d.mean_far_field / scale;
  std::printf(
      "coarse drift ka 1: near %.4f, + waterline and |grad phi|^2 %.4f = %.4f, far field %.4f "
      "(%+.1f %%), %.1f s\n",
      near, quad, near + quad, far, 100 * ((near + quad) / far - 1), d.wall_s);
  ASSERT_GT(far, 0.1);  // down-wave (0.49 on the finer grid of docs/validation.md)
  EXPECT_NEAR(near + quad, far, 0.10 * far);
  // The same far field from the linear wave field alone (Maruo): the fixed body absorbs
  // nothing, so the scattered waves' power and their interference with the incident wave's
  // cancel, and the force is the near field's (on this coarse grid, 10 nodes per wavelength and
  // two rings in the annulus: 0.481 against 0.516 near and 0.538 probe; docs/validation.md has
  // the default grid).
  const double maruo = d.mean_maruo / scale;
  std::printf("coarse drift ka 1: Maruo %.4f; scattered power %.4g W, interference %.4g W\n", maruo,
              d.radiated_power, d.interference_power);
  EXPECT_NEAR(d.interference_power, -d.radiated_power, 0.05 * d.radiated_power);
  EXPECT_NEAR(maruo, near + quad, 0.10 * (near + quad));
}

}  // namespace
}  // namespace bs::bim

namespace bs::bim {
namespace {

// The far-field probe's control circle must stay in the undamped inner region: a circle that
// reaches the numerical beach measured -12 / -44 / -96 % of the drift force at ka 1 / 1.5 / 2
// (radius 4 R); such a radius is refused with the largest valid one named.
TEST(Diffraction, FarFieldCircleOnTheBeachIsRefused) {
  StudyConfig c;  // the commands' defaults: 30 nodes per wavelength, inner region 0.6 wavelengths
  c.far_field_radius = 4.0;
  for (double ka : {1.0, 1.5, 2.0}) {
    const double omega = std::sqrt(ka * c.g / c.radius);
    try {
      make_options(c, omega);
      ADD_FAILURE() << "ka " << ka << ": a 4 R circle was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("hydro.bim.far_field_radius"), std::string::npos) << m;
      EXPECT_NE(m.find("largest valid radius"), std::string::npos) << m;
    }
  }
  // Inside the inner region (ka 1: undamped out to 0.6 x 2 pi = 3.77 m) it is kept.
  c.far_field_radius = 3.0;
  EXPECT_EQ(make_options(c, std::sqrt(c.g / c.radius)).far_field_radius, 3.0);
}

}  // namespace
}  // namespace bs::bim

namespace bs::bim {
namespace {

// Mean surge force of the hemisphere forced in surge and heave a quarter period apart in calm
// water (its radiated waves are stronger on one side), near field (pressure integral with the
// quadratic terms) and far field (momentum flux through the circle).
struct NearFar {
  double near = 0, far = 0, maruo = 0;  // maruo: the far field from the linear wave field
};
// heave leads surge by `lead` (rad); memory_rate and impulsive as the hydro.bim options.
NearFar surge_heave_mean_force(StudyConfig c, double ka, const std::string& memory_rate,
                               double lead = kPi / 2, bool convective = false) {
  c.memory_rate_following = memory_rate == "following";
  c.memory_rate_reciprocal = memory_rate == "reciprocal";
  c.impulsive_convective = convective;
  const double w = std::sqrt(ka * c.g / c.radius), T = 2 * kPi / w, a = 0.02 * c.radius;
  const BimOptions o = make_options(c, w);
  const geom::PanelMesh hull =
      geom::hemisphere_panels(c.radius, c.freeboard, c.radial, c.vertical, true);
  WeakScatterer bim(o, Waves(), &hull);
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    double rd, rdd;
    const double r = start_ramp(t, 2 * T, &rd, &rdd), s = std::sin(w * t), co = std::cos(w * t);
    const double s3 = std::sin(w * t + lead), c3 = std::cos(w * t + lead);
    m.body.x << a * r * s, 0, a * r * s3;
    m.body.V << a * (rd * s + r * w * co), 0, a * (rd * s3 + r * w * c3);
    m.accel.head<3>() << a * (rdd * s + 2 * rd * w * co - r * w * w * s), 0,
        a * (rdd * s3 + 2 * rd * w * c3 - r * w * w * s3);
    return m;
  };
  const int spp = time_steps(bim, c, T);
  ForcedRun run(bim, motion, T / spp);
  std::vector<double> ts, fn, ff;
  MaruoRecorder maruo(bim, w, Vec2::Zero(), c.radius);
  for (int n = 0; n <= c.periods * spp; ++n) {
    run.step();
    if (run.time() >= (c.periods - c.fit_periods) * T - 1e-9 * T)
      maruo.add(run.time(), run.state());
    if (run.loads_time() < (c.periods - c.fit_periods) * T - 1e-9 * T) continue;
    const BimLoads& L = run.loads();
    ts.push_back(run.loads_time());
    fn.push_back((L.total() - L.added_mass * run.motion_at_loads().accel + L.waterline_disturbance +
                  L.velocity_squared)(0));
    ff.push_back(L.far_field.x());
  }
  const double scale = c.rho * c.g * a * a * c.radius;
  double far_maruo = std::numeric_limits<double>::quiet_NaN();  // no annulus on a small grid
  try {
    far_maruo = maruo.result().force.x() / scale;
  } catch (const std::invalid_argument&) {
  }
  return {window_mean(ts, fn) / scale, window_mean(ts, ff) / scale, far_maruo};
}

// The memory-rate problem's hull condition drops the moving hull's (W x n) . grad phi_M +
// n . H_M V_p; in calm water they are all that moves phi_M,t on the hull, and dropping them
// doubles the near-field mean force (ka 1.6, default grid: 0.77 against 0.37 far field and 0.39
// from the Haskind-Kochin relation of the same code's X and B; docs/validation.md). Kept by
// reciprocity (hydro.bim.memory_rate = "reciprocal") the near field comes to the far field
// with the hull's panel convergence (0.51 / 0.46 / 0.42 at 12 / 24 / 36 sections); here, coarse,
// it must close at least half of the gap, and the following form must agree with it.
TEST(Radiation, MovingHullMeanForceKeepsTheMemoryRateHullTerms) {
  StudyConfig c = coarse();
  c.far_field_radius = 2.0;
  c.inner_radius = 0.6;
  const NearFar bp = surge_heave_mean_force(c, 1.6, "boundary-problem");
  const NearFar rc = surge_heave_mean_force(c, 1.6, "reciprocal");
  const NearFar fo = surge_heave_mean_force(c, 1.6, "following");
  std::printf(
      "surge + heave in calm water, ka 1.6, coarse: near field boundary-problem %.4f, "
      "reciprocal %.4f, following %.4f; far field %.4f\n",
      bp.near, rc.near, fo.near, rc.far);
  ASSERT_GT(rc.far, 0.1);
  EXPECT_GT(bp.near - rc.far, 0.5 * rc.far);  // the dropped terms are not small
  EXPECT_LT(std::abs(rc.near - rc.far), 0.5 * std::abs(bp.near - rc.far));
  EXPECT_NEAR(fo.near, rc.near, 0.05 * rc.near);
  EXPECT_NEAR(bp.far, rc.far, 1e-3 * rc.far);  // a property of the wave field
}

// The same hemisphere forced in surge and heave in phase: its radiated waves' mean force from
// linear theory alone, by the Haskind relation (the radiated far field of mode j is the exciting
// force X_j of the wave from the opposite direction, up to one complex factor) and the momentum
// flux of their sum: F = B33 w^2 a^2 |X1| cos(phase X3 - phase X1) / (2 c |X3|), c = g / w, from
// the same code's B33 and X. With the Kirchhoff coupling (the default) the impulsive pressure's
// velocity part misses -rho int (V_p . grad psi) N dS, which in phase is the largest part
// (+0.74 rho g a^2 R at ka 1.2): the near field comes out of the wrong sign. The complete form
// (reciprocal memory rate, convective impulsive velocity) lands within 2 % here. The far field
// from the linear wave field (Maruo, bim/maruo.hpp) agrees with it; the momentum-flux probe
// reads 0.31-0.35 against 0.48 (docs/validation.md).
TEST(Radiation, InPhaseSurgeHeaveMeanForceMatchesHaskindKochin) {
  StudyConfig c = coarse();
  c.inner_radius = 0.6;
  c.nodes_per_wavelength = 15;  // the complete near field: -1.8 % here, -21 % at 10
  const double ka = 1.2, a = 0.02 * c.radius;
  const RadiationResult heave = run_radiation(c, "heave", ka, a);
  const DiffractionResult x = run_diffraction(c, ka, 0.01);
  const double w = heave.omega, cph = c.g / w;
  const double dphi = (x.heave_phase_deg - x.surge_phase_deg) * kPi / 180;
  const double F = heave.B * w * w * a * a * x.surge_amp * std::cos(dphi) / (2 * cph * x.heave_amp);
  const double ref = F / (c.rho * c.g * a * a * c.radius);
  const NearFar kirchhoff = surge_heave_mean_force(c, ka, "boundary-problem", 0.0, false);
  const NearFar complete = surge_heave_mean_force(c, ka, "reciprocal", 0.0, true);
  std::printf(
      "surge + heave in phase, ka 1.2, coarse: Haskind-Kochin %.4f; near field default %.4f, "
      "reciprocal + convective %.4f (%+.1f %%); far field: probe %.4f, Maruo %.4f (%+.1f %%)\n",
      ref, kirchhoff.near, complete.near, 100 * (complete.near / ref - 1), complete.far,
      complete.maruo, 100 * (complete.maruo / ref - 1));
  ASSERT_GT(ref, 0.2);
  EXPECT_NEAR(complete.near, ref, 0.2 * ref);
  // The far field from the linear wave field is the same linear theory by another route (the
  // waves on the free surface, not the body's X and B); the momentum-flux probe is not (it
  // reads 0.31-0.35 here).
  EXPECT_NEAR(complete.maruo, ref, 0.1 * ref);
  EXPECT_NEAR(kirchhoff.maruo, complete.maruo, 0.02 * complete.maruo);  // the wave field's
  EXPECT_GT(std::abs(kirchhoff.near - ref), 0.5 * ref);
}

}  // namespace
}  // namespace bs::bim
