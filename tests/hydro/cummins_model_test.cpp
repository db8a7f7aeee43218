// The cummins model's radiation memory against its own database: a heave oscillation at a
// table frequency takes the damping force -B33(w) z' from the convolution of K(t), and a steady
// drift takes (almost) none, since B(0) = 0. The database is made here: a triangle B(w) and
// A(inf); A(w) is not needed for these checks (the in-phase part is fitted).
#include "hydro/cummins_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/run_analysis.hpp"
#include "core/error.hpp"
#include "core/params.hpp"

using namespace bs;
using namespace bs::hydro;

namespace {
const std::string kCase3 =
    std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/case3-no-pendulum.toml";

// Heave and surge damping triangles peaking at 6 rad/s, the excitation zero, on 24 frequencies.
hydrodb::HydroDatabase triangle_database(double volume) {
  hydrodb::HydroDatabase db;
  db.volume = volume;
  for (int i = 1; i <= 24; ++i) {
    const double w = 0.5 * i;
    db.omega.push_back(w);
    Mat6 B = Mat6::Zero();
    B(2, 2) = 50 * (w <= 6 ? w / 6 : std::max(0.0, (12 - w) / 6));
    B(0, 0) = 30 * (w <= 6 ? w / 6 : std::max(0.0, (12 - w) / 6));
    db.damping.push_back(B);
    db.added_mass.push_back(Mat6::Identity() * 10);
  }
  db.added_mass_inf = Mat6::Identity() * 10;
  db.beta = {0.0};
  db.excitation.assign(1, std::vector<hydrodb::Vec6c>(db.omega.size(), hydrodb::Vec6c::Zero()));
  hydrodb::impulse_response(db, 0.02, 40);
  return db;
}

struct Rig {
  std::shared_ptr<const Model> model;
  std::unique_ptr<CumminsModel> cm;
  Rig() {
    Scenario p = Scenario::load_file(kCase3);
    p.set("waves.type", std::string("none"));
    p.set("hydro.cummins.restoring", std::string("linear"));
    p.set("hydro.cummins.drag", false);
    p.set("hydro.cummins.drift", std::string("none"));  // the triangle database has none
    p.set("hydro.cummins.irf_tolerance", 1e-4);
    p.set("solver.dt", 0.0025);  // the history is sized for this step; run() takes T/200 >= it
    model = std::make_shared<const Model>(Model::build(p, kCase3));
    cm =
        std::make_unique<CumminsModel>(*model, triangle_database(model->total_mass() / model->rho));
  }
  // Runs the motion (inertial velocity of the origin) and returns the memory force's samples.
  std::vector<Vec6> run(const std::function<Vec3(double)>& vel, double dt, int steps) {
    std::vector<double> y(cm->state_size()), yd(cm->state_size());
    cm->initial_state(y.data());
    std::vector<Vec6> f;
    for (int n = 0; n < steps; ++n) {
      BodyKinematics b;
      b.t = n * dt;
      b.position = model->init_position;
      b.v = vel(b.t);
      HydroOutput out;
      cm->evaluate(b, y.data(), out, yd.data());
      f.push_back(out.parts[3]);
      BodyKinematics next = b;
      next.t = (n + 1) * dt;
      next.v = vel(next.t);
      cm->on_step_accepted(next, y.data());
    }
    return f;
  }
};
}  // namespace

TEST(CumminsModel, MemoryOfAHeaveOscillationIsTheDatabaseDamping) {
  Rig s;
  for (double w : {3.0, 6.0, 8.5}) {
    const double T = 2 * kPi / w, dt = T / 200, z0 = 0.01;
    const int steps = 200 * 40;
    auto vel = [&](double t) { return Vec3(0, 0, z0 * w * std::cos(w * t)); };
    const std::vector<Vec6> f = s.run(vel, dt, steps);
    std::vector<double> ts, fz;
    for (int n = steps - 200 * 5; n < steps; ++n) {
      ts.push_back(n * dt);
      fz.push_back(f[n](2));
    }
    // Over whole periods: F = a cos + b sin with a = 2 mean(F cos); -B z' = -B z0 w cos.
    double a = 0;
    for (size_t k = 0; k < ts.size(); ++k) a += 2 * fz[k] * std::cos(w * ts[k]) / ts.size();
    const double B = -a / (z0 * w), B_db = s.cm->database().damping_at(w)(2, 2);
    std::printf("w %.1f rad/s: memory damping %.3f N s/m, database B33 %.3f (%+.2f %%)\n", w, B,
                B_db, 100 * (B / B_db - 1));
    EXPECT_NEAR(B, B_db, 0.01 * 50);
  }
}

TEST(CumminsModel, SteadyDriftTakesNoMemoryForce) {
  Rig s;
  const double U = 0.2, dt = 0.01;
  const std::vector<Vec6> f = s.run([&](double) { return Vec3(U, 0, 0); }, dt, 6000);
  std::printf("memory force on a %.1f m/s drift after 60 s: %.4f N (B11 max x U = %.1f N)\n", U,
              f.back()(0), 30 * U);
  EXPECT_LT(std::abs(f.back()(0)), 0.01 * 30 * U);
}

