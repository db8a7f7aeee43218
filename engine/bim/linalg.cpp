// Dense LU (LAPACKE/OpenBLAS) and the reused-factorization block solver; see linalg.hpp.
// The LAPACKE _work entry points skip LAPACKE's NaN scan of the whole matrix on every call (6 %
// of a BIM evaluation in the profile); the influence matrix is checked finite before the solve.
#include "bim/linalg.hpp"

#include <cblas.h>
#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace bs::bim {

namespace {
int getrf(int n, double* a, int* ipiv) {
  return LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
}
int getrf(int n, float* a, int* ipiv) {
  return LAPACKE_sgetrf_work(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
}
int getrs(int n, int m, const double* a, const int* ipiv, double* b) {
  return LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, m, a, n, ipiv, b, n);
}
int getrs(int n, int m, const float* a, const int* ipiv, float* b) {
  return LAPACKE_sgetrs_work(LAPACK_COL_MAJOR, 'N', n, m, a, n, ipiv, b, n);
}
template <class Scalar>
const char* lu_name() {
  return std::is_same_v<Scalar, double> ? "DenseLU" : "SingleLU";
}
}  // namespace

template <class Scalar>
void PivotedLU<Scalar>::factor(const MatX& A) {
  const std::string who = lu_name<Scalar>();
  if (A.rows() != A.cols()) throw std::runtime_error(who + ": matrix not square");
  n_ = static_cast<int>(A.rows());
  lu_ = A.template cast<Scalar>();
  // One vectorized pass over the copy instead of a scan of A before it: x * 0 is 0 for a finite
  // x and NaN for an infinite or NaN one (also a double too large for float), and the sum keeps
  // a NaN.
  if (!std::isfinite((lu_.array() * Scalar(0)).sum())) {
    n_ = 0;
    throw NonFiniteMatrix(who + ": matrix not finite");
  }
  ipiv_.assign(n_, 0);
  if (n_ == 0) return;
  const int info = getrf(n_, lu_.data(), ipiv_.data());
  if (info != 0) {
    n_ = 0;
    throw std::runtime_error(who + ": getrf failed (info " + std::to_string(info) + ")");
  }
}

template <class Scalar>
void PivotedLU<Scalar>::solve_in_place(MatX& B) const {
  const std::string who = lu_name<Scalar>();
  if (B.rows() != n_) throw std::runtime_error(who + ": right-hand side has the wrong size");
  if (n_ == 0 || B.cols() == 0) return;
  const int m = static_cast<int>(B.cols());
  int info = 0;
  if constexpr (std::is_same_v<Scalar, double>) {
    info = getrs(n_, m, lu_.data(), ipiv_.data(), B.data());
  } else {
    work_ = B.cast<Scalar>();
    info = getrs(n_, m, lu_.data(), ipiv_.data(), work_.data());
    B = work_.template cast<double>();
  }
  if (info != 0) throw std::runtime_error(who + ": getrs failed");
}

template class PivotedLU<double>;
template class PivotedLU<float>;

void gemm(double alpha, const MatX& A, const MatX& B, double beta, MatX& C) {
  const int m = static_cast<int>(A.rows()), k = static_cast<int>(A.cols()),
            n = static_cast<int>(B.cols());
  if (B.rows() != k || C.rows() != m || C.cols() != n)
    throw std::runtime_error("gemm: incompatible shapes");
  if (m == 0 || n == 0) return;
  if (k == 0) {
    C *= beta;
    return;
  }
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, m, n, k, alpha, A.data(), m, B.data(), k,
              beta, C.data(), m);
}

void ReusedSolver::factor(const MatX& A) {
  if (!lu_ || lu_.use_count() > 1) lu_ = std::make_shared<DenseLU>();
  lu_->factor(A);
  lu_current_ = true;
  ++stats_.factorizations;
}

