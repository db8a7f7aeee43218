// Dense LU (LAPACKE/OpenBLAS) and the reused-factorization block solver; see linalg.hpp.
#include "bim/linalg.hpp"

#include <cblas.h>
#include <lapacke.h>

#include <stdexcept>
#include <string>

namespace bs::bim {

void DenseLU::factor(const MatX& A) {
  if (A.rows() != A.cols()) throw std::runtime_error("DenseLU: matrix not square");
  n_ = static_cast<int>(A.rows());
  lu_ = A;
  ipiv_.assign(n_, 0);
  if (n_ == 0) return;
  int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n_, n_, lu_.data(), n_, ipiv_.data());
  if (info != 0) {
    n_ = 0;
    throw std::runtime_error("DenseLU: dgetrf failed (info " + std::to_string(info) + ")");
  }
}

void DenseLU::solve_in_place(MatX& B) const {
  if (B.rows() != n_) throw std::runtime_error("DenseLU: right-hand side has the wrong size");
  if (n_ == 0 || B.cols() == 0) return;
  int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n_, static_cast<int>(B.cols()), lu_.data(), n_,
                            ipiv_.data(), B.data(), n_);
  if (info != 0) throw std::runtime_error("DenseLU: dgetrs failed");
}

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

void ReusedSolver::solve(const MatX& A, const MatX& B, MatX& X, bool unchanged) {
  ++stats_.solves;
  const bool have_lu = !lu_.empty() && lu_.size() == A.rows();
  if (have_lu && unchanged && lu_current_) {
    X = B;
    lu_.solve_in_place(X);
    stats_.last_residual = 0;
    return;
  }
  lu_current_ = false;
  if (reuse_ && have_lu && (X.rows() != B.rows() || X.cols() != B.cols())) {
    X = B;  // no warm start: the stored factorization gives one
    lu_.solve_in_place(X);
  }
  if (!reuse_ || !have_lu) {
    lu_.factor(A);
    lu_current_ = true;
    ++stats_.factorizations;
    X = B;
    lu_.solve_in_place(X);
    stats_.last_residual = 0;
    return;
  }
  // Block defect correction preconditioned by the stored LU, from the warm start X.
  const double bnorm = std::max(B.norm(), 1e-300);
  MatX R(B.rows(), B.cols());
  double prev = 0;
  for (int it = 0; it <= max_it_; ++it) {
    R = B;
    gemm(-1.0, A, X, 1.0, R);
    const double res = R.norm() / bnorm;
    stats_.last_residual = res;
    if (res <= tol_) return;
    // Stalled or too slow: factorize the current matrix.
    if (it == max_it_ || (it > 0 && res > 0.5 * prev)) break;
    prev = res;
    lu_.solve_in_place(R);
    X += R;
    ++stats_.sweeps;
  }
  lu_.factor(A);
  lu_current_ = true;
  ++stats_.factorizations;
  X = B;
  lu_.solve_in_place(X);
  stats_.last_residual = 0;
}

}  // namespace bs::bim
