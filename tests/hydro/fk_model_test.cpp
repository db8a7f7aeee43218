// The "froude-krylov" model coupled to the 7-DOF dynamics on the shipped Case III scenario:
// free-decay frequencies inside the experimental bands (docs/physics.md "Reference facts and
// assumptions": pitch 0.79-0.81 Hz with the calibrated gyration radius; heave: the linear
// prediction from the exact C33 and A33(inf) and the experiment's 0.99 +- 0.02 Hz - see the note in
// the test), the hull settling with the waterline at the equator, and the regular-wave pitch
// response peaking near the pitch natural frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/run_analysis.hpp"
#include "hydro/decay.hpp"
#include "hydro/fk_model.hpp"
#include "physics/analysis.hpp"
#include "physics/simulation.hpp"

using namespace bs;
using namespace bs::hydro;

namespace {
const std::string kCase3 =
    std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/case3-no-pendulum.toml";

// A shipped scenario run with the froude-krylov model (the shipped floating scenarios name
// cummins; this file tests the froude-krylov rung).
Scenario fk_scenario(const std::string& path) {
  Scenario p = Scenario::load_file(path);
  p.set("hydro.model", std::string("froude-krylov"));
  p.set("hydro.database", std::string());
  return p;
}

using test::run_and_analyse;
}  // namespace

TEST(FkModel, CaseThreeDecayFrequenciesInBands) {
  Scenario p = fk_scenario(kCase3);
  ASSERT_EQ(p.text("hydro.model"), "froude-krylov");
  DecayRun heave = run_decay(p, kCase3, DecayMode::Heave, 0.03, 8.0);
  DecayRun pitch = run_decay(p, kCase3, DecayMode::Pitch, 0.1, 8.0);
  DecayRun roll = run_decay(p, kCase3, DecayMode::Roll, 0.1, 8.0);
  std::printf(
      "Case III decay: heave %.4f Hz (zeta %.4f), pitch %.4f Hz (zeta %.5f), roll %.4f Hz\n",
      heave.result.damped_frequency_hz, heave.result.damping_ratio,
      pitch.result.damped_frequency_hz, pitch.result.damping_ratio,
      roll.result.damped_frequency_hz);
  // Heave is not calibrated (mass = displacement): it follows from C33 = rho g pi a^2
  // and A33(inf) = rho pi a^3 / 3, both now within 0.2 % of exact, and the damping. That gives
  // 0.993 Hz, 0.003 Hz above the 0.95-0.99 band (the earlier 0.989 Hz came from a 2.35 %
  // too-large added mass) and inside the experiment's 0.99 +- 0.02 Hz (docs/validation.md).
  const double a = 0.25, rho = 1000, g = 9.81, m = 32.7249;
  const double wn = std::sqrt(rho * g * kPi * a * a / (m + rho * kPi * a * a * a / 3));
  const double zeta = heave.result.damping_ratio;
  const double f_lin = wn * std::sqrt(1 - zeta * zeta) / (2 * kPi);
  std::printf("heave: linear prediction %.4f Hz (zeta %.4f), measured %.4f Hz (%+.2f %%)\n", f_lin,
              zeta, heave.result.damped_frequency_hz,
              100 * (heave.result.damped_frequency_hz / f_lin - 1));
  EXPECT_NEAR(heave.result.damped_frequency_hz, f_lin, 0.005 * f_lin);
  EXPECT_NEAR(heave.result.damped_frequency_hz, 0.99, 0.02);
  EXPECT_GE(pitch.result.damped_frequency_hz, 0.79);
  EXPECT_LE(pitch.result.damped_frequency_hz, 0.81);
  EXPECT_NEAR(roll.result.damped_frequency_hz, pitch.result.damped_frequency_hz, 1e-3);
  EXPECT_GT(heave.result.damping_ratio, 0.03);  // Hulme damping + drag
  EXPECT_GE(pitch.result.zero_crossings, 10);
}

TEST(FkModel, CaseThreeSettlesWithWaterlineAtEquator) {
  Scenario p = fk_scenario(kCase3);
  p.set("waves.type", std::string("none"));
  p.set("initial.position", std::vector<double>{0, 0, 0.02});
  p.set("solver.dt", 0.0125);
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation sim(model);
  sim.advance_to(25.0, 0, nullptr);
  const double z = sim.sample_now().position.z();
  std::printf("Case III after 25 s of heave decay from +2 cm: z = %.3e m\n", z);
  EXPECT_LT(std::abs(z), 1e-3);
}

