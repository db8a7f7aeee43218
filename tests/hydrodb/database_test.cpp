// The database's own mathematics on hand-made tables: the impulse response of a known B(w)
// against its closed form and its back transform, the RAO of one mode against the
// single-degree-of-freedom formula, interpolation at and between table frequencies.
#include "hydrodb/database.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace bs::hydrodb {
namespace {

// A database whose heave damping is the triangle B(w) = b w / w1 up to w1, then b (2 w1 - w) / w1,
// sampled at n points up to 2 w1 (the last one 0).
HydroDatabase triangle(int n, double b = 50, double w1 = 3) {
  HydroDatabase db;
  for (int i = 1; i <= n; ++i) {
    const double w = 2 * w1 * i / n;
    db.omega.push_back(w);
    Mat6 B = Mat6::Zero();
    B(2, 2) = w <= w1 ? b * w / w1 : b * (2 * w1 - w) / w1;
    db.damping.push_back(B);
    Mat6 A = Mat6::Zero();
    A(2, 2) = 100 + 10 * w;
    db.added_mass.push_back(A);
  }
  db.beta = {0.0};
  db.excitation.assign(1, std::vector<Vec6c>(n, Vec6c::Zero()));
  return db;
}

TEST(Database, ImpulseResponseOfATriangleMatchesTheClosedForm) {
  const double b = 50, w1 = 3;
  HydroDatabase db = triangle(12, b, w1);
  impulse_response(db, 0.01, 60);
  // K(t) = (2/pi) int B cos(w t) dw = (2/pi) (b/w1) (2 cos(w1 t) - 1 - cos(2 w1 t)) / t^2.
  for (double t : {0.0, 0.37, 1.0, 2.5, 7.0}) {
    const int k = static_cast<int>(std::lround(t / 0.01));
    const double tt = db.irf_t[k];
    const double exact =
        tt == 0
            ? 2 / kPi * b * w1
            : 2 / kPi * b / w1 * (2 * std::cos(w1 * tt) - 1 - std::cos(2 * w1 * tt)) / (tt * tt);
    EXPECT_NEAR(db.irf[k](2, 2), exact, 1e-9 * b * w1) << "t " << tt;
    EXPECT_EQ(db.irf[k](0, 0), 0.0);
  }
  const IrfCheck c = check_impulse_response(db);
  std::printf("triangle: K back-transformed to B within %.3f %% of max B\n",
              100 * c.max_relative_error);
  EXPECT_LT(c.max_relative_error, 0.01);
  EXPECT_EQ(c.worst_mode, 2 * 6 + 2);
}

TEST(Database, InterpolationIsExactAtTheTableAndLinearBetween) {
  HydroDatabase db = triangle(6);
  db.added_mass_inf(2, 2) = 90;
  EXPECT_DOUBLE_EQ(db.damping_at(db.omega[2])(2, 2), db.damping[2](2, 2));
  const double wm = 0.5 * (db.omega[1] + db.omega[2]);
  EXPECT_DOUBLE_EQ(db.damping_at(wm)(2, 2), 0.5 * (db.damping[1](2, 2) + db.damping[2](2, 2)));
  EXPECT_DOUBLE_EQ(db.added_mass_at(1e3)(2, 2), 90.0);  // A(inf) far above the table
  EXPECT_DOUBLE_EQ(db.damping_at(1e3)(2, 2), 0.0);
}

TEST(Database, RaoOfOneModeIsTheOscillatorFormula) {
  HydroDatabase db = triangle(6);
  db.mass(2, 2) = 200;
  db.stiffness(2, 2) = 5000;
  for (int j : {0, 1, 3, 4, 5}) db.mass(j, j) = 1;  // other modes: free, unforced
  db.excitation[0][3](2) = Cplx(300, -40);
  const double w = db.omega[3];
  const Vec6c xi = db.rao(3, 0);
  const Cplx Z(-w * w * (200 + db.added_mass[3](2, 2)) + 5000, w * db.damping[3](2, 2));
  EXPECT_NEAR(std::abs(xi(2) - Cplx(300, -40) / Z), 0.0, 1e-12);
  EXPECT_EQ(std::abs(xi(0)), 0.0);
  // Natural frequency: w = sqrt(C / (M + A(w))) with A(w) = 100 + 10 w interpolated.
  const double wn = natural_frequency(db, 2);
  EXPECT_NEAR(wn * wn * (200 + db.added_mass_at(wn)(2, 2)), 5000, 1e-6);
}

TEST(Database, ValidateNamesTheFileAndTheFault) {
  HydroDatabase db = triangle(4);
  db.omega[2] = db.omega[1];
  try {
    db.validate("x.h5");
    FAIL() << "accepted non-ascending frequencies";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.h5: frequencies must be strictly ascending"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bs::hydrodb
