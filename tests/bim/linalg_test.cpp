// Linear-algebra engine: LAPACKE LU and the reused-factorization solver against Eigen's
// PartialPivLU on random, diagonally weighted matrices (BIM-like) with many right-hand sides.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "bim/linalg.hpp"

namespace bs::bim {
namespace {

MatX test_matrix(int n, unsigned seed, double perturb) {
  std::srand(seed);
  MatX A = MatX::Random(n, n) * 0.3;
  A.diagonal().array() += 4.0;
  if (perturb > 0) {
    std::srand(seed + 99);
    A += perturb * MatX::Random(n, n);
  }
  return A;
}

TEST(Linalg, DenseLUMatchesEigen) {
  const int n = 120;
  MatX A = test_matrix(n, 3, 0), B = MatX::Random(n, 14);
  DenseLU lu;
  lu.factor(A);
  MatX X = B;
  lu.solve_in_place(X);
  MatX Xe = Eigen::PartialPivLU<MatX>(A).solve(B);
  EXPECT_LT((X - Xe).norm() / Xe.norm(), 1e-12);
}

TEST(Linalg, SingularMatrixIsReported) {
  MatX A = MatX::Zero(4, 4);
  DenseLU lu;
  EXPECT_THROW(lu.factor(A), std::runtime_error);
}

TEST(Linalg, ReusedSolverConvergesOnNearbyMatrixWithoutRefactoring) {
  const int n = 150;
  MatX A0 = test_matrix(n, 5, 0), B = MatX::Random(n, 14);
  ReusedSolver s(true, 1e-11, 10);
  MatX X;
  s.solve(A0, B, X);
  EXPECT_EQ(s.stats().factorizations, 1);
  // A slightly changed matrix: solved by defect correction with the old LU.
  MatX A1 = test_matrix(n, 5, 1e-3);
  s.solve(A1, B, X);
  EXPECT_EQ(s.stats().factorizations, 1);
  EXPECT_GT(s.stats().sweeps, 0);
  MatX Xe = Eigen::PartialPivLU<MatX>(A1).solve(B);
  EXPECT_LT((X - Xe).norm() / Xe.norm(), 1e-9);
  // A very different matrix: the solver factorizes afresh and is still exact.
  MatX A2 = test_matrix(n, 7, 0);
  s.solve(A2, B, X);
  EXPECT_EQ(s.stats().factorizations, 2);
  Xe = Eigen::PartialPivLU<MatX>(A2).solve(B);
  EXPECT_LT((X - Xe).norm() / Xe.norm(), 1e-12);
}

TEST(Linalg, DenseModeFactorizesEveryCall) {
  const int n = 40;
  MatX A = test_matrix(n, 11, 0), B = MatX::Random(n, 3);
  ReusedSolver s(false);
  MatX X;
  for (int i = 0; i < 3; ++i) s.solve(A, B, X);
  EXPECT_EQ(s.stats().factorizations, 3);
}

TEST(Linalg, MixedPrecisionReachesTheToleranceInEveryColumn) {
  const int n = 200;
  MatX A = test_matrix(n, 13, 0), B = MatX::Random(n, 15);
  B.col(3) *= 1e-6;  // a small column must be refined to its own relative tolerance
  ReusedSolver s(false, 1e-12, 8, true);
  MatX X;
  s.solve(A, B, X);
  EXPECT_EQ(s.stats().factorizations, 1);
  EXPECT_EQ(s.stats().fallbacks, 0);
  EXPECT_GT(s.stats().sweeps, 0);  // the single-precision solve alone is not enough
  MatX Xe = Eigen::PartialPivLU<MatX>(A).solve(B);
  for (int c = 0; c < B.cols(); ++c)
    EXPECT_LT((X.col(c) - Xe.col(c)).norm() / Xe.col(c).norm(), 1e-11) << "column " << c;
  EXPECT_LE(s.stats().last_residual, 1e-12);
  // The same matrix again (unchanged = true): no new factorization.
  MatX X2;
  s.solve(A, B, X2, true);
  EXPECT_EQ(s.stats().factorizations, 1);
  EXPECT_LT((X2 - Xe).norm() / Xe.norm(), 1e-11);
}

TEST(Linalg, MixedPrecisionFallsBackToDoubleOnAnIllConditionedMatrix) {
  // Condition number ~1e9: single precision cannot refine (eps32 * cond > 1); the double LU
  // takes over and the answer is as good as a double solve.
  const int n = 60;
  std::srand(17);
  MatX Q = Eigen::HouseholderQR<MatX>(MatX::Random(n, n)).householderQ();
  VecX sv = VecX::LinSpaced(n, 0, -9).unaryExpr([](double e) { return std::pow(10.0, e); });
  MatX A = Q * sv.asDiagonal() * Q.transpose();
  MatX B = MatX::Random(n, 4);
  ReusedSolver s(false, 1e-12, 6, true);
  MatX X;
  s.solve(A, B, X);
  EXPECT_EQ(s.stats().fallbacks, 1);
  MatX Xe = Eigen::PartialPivLU<MatX>(A).solve(B);
  EXPECT_LT((X - Xe).norm() / Xe.norm(), 1e-5);
  // Backward stable like the double solve: its residual is within a small factor of Eigen's.
  EXPECT_LT((A * X - B).norm(), 10 * (A * Xe - B).norm() + 1e-14 * B.norm());
}

TEST(Linalg, NonFiniteMatrixIsReported) {
  // A NaN, an infinity of either sign, anywhere (first, inner, last entry): the check is one
  // reduction over the copy, so every position must reach it.
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL})
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{2, 3}, std::pair{4, 4}}) {
      MatX A = MatX::Identity(5, 5);
      A(i, j) = bad;
      DenseLU lu;
      EXPECT_THROW(lu.factor(A), NonFiniteMatrix) << bad << " at " << i << "," << j;
      EXPECT_TRUE(lu.empty());
      SingleLU slu;
      EXPECT_THROW(slu.factor(A), NonFiniteMatrix) << bad << " at " << i << "," << j;
    }
  // Finite in double but not in single precision: the single LU refuses it, the double takes it.
  MatX A = MatX::Identity(5, 5);
  A(1, 1) = 1e300;
  SingleLU slu;
  EXPECT_THROW(slu.factor(A), NonFiniteMatrix);
  DenseLU lu;
  EXPECT_NO_THROW(lu.factor(A));
  // The mixed solver then solves it in double precision.
  ReusedSolver mixed(false, 1e-12, 4, true);
  MatX B = MatX::Ones(5, 2), X;
  mixed.solve(A, B, X, false);
  EXPECT_NEAR(X(1, 0), 1e-300, 1e-310);
  EXPECT_EQ(mixed.stats().fallbacks, 1);
}

TEST(Linalg, GemmMatchesEigen) {
  MatX A = MatX::Random(30, 20), B = MatX::Random(20, 7), C = MatX::Random(30, 7);
  MatX ref = 2.0 * A * B - 0.5 * C;
  gemm(2.0, A, B, -0.5, C);
  EXPECT_LT((C - ref).norm(), 1e-12 * ref.norm());
}

}  // namespace
}  // namespace bs::bim