TEST(FkModel, PitchResponsePeaksNearNaturalFrequency) {
  Scenario p = fk_scenario(kCase3);
  const double fn = run_decay(p, kCase3, DecayMode::Pitch, 0.1, 8.0).result.damped_frequency_hz;
  double best = 0, f_best = 0, fe_best = 0, rao_lo = 0, rao_hi = 0;
  for (double f : {0.65, 0.72, 0.78, 0.82, 0.88, 1.0}) {
    Scenario q = p;
    q.set("waves.frequency_hz", f);
    q.set("waves.amplitude", 0.031);
    q.set("solver.duration", 30.0);
    auto model = std::make_shared<const Model>(Model::build(q, kCase3));
    RunAnalysis a = run_and_analyse(model);
    const double rao = a.pitch_amplitude() / (model->waves.k() * model->waves.amplitude());
    std::printf("f %.2f Hz: pitch RAO %.3f, drift %.4f m/s, encounter %.3f Hz\n", f, rao,
                a.drift_speed(), a.encounter_frequency_hz());
    if (f == 0.65) rao_lo = rao;
    if (f == 1.0) rao_hi = rao;
    if (rao > best) {
      best = rao;
      f_best = f;
      fe_best = a.encounter_frequency_hz();
    }
  }
  std::printf("peak at %.2f Hz (encounter %.3f Hz), pitch natural frequency %.3f Hz\n", f_best,
              fe_best, fn);
  // The response peaks where the body meets the waves at its pitch resonance: the encounter
  // frequency of the peak, not its wave frequency, is near fn (the drift lowers the encounter
  // frequency; how far depends on the drift, which this model overestimates - docs/physics.md
  // "Froude-Krylov model"; with the damping in body axes the peak's wave frequency was within
  // 0.05 Hz of fn, in inertial axes it is 0.88 Hz, met at 0.78-0.80 Hz). The 1.0 Hz wave is met
  // at 0.85 Hz, still on the resonance's flank (RAO 7.6 against the peak's 11.1 with the normal
  // drag; 1.5 x with the panel drag, whose larger drift pulled it nearer to fn).
  EXPECT_NEAR(fe_best, fn, 0.05);
  EXPECT_LT(fe_best, fn + 0.01);
  EXPECT_GT(fe_best, fn - 0.1);
  EXPECT_GT(best, 1.5 * rao_lo);
  EXPECT_GT(best, 1.2 * rao_hi);
}

TEST(FkModel, StateRestoreReproducesRunAndAddedMassUpdates) {
  Scenario p = fk_scenario(kCase3);
  p.set("hydro.added_mass_interval", std::int64_t(7));
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation a(model);
  a.advance_to(4.0, 0, nullptr);
  const State saved = a.state();
  a.advance_to(6.0, 0, nullptr);
  Simulation b(model);
  b.set_state(saved);
  b.advance_to(6.0, 0, nullptr);
  EXPECT_TRUE((a.state().y.array() == b.state().y.array()).all());
  auto* fk = dynamic_cast<FroudeKrylovModel*>(&a.hydro());
  ASSERT_NE(fk, nullptr);
  EXPECT_EQ(fk->added_mass_updates(), static_cast<int>(a.state().step / 7));
}

TEST(FkModel, SnapshotCarriesWettedPanelsAndPressures) {
  Scenario p = fk_scenario(kCase3);
  p.set("waves.type", std::string("none"));
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation sim(model);
  sim.step();
  FrameSnapshot s = sim.snapshot_at(sim.time());
  ASSERT_FALSE(s.wetted.empty());
  double area = 0;
  for (const auto& w : s.wetted) {
    geom::PanelGeom g = geom::polygon_geometry(w.polygon);
    area += g.area;
    EXPECT_NEAR(w.pressure, -1000 * 9.81 * g.centroid.z(), 1e-6);
  }
  EXPECT_NEAR(area, 2 * kPi * 0.0625, 0.01 * 2 * kPi * 0.0625);  // wet hemisphere 2 pi a^2
}

