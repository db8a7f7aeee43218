// Linear-algebra engine of the BIM (docs/physics.md "Weak-scatterer BIM: linear algebra"):
// one dense influence matrix, a block of right-hand sides (the fourteen problems of Sec. 4.5 and
// the memory-rate problem) solved together with BLAS-3 kernels.
//   DenseLU       LAPACKE dgetrf / dgetrs (OpenBLAS), all right-hand sides in one dgetrs call.
//   ReusedSolver  keeps the LU of an earlier matrix A0 and solves A X = B for the current A by
//                 GMRES on A0^-1 A X = A0^-1 B, all columns in lockstep (one dgemm + one
//                 multi-column dgetrs per iteration), warm-started from the last solution; it
//                 factorizes A afresh when the true residual is above the tolerance after
//                 max_iterations iterations.
//   mixed         (ReusedSolver with mixed = true) factorizes A in single precision (sgetrf,
//                 half the time of dgetrf) and refines every column in double precision:
//                 X += LU32^-1 (B - A X) until each column's residual |B - A X| / |B| is below
//                 the tolerance; after max_iterations it falls back to a double-precision LU.
// Checked against: Eigen's PartialPivLU on random and BIM-like matrices (tests/bim/test_linalg).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/types.hpp"

namespace bs::bim {

// Thrown by PivotedLU::factor when the matrix has an infinite or NaN entry.
struct NonFiniteMatrix : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// LU with partial pivoting (LAPACKE getrf / getrs) of a copy of a double matrix stored in
// Scalar: DenseLU (double) and SingleLU (float, for mixed precision; right-hand sides are
// rounded to single precision on the way).
template <class Scalar>
class PivotedLU {
 public:
  // Factorize a copy of A (square). Throws std::runtime_error when A is singular or not finite.
  void factor(const MatX& A);
  bool empty() const { return n_ == 0; }
  int size() const { return n_; }
  // Overwrites B (n x m) with A^-1 B.
  void solve_in_place(MatX& B) const;

 private:
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  int n_ = 0;
  Mat lu_;
  std::vector<int> ipiv_;
  mutable Mat work_;  // SingleLU: the right-hand sides in single precision
};
using DenseLU = PivotedLU<double>;
using SingleLU = PivotedLU<float>;

struct SolveStats {
  long solves = 0, factorizations = 0, sweeps = 0;
  long fallbacks = 0;  // mixed: solves that needed the double-precision LU
  double last_residual = 0;
};

// What a ReusedSolver remembers between solves (the stored factorization and whether it is of
// the last matrix), as a value: taking it shares the factorization, never copies it.
struct SolverMemory {
  std::shared_ptr<const DenseLU> lu;
  bool lu_current = false;
};

class ReusedSolver {
 public:
  // reuse = false: factorize every call (the dense-LU baseline).
  // mixed = true (with reuse = false): single-precision LU + double-precision refinement.
  ReusedSolver(bool reuse = true, double tol = 1e-9, int max_iterations = 8, bool mixed = false)
      : reuse_(reuse && !mixed), mixed_(mixed), tol_(tol), max_it_(max_iterations) {}
  // Solve A X = B. X holds the warm start on entry (same shape as B, or empty for none) and
  // the solution on return. unchanged = true promises that A is the matrix of the previous
  // call (then the stored factorization, when it is of A, solves directly).
  void solve(const MatX& A, const MatX& B, MatX& X, bool unchanged = false);
  // Forget the stored factorization (e.g. when the unknowns are renumbered).
  void reset() {
    lu_.reset();
    lu_current_ = false;
    slu_current_ = false;
  }
  const SolveStats& stats() const { return stats_; }
  bool reuses() const { return reuse_; }
  SolverMemory memory() const { return {lu_, lu_current_}; }
  void restore(const SolverMemory& m) {
    lu_ = std::const_pointer_cast<DenseLU>(m.lu);
    lu_current_ = m.lu_current;
  }

 private:
  // Factorize A into the stored LU (a new one when a memory still shares the old one).
  void factor(const MatX& A);
  // The mixed-precision solve (see the top of this file).
  void solve_mixed(const MatX& A, const MatX& B, MatX& X, bool unchanged);
  bool reuse_;
  bool mixed_;
  double tol_;
  int max_it_;
  std::shared_ptr<DenseLU> lu_;  // never modified while a SolverMemory shares it
  bool lu_current_ = false;      // the factorization is of the last matrix passed
  SingleLU slu_;                 // mixed: the single-precision factorization
  bool slu_current_ = false;     // ... of the last matrix passed
  SolveStats stats_;
};

// C = alpha A B + beta C with OpenBLAS dgemm (column-major Eigen matrices).
void gemm(double alpha, const MatX& A, const MatX& B, double beta, MatX& C);

}  // namespace bs::bim