void ReusedSolver::solve_mixed(const MatX& A, const MatX& B, MatX& X, bool unchanged) {
  const int m = static_cast<int>(B.cols());
  if (!(unchanged && slu_current_ && slu_.size() == A.rows())) {
    slu_current_ = false;
    lu_current_ = false;
    try {
      slu_.factor(A);
      slu_current_ = true;
      ++stats_.factorizations;
    } catch (const std::runtime_error&) {
      // Singular in single precision: the double-precision LU decides (and throws if singular).
    }
  }
  if (slu_current_) {
    VecX bnorm = B.colwise().norm().transpose();
    X = B;
    slu_.solve_in_place(X);
    MatX R(B.rows(), m);
    for (int it = 0; it <= max_it_; ++it) {
      R = B;
      gemm(-1.0, A, X, 1.0, R);
      double worst = 0;
      for (int c = 0; c < m; ++c)
        worst = std::max(worst, bnorm(c) > 0 ? R.col(c).norm() / bnorm(c) : R.col(c).norm());
      stats_.last_residual = worst;
      if (worst <= tol_) return;
      if (!(worst < 1e300) || it == max_it_) break;
      slu_.solve_in_place(R);
      X += R;
      ++stats_.sweeps;
    }
  }
  // Not converged (or singular in single precision): double-precision LU of A.
  ++stats_.fallbacks;
  if (!(unchanged && lu_current_ && lu_ && lu_->size() == A.rows())) factor(A);
  X = B;
  lu_->solve_in_place(X);
  stats_.last_residual = 0;
}

void ReusedSolver::solve(const MatX& A, const MatX& B, MatX& X, bool unchanged) {
  ++stats_.solves;
  if (mixed_) {
    solve_mixed(A, B, X, unchanged);
    return;
  }
  const bool have_lu = lu_ && !lu_->empty() && lu_->size() == A.rows();
  if (have_lu && unchanged && lu_current_) {
    X = B;
    lu_->solve_in_place(X);
    stats_.last_residual = 0;
    return;
  }
  lu_current_ = false;
  if (reuse_ && have_lu && (X.rows() != B.rows() || X.cols() != B.cols())) {
    X = B;  // no warm start: the stored factorization gives one
    lu_->solve_in_place(X);
  }
  if (!reuse_ || !have_lu) {
    factor(A);
    X = B;
    lu_->solve_in_place(X);
    stats_.last_residual = 0;
    return;
  }
  // GMRES on the left-preconditioned system LU0^-1 A x = LU0^-1 b, all right-hand sides in
  // lockstep so that every iteration is one dgemm + one multi-column dgetrs (BLAS-3), started
  // from the warm start X; then the true residual decides (refactorize when above tol).
  const int n = static_cast<int>(B.rows()), m = static_cast<int>(B.cols());
  const int kmax = std::max(1, max_it_);
  const double bnorm = std::max(B.norm(), 1e-300);
  MatX R = B;
  gemm(-1.0, A, X, 1.0, R);
  double res = R.norm() / bnorm;
  if (res <= tol_) {
    stats_.last_residual = res;
    return;
  }
  const DenseLU& lu0 = *lu_;
  lu0.solve_in_place(R);
  std::vector<MatX> V;
  V.reserve(kmax + 1);
  VecX beta = R.colwise().norm().transpose();
  for (int c = 0; c < m; ++c)
    if (beta(c) > 0) R.col(c) /= beta(c);
  V.push_back(R);
  std::vector<MatX> H(m, MatX::Zero(kmax + 1, kmax));
  MatX W(n, m);
  int k = 0;
  std::vector<VecX> y(m);
  for (; k < kmax; ++k) {
    W.setZero();
    gemm(1.0, A, V[k], 0.0, W);
    lu0.solve_in_place(W);
    ++stats_.sweeps;
    for (int c = 0; c < m; ++c) {
      for (int i = 0; i <= k; ++i) {
        const double h = V[i].col(c).dot(W.col(c));
        H[c](i, k) = h;
        W.col(c) -= h * V[i].col(c);
      }
      const double h = W.col(c).norm();
      H[c](k + 1, k) = h;
      if (h > 0) W.col(c) /= h;
    }
    V.push_back(W);
    // Least-squares estimate of every column's preconditioned residual.
    double worst = 0;
    for (int c = 0; c < m; ++c) {
      if (beta(c) == 0) {
        y[c] = VecX::Zero(k + 1);
        continue;
      }
      MatX Hk = H[c].topLeftCorner(k + 2, k + 1);
      VecX g = VecX::Zero(k + 2);
      g(0) = beta(c);
      y[c] = Hk.colPivHouseholderQr().solve(g);
      worst = std::max(worst, (Hk * y[c] - g).norm() / beta(c));
    }
    if (worst <= 0.1 * tol_) {
      ++k;
      break;
    }
  }
  const int used = std::min(k, kmax);
  for (int c = 0; c < m; ++c)
    for (int i = 0; i < used; ++i) X.col(c) += y[c](i) * V[i].col(c);
  R = B;
  gemm(-1.0, A, X, 1.0, R);
  res = R.norm() / bnorm;
  stats_.last_residual = res;
  if (res <= tol_) return;
  factor(A);
  X = B;
  lu_->solve_in_place(X);
  stats_.last_residual = 0;
}

}  // namespace bs::bim