namespace {

// Welch estimate of the one-sided spectral density of x (sampled at fs): Hann-windowed segments
// of n samples, half overlapping, periodograms by direct DFT, averaged. Bin j is at j fs / n.
std::vector<double> welch(const std::vector<double>& x, double fs, int n) {
  std::vector<double> w(static_cast<size_t>(n)), psd(static_cast<size_t>(n / 2 + 1), 0.0);
  double u = 0;
  for (int i = 0; i < n; ++i) {
    w[static_cast<size_t>(i)] = 0.5 * (1 - std::cos(2 * kPi * i / n));
    u += w[static_cast<size_t>(i)] * w[static_cast<size_t>(i)];
  }
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  int segments = 0;
  for (size_t s = 0; s + static_cast<size_t>(n) <= x.size(); s += static_cast<size_t>(n / 2)) {
    ++segments;
    for (int j = 0; j <= n / 2; ++j) {
      double re = 0, im = 0;
      for (int i = 0; i < n; ++i) {
        const double v = (x[s + static_cast<size_t>(i)] - mean) * w[static_cast<size_t>(i)];
        re += v * std::cos(2 * kPi * j * i / n);
        im -= v * std::sin(2 * kPi * j * i / n);
      }
      psd[static_cast<size_t>(j)] +=
          (j == 0 || j == n / 2 ? 1 : 2) * (re * re + im * im) / (fs * u);
    }
  }
  for (double& p : psd) p /= segments;
  return psd;
}

struct IrregularRun {
  std::shared_ptr<const Model> model;
  std::vector<double> t, eta_hull, eta_fixed, pitch;
};

// A JONSWAP sea on the Case I buoy (froude-krylov), over the ramp and one repeat period.
IrregularRun irregular_run(std::int64_t seed, double length = 0) {
  Scenario p = fk_scenario(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.set("waves.type", std::string("jonswap"));
  p.set("waves.components", std::int64_t{40});
  p.set("waves.tp", 1.0);  // fp = 1 Hz: the centre of a 0.2 Hz Welch bin
  p.set("waves.seed", seed);
  p.set("solver.steps_per_period", std::int64_t{30});
  IrregularRun r;
  r.model = std::make_shared<const Model>(Model::build(p, "test"));
  const Model& m = *r.model;
  const double t0 = m.waves.ramp_time(), t1 = t0 + (length > 0 ? length : m.sea.repeat_period);
  Simulation sim(r.model);
  sim.advance_to(t1, m.output_rate, [&](const Sample& s) {
    if (s.t < t0 - 1e-9 || s.t >= t1 - 1e-9) return;
    r.t.push_back(s.t);
    r.eta_hull.push_back(s.wave_elevation);
    r.eta_fixed.push_back(m.waves.elevation(0.0, 0.0, s.t));
    r.pitch.push_back(s.euler.y());
  });
  return r;
}

double significant_height(const std::vector<double>& x) {
  double mean = 0, var = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) var += (v - mean) * (v - mean);
  return 4 * std::sqrt(var / static_cast<double>(x.size()));
}

}  // namespace

// The elevation over a long irregular froude-krylov run (the ramp and one repeat period, 16 s): Hs
// within 3 % of waves.hs at a fixed point (5 % at the hull, which drifts 0.4 m and sees the sea
// Doppler-shifted), the Welch spectrum peaking in the bin of 1/tp; the same seed gives the same
// run, another seed another.
TEST(FkModel, IrregularSeaHasTargetHsAndPeak) {
  IrregularRun a = irregular_run(7);
  const Model& m = *a.model;
  ASSERT_EQ(m.waves.components().size(), 40u);
  ASSERT_EQ(a.t.size(), 320u);  // 20 Hz over the repeat period (16 s)
  const double hs = m.params.real("waves.hs"), fp = 1 / m.params.real("waves.tp");
  const double hs_fixed = significant_height(a.eta_fixed), hs_hull = significant_height(a.eta_hull);
  std::printf("Hs target %.4f m: fixed point %.5f m (%+.2f %%), at the hull %.5f m (%+.2f %%)\n",
              hs, hs_fixed, 100 * (hs_fixed / hs - 1), hs_hull, 100 * (hs_hull / hs - 1));
  EXPECT_NEAR(hs_fixed, hs, 0.03 * hs);
  EXPECT_NEAR(hs_hull, hs, 0.05 * hs);
  const double fs = m.output_rate;
  const int n = 100;  // 5 s segments (5 of them): bins of 0.2 Hz
  for (const auto* x : {&a.eta_fixed, &a.eta_hull}) {
    const std::vector<double> psd = welch(*x, fs, n);
    const size_t peak = static_cast<size_t>(std::max_element(psd.begin(), psd.end()) - psd.begin());
    std::printf("Welch peak bin %zu (%.3f Hz), 1/tp = %.3f Hz\n", peak, peak * fs / n, fp);
    EXPECT_EQ(peak, static_cast<size_t>(std::lround(fp * n / fs)));
  }
  const IrregularRun b = irregular_run(7, 3.0), c = irregular_run(8, 3.0);
  a.pitch.resize(b.pitch.size());
  a.eta_hull.resize(b.eta_hull.size());
  EXPECT_EQ(a.pitch, b.pitch);
  EXPECT_EQ(a.eta_hull, b.eta_hull);
  ASSERT_EQ(c.pitch.size(), a.pitch.size());
  double diff = 0;
  for (size_t i = 0; i < a.pitch.size(); ++i)
    diff = std::max(diff, std::abs(a.pitch[i] - c.pitch[i]));
  EXPECT_GT(diff, 0.01);
}

