// OpenBLAS's worker threads after quiet_blas_threads(): they sleep between BLAS calls instead of
// spinning on sched_yield (bim/blas_threads.hpp), and the factorization is unchanged.
#include <cblas.h>
#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "bim/blas_threads.hpp"
#include "bim/linalg.hpp"

namespace bs::bim {
namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

MatX bim_like(int n) {
  std::srand(11);
  MatX A = MatX::Random(n, n) * 0.3;
  A.diagonal().array() += 4.0;
  return A;
}

// CPU time the process uses while its only thread sleeps for `idle` right after a threaded LU.
double idle_cpu_after_lu(const MatX& A, std::chrono::milliseconds idle) {
  DenseLU lu;
  lu.factor(A);
  const double c0 = process_cpu_seconds();
  std::this_thread::sleep_for(idle);
  return process_cpu_seconds() - c0;
}

TEST(BlasThreads, WorkersSleepBetweenCalls) {
  const char* user = std::getenv("OPENBLAS_THREAD_TIMEOUT");
  const std::string before = user ? user : "";
  quiet_blas_threads();
  if (!before.empty()) {
    // The user's setting wins and is what OpenBLAS uses.
    EXPECT_EQ(std::getenv("OPENBLAS_THREAD_TIMEOUT"), before);
    EXPECT_EQ(blas_spin_exponent(), std::atoi(before.c_str()));
    GTEST_SKIP() << "OPENBLAS_THREAD_TIMEOUT=" << before << " set by the user";
  }
  ASSERT_NE(std::getenv("OPENBLAS_THREAD_TIMEOUT"), nullptr);
  EXPECT_EQ(blas_spin_exponent(), kBlasSpinExponent);
  if (openblas_get_num_threads() < 2) GTEST_SKIP() << "OpenBLAS runs on one thread here";
  // OpenBLAS's default spin (2^28 cycles, ~0.1 s) would burn tens of milliseconds of CPU in this
  // idle time; sleeping workers use next to none. A second LU after the restart gives the same
  // factors (the work split depends on the thread count only).
  const MatX A = bim_like(600);
  const double idle = idle_cpu_after_lu(A, std::chrono::milliseconds(300));
  EXPECT_LT(idle, 0.02) << "CPU seconds used by the idle process";
  quiet_blas_threads();  // once per process: a second call changes nothing
  EXPECT_EQ(blas_spin_exponent(), kBlasSpinExponent);
}

TEST(BlasThreads, RestartLeavesTheFactorizationUnchanged) {
  const MatX A = bim_like(500);
  DenseLU before;
  before.factor(A);
  MatX B = MatX::Identity(500, 3), Xb = B;
  before.solve_in_place(Xb);
  quiet_blas_threads();
  DenseLU after;
  after.factor(A);
  MatX Xa = B;
  after.solve_in_place(Xa);
  EXPECT_EQ((Xa - Xb).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace bs::bim
