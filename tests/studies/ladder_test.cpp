// The fidelity ladder at small amplitude (A = 5 mm, Case III, a soft mooring of 2 N/m and 5 N s/m
// holding the free surge mode, which linear radiation leaves undamped at zero frequency): the
// cummins model in the time domain (linear restoring, no drag) against its own database's
// frequency-domain RAO at table frequencies away from the pitch resonance, surge, heave and pitch
// within 5 % (measured 2026-12-25: within 4.3 %; the rest is the database's own Kramers-Kronig
// inconsistency: A(w) from the forced runs against A(inf) - (1/w) int K sin(w t) dt from its
// truncated B(w), up to 7 % in surge at the top of the table).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hydrodb/bemio_h5.hpp"
#include "physics/simulation.hpp"

namespace bs {
namespace {

const std::string kRoot = BUOYSCOPE_SOURCE_DIR;

// Amplitude of y at frequency w over the samples (a + b t + c cos + d sin).
double amplitude(const std::vector<double>& t, const std::vector<double>& y, double w) {
  MatX M(t.size(), 4);
  VecX b(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    M.row(i) << 1, t[i], std::cos(w * t[i]), std::sin(w * t[i]);
    b(i) = y[i];
  }
  const VecX c = M.colPivHouseholderQr().solve(b);
  return std::hypot(c(2), c(3));
}

TEST(Ladder, CumminsTimeDomainMatchesItsDatabaseRao) {
  const std::string db_path = kRoot + "/assets/databases/case3-hull.h5";
  const hydrodb::HydroDatabase db = hydrodb::read_bemio(db_path);
  const std::string path = kRoot + "/assets/scenarios/case3-no-pendulum.toml";
  Mat6 Ce = Mat6::Zero(), Be = Mat6::Zero();
  Ce(0, 0) = Ce(1, 1) = 2;
  Be(0, 0) = Be(1, 1) = 5;
  for (int k : {1, 2, 5}) {  // 3.75, 4.5 and 6.75 rad/s (the pitch resonance is at 4.99)
    const double w = db.omega[k], A = 0.005;
    Scenario p = Scenario::load_file(path);
    p.set("hydro.model", std::string("cummins"));
    p.set("hydro.database", db_path);
    p.set("hydro.cummins.restoring", std::string("linear"));
    p.set("hydro.cummins.drag", false);
    p.set("external.mooring_stiffness", 2.0);
    p.set("external.mooring_damping", 5.0);
    p.set("waves.frequency_hz", w / (2 * kPi));
    p.set("waves.amplitude", A);
    auto model = std::make_shared<const Model>(Model::build(p, path));
    Simulation sim(model);
    std::vector<double> t, x, z, th;
    sim.advance_to(60.0, 20.0, [&](const Sample& s) {
      if (s.t < 30) return;
      t.push_back(s.t);
      x.push_back(s.position.x());
      z.push_back(s.position.z());
      th.push_back(s.euler.y());
    });
    const hydrodb::Vec6c xi = db.rao(k, 0, Be, Ce) * A;
    const double ax = amplitude(t, x, w), az = amplitude(t, z, w), ap = amplitude(t, th, w);
    std::printf("%.3f Hz: surge %.3f mm (RAO %.3f), heave %.3f (%.3f), pitch %.3f deg (%.3f)\n",
                w / (2 * kPi), 1e3 * ax, 1e3 * std::abs(xi(0)), 1e3 * az, 1e3 * std::abs(xi(2)),
                ap / kDegToRad, std::abs(xi(4)) / kDegToRad);
    EXPECT_NEAR(ax, std::abs(xi(0)), 0.05 * std::abs(xi(0)));
    EXPECT_NEAR(az, std::abs(xi(2)), 0.05 * std::abs(xi(2)));
    EXPECT_NEAR(ap, std::abs(xi(4)), 0.05 * std::abs(xi(4)));
  }
}

// The two fast rungs against each other, as shipped (the froude-krylov model given the hull's
// database: its B(w), A(w) - A(inf) and scattering excitation; cummins with calm restoring and
// the normal drag), A = 5 mm, soft-moored as above, away from the pitch (0.79 Hz) and heave
// (1.02 Hz) resonances: surge, heave and pitch within 5 % (measured 2026-12-25, 40 s runs,
// the ladder script: within 2.7 % at 0.6 and 0.9 Hz; the weak-scatterer within 1.4 % of
// froude-krylov there, docs/validation.md "The small-amplitude ladder").
TEST(Ladder, FroudeKrylovWithTheDatabaseMatchesCummins) {
  const std::string path = kRoot + "/assets/scenarios/case3-no-pendulum.toml";
  for (double f : {0.6, 0.9}) {
    double amp[2][3] = {};
    for (int r = 0; r < 2; ++r) {
      Scenario p = Scenario::load_file(path);
      p.set("hydro.model", std::string(r == 0 ? "cummins" : "froude-krylov"));
      p.set("external.mooring_stiffness", 2.0);
      p.set("external.mooring_damping", 5.0);
      p.set("waves.frequency_hz", f);
      p.set("waves.amplitude", 0.005);
      p.set("solver.steps_per_period", std::int64_t{100});
      auto model = std::make_shared<const Model>(Model::build(p, path));
      Simulation sim(model);
      std::vector<double> t, x, z, th;
      sim.advance_to(40.0, 20.0, [&](const Sample& s) {
        if (s.t < 20) return;
        t.push_back(s.t);
        x.push_back(s.position.x());
        z.push_back(s.position.z());
        th.push_back(s.euler.y());
      });
      const double w = 2 * kPi * f;
      amp[r][0] = amplitude(t, x, w);
      amp[r][1] = amplitude(t, z, w);
      amp[r][2] = amplitude(t, th, w);
    }
    std::printf(
        "%.2f Hz: surge %.3f / %.3f mm, heave %.3f / %.3f mm, pitch %.3f / %.3f deg "
        "(cummins / froude-krylov)\n",
        f, 1e3 * amp[0][0], 1e3 * amp[1][0], 1e3 * amp[0][1], 1e3 * amp[1][1],
        amp[0][2] / kDegToRad, amp[1][2] / kDegToRad);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(amp[1][i], amp[0][i], 0.05 * amp[0][i]) << f << " " << i;
  }
}

}  // namespace
}  // namespace bs