// The default scenario (the demo's run) drifts down-wave, faster than the Stokes drift, with the
// encounter frequency pulled down towards the pitch resonance; without the momentum change of
// the changing added mass, -(dA/dt) nu, the same run drifts up-wave (docs/physics.md
// "Froude-Krylov model", docs/validation.md "Drift force budget").
TEST(FkModel, DefaultScenarioDriftsDownWaveThroughTheAddedMassRate) {
  const std::string path = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";
  auto drift_of = [&](bool rate, double& fe, double& stokes) {
    Scenario p = fk_scenario(path);
    p.set("hydro.added_mass_rate", rate);
    p.set("solver.duration", 40.0);
    auto model = std::make_shared<const Model>(Model::build(p, path));
    RunAnalysis a = run_and_analyse(model);
    fe = a.encounter_frequency_hz();
    stokes = model->waves.stokes_drift(0.0);
    return a.drift_speed();
  };
  double fe = 0, fe_off = 0, stokes = 0;
  const double u = drift_of(true, fe, stokes), u_off = drift_of(false, fe_off, stokes);
  std::printf(
      "default: drift %.4f m/s (%.1fx Stokes), encounter %.3f Hz; without dA/dt %.4f m/s, "
      "encounter %.3f Hz\n",
      u, u / stokes, fe, u_off, fe_off);
  EXPECT_GT(u, 2.0 * stokes);
  EXPECT_LT(fe, 0.88);  // the 0.9 Hz wave met at a lower frequency, towards the 0.8 Hz resonance
  EXPECT_LT(u_off, u - 2.0 * stokes);
}

namespace {
// The Case III model with a full damping matrix (surge, heave, pitch and their coupling).
struct DampedCase3 {
  std::shared_ptr<const Model> model;
  std::unique_ptr<FroudeKrylovModel> fk;
  explicit DampedCase3(double mean_periods) {
    Scenario p = fk_scenario(kCase3);
    p.set("waves.type", std::string("none"));
    std::vector<double> B(36, 0.0);
    B[0 * 6 + 0] = 40;                // B11, N s/m
    B[0 * 6 + 4] = B[4 * 6 + 0] = 3;  // B15 = B51
    B[2 * 6 + 2] = 50.9;              // B33
    B[4 * 6 + 4] = 1.5;               // B55, N m s
    p.set("hydro.damping", B);
    p.set("hydro.damping_mean_time", mean_periods / 0.8);
    model = std::make_shared<const Model>(Model::build(p, kCase3));
    fk = std::make_unique<FroudeKrylovModel>(*model);
  }
  // Kinematics of heave z0 sin(w t) and pitch th0 cos(w t) (pitch in phase with the heave
  // velocity) on top of a steady surge drift U.
  BodyKinematics at(double t, double w, double U) const {
    const double z0 = 0.02, th0 = 0.3;
    BodyKinematics b;
    b.t = t;
    b.position = model->init_position + Vec3(U * t, 0, z0 * std::sin(w * t));
    const double th = th0 * std::cos(w * t), thd = -th0 * w * std::sin(w * t);
    b.orientation = Quat(Eigen::AngleAxisd(th, Vec3::UnitY()));
    b.R = b.orientation.toRotationMatrix();
    b.v = b.R.transpose() * Vec3(U, 0, z0 * w * std::cos(w * t));
    b.w = Vec3(0, thd, 0);  // about the body y axis, which is the inertial y axis
    return b;
  }
  // The damping part of the load budget in inertial axes.
  Vec6 damping(const BodyKinematics& b, const double* y, double* ydot) {
    HydroOutput out;
    fk->evaluate(b, y, out, ydot);
    Vec6 f;
    f << b.R * out.parts[3].head<3>(), b.R * out.parts[3].tail<3>();
    return f;
  }
};
}  // namespace