TEST(CumminsModel, NeedsADatabaseAndSaysSo) {
  Scenario p = Scenario::load_file(kCase3);
  p.set("hydro.model", std::string("cummins"));
  p.set("hydro.database", std::string());
  try {
    Model m = Model::build(p, kCase3);
    CumminsModel c(m);
    FAIL() << "built without a database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hydro.database"), std::string::npos) << e.what();
  }
}

// Every shipped floating scenario, as shipped (cummins, the shipped database, calm-water
// restoring, normal drag), drifts down-wave or within 1 x Stokes of zero: no mean force from the
// damping or drag of an oscillation of zero mean (docs/physics.md "The shipped default model").
// Before: froude-krylov, 10-16 x Stokes down-wave from its body-exact Froude-Krylov pressure alone.
TEST(CumminsModel, ShippedFloatingScenariosDriftDownWaveOrNearZero) {
  for (const char* name : {"default.toml", "case1-pendulum-1kg.toml", "case2-pendulum-0.25kg.toml",
                           "case3-no-pendulum.toml"}) {
    const std::string path = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/" + name;
    Scenario p = Scenario::load_file(path);
    EXPECT_EQ(p.text("hydro.model"), "cummins") << name;
    auto model = std::make_shared<const Model>(Model::build(p, path));
    const RunAnalysis a = bs::test::run_and_analyse(model);
    const double stokes = model->waves.stokes_drift(0.0);
    std::printf("%s: drift %.4f m/s = %.2f x Stokes, encounter %.3f Hz\n", name, a.drift_speed(),
                a.drift_speed() / stokes, a.encounter_frequency_hz());
    EXPECT_GT(a.drift_speed(), -stokes) << name;
  }
}

// The database's mean drift coefficient c and its Froude-Krylov part c_FK: "calm" and "linear"
// restoring take A^2 c; "wave", which integrates the incident pressure on the wetted hull itself
// and so has c_FK's share already, takes only the disturbance's A^2 (c - c_FK); a file without
// c_FK is refused for "wave" (it would count that share twice).
TEST(CumminsModel, WaveRestoringTakesOnlyTheDisturbancePartOfTheDrift) {
  const double A = 0.01, c = 1200, c_fk = 2000;
  auto drift_x = [&](const std::string& restoring, bool with_fk) {
    Scenario p = Scenario::load_file(kCase3);
    p.set("waves.frequency_hz", 1.0);
    p.set("waves.amplitude", A);
    p.set("waves.ramp_periods", 1.0);
    p.set("hydro.cummins.restoring", restoring);
    p.set("hydro.cummins.drift", std::string("database"));
    p.set("hydro.cummins.drag", false);
    const Model m = Model::build(p, kCase3);
    hydrodb::HydroDatabase db = triangle_database(m.total_mass() / m.rho);
    db.excitation_fk = db.excitation;
    db.drift_free_near.assign(1, std::vector<Vec6>(db.omega.size(), Vec6::Zero()));
    db.drift_free_fk = db.drift_free_near;
    for (size_t k = 0; k < db.omega.size(); ++k) {
      db.drift_free_near[0][k](0) = c;
      db.drift_free_fk[0][k](0) = c_fk;
    }
    if (!with_fk) db.drift_free_fk.clear();
    CumminsModel cm(m, db);
    std::vector<double> y(cm.state_size()), yd(cm.state_size());
    cm.initial_state(y.data());
    BodyKinematics b;
    b.t = 5.0;  // past the ramp
    b.position = m.init_position;
    HydroOutput out;
    cm.evaluate(b, y.data(), out, yd.data());
    const auto parts = cm.load_parts();
    for (size_t i = 0; i < parts.size(); ++i)
      if (parts[i].name == "drift") return out.parts[i](0);
    ADD_FAILURE() << "no drift part";
    return 0.0;
  };
  EXPECT_NEAR(drift_x("calm", true), A * A * c, 1e-9);
  EXPECT_NEAR(drift_x("linear", false), A * A * c, 1e-9);
  EXPECT_NEAR(drift_x("wave", true), A * A * (c - c_fk), 1e-9);
  try {
    drift_x("wave", false);
    ADD_FAILURE() << "restoring = wave took a drift coefficient without its Froude-Krylov part";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Froude-Krylov part of its mean drift"), std::string::npos)
        << e.what();
  }
}

// A fast drift moves the encounter frequency off the wave frequency where the database's
// zero-speed coefficients were read: Case III in 3.2 cm waves at 1.0 Hz drifts at ~0.2 m/s and
// meets them at ~0.87 Hz (13 % off), which the summary says; at 0.6 Hz (0.1 % off) it says nothing.
TEST(CumminsModel, FastDriftWarnsThatTheCoefficientsAreZeroSpeed) {
  for (double f : {0.6, 1.0}) {
    Scenario p = Scenario::load_file(kCase3);
    p.set("waves.frequency_hz", f);
    p.set("waves.amplitude", 0.032);
    auto model = std::make_shared<const Model>(Model::build(p, kCase3));
    const RunAnalysis a = bs::test::run_and_analyse(model);
    const std::string w = a.coefficient_warning();
    std::printf("%.1f Hz: encounter %.3f Hz; warning: %s\n", f, a.encounter_frequency_hz(),
                w.empty() ? "(none)" : w.c_str());
    EXPECT_EQ(w.empty(), f < 0.8) << w;
    EXPECT_EQ(a.json().find("coefficient_warning") == std::string::npos, f < 0.8);
  }
}