// A hull heaving and pitching with zero mean velocity takes no mean force from its linear
// radiation damping: the damping acts in inertial axes, where the oscillation's velocities have
// zero mean. (Applied in body axes, as before 2026-12-25, the same motion took a mean surge
// force of -0.157 N and a mean pitch moment of +0.045 N m: the heave damping tilted with the pitch,
// -B33 z0 w th0 / 2 = -0.77 N alone, partly offset by the surge terms.)
TEST(FkModel, DampingOfAZeroMeanOscillationHasNoMeanForce) {
  DampedCase3 c(0.0);
  const double w = 2 * kPi * 0.8;
  const int n = 400;
  Vec6 mean = Vec6::Zero(), amp = Vec6::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec6 f = c.damping(c.at(i * (2 * kPi / w) / n, w, 0.0), nullptr, nullptr);
    mean += f / n;
    amp = amp.cwiseMax(f.cwiseAbs());
  }
  std::printf(
      "damping of a zero-mean oscillation: mean Fx %.3g N, Fz %.3g N, My %.3g N m "
      "(peaks %.3g, %.3g, %.3g)\n",
      mean(0), mean(2), mean(4), amp(0), amp(2), amp(4));
  EXPECT_GT(amp(2), 1.0);  // the oscillation is damped
  EXPECT_LT(std::abs(mean(0)), 1e-9 * amp(2));
  EXPECT_LT(std::abs(mean(2)), 1e-9 * amp(2));
  EXPECT_LT(std::abs(mean(4)), 1e-9 * amp(2));
}

// The same oscillation on a steady drift U: with the slow mean of the velocity taken out (the
// model's low-pass, in its state), the wave-frequency damping resists the oscillation but not
// the drift; with hydro.damping_mean_time = 0 it brakes the drift by B11 U.
TEST(FkModel, DampingLeavesASteadyDriftAlone) {
  const double w = 2 * kPi * 0.8, T = 2 * kPi / w, U = 0.1;
  for (double periods : {3.0, 0.0}) {
    DampedCase3 c(periods);
    std::vector<double> y(c.fk->state_size()), yd(c.fk->state_size());
    c.fk->initial_state(y.data());
    const int spp = 200, settle = 40, measure = 5;
    const double dt = T / spp;
    double mean_x = 0;
    for (int i = 0; i < (settle + measure) * spp; ++i) {
      const double t = i * dt;
      // Midpoint rule on the filter's twelve entries (the rest have zero rates).
      const Vec6 f = c.damping(c.at(t, w, U), y.data(), yd.data());
      std::vector<double> mid(y);
      for (int k = FroudeKrylovModel::kMean1; k < c.fk->state_size(); ++k)
        mid[k] += 0.5 * dt * yd[k];
      c.damping(c.at(t + 0.5 * dt, w, U), mid.data(), yd.data());
      for (int k = FroudeKrylovModel::kMean1; k < c.fk->state_size(); ++k) y[k] += dt * yd[k];
      if (i >= settle * spp) mean_x += f(0) / (measure * spp);
    }
    std::printf(
        "drift %.2f m/s under damping, mean periods %.0f: mean Fx %.4f N (B11 U = %.1f N)\n", U,
        periods, mean_x, 40 * U);
    if (periods > 0)
      EXPECT_LT(std::abs(mean_x), 0.01 * 40 * U);
    else
      EXPECT_NEAR(mean_x, -40 * U, 0.01 * 40 * U);
  }
}

// The impulse of the changing added mass, A nu, read from one interpolant of the samples: the
// rate of a bounded momentum has no mean, so the mean surge force of a soft-moored hull in small
// waves must not depend on how often A is sampled. Before the fix (the newest sample held on the
// left-hand side, the parabola's slope at t on the right) Case III at 1.1 Hz, 5 mm, took
// 0.085 N at interval 10 against 0.066 N at interval 1.
TEST(FkModel, MeanForceDoesNotDependOnTheAddedMassSampleInterval) {
  auto mean_surge = [&](int interval) {
    Scenario p = fk_scenario(kCase3);
    p.set("hydro.database", std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/databases/case3-hull.h5");
    p.set("waves.frequency_hz", 1.1);
    p.set("waves.amplitude", 0.005);
    p.set("solver.steps_per_period", 120);
    p.set("solver.duration", 40.0);
    p.set("external.mooring_stiffness", 10.0);
    p.set("external.mooring_damping", 25.0);
    p.set("hydro.added_mass_interval", interval);
    auto model = std::make_shared<const Model>(Model::build(p, kCase3));
    RunAnalysis a = run_and_analyse(model);
    const auto& parts = Simulation(model).load_parts();
    double f = 0;
    for (size_t k = 0; k < parts.size(); ++k)
      if (parts[k].name != "external" && parts[k].name != "gravity") f += a.load_mean(k).x();
    return f;
  };
  const double f10 = mean_surge(10), f2 = mean_surge(2);
  std::printf("mean surge force: interval 10 %.4f N, interval 2 %.4f N\n", f10, f2);
  EXPECT_GT(f2, 0.03);  // down-wave: the body-exact Froude-Krylov mean force near heave resonance
  EXPECT_NEAR(f10, f2, 0.003);
}
