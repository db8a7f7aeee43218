// OpenBLAS's idle worker threads (docs/physics.md "Linear algebra", docs/validation.md "BIM
// speed"): after every threaded BLAS call they spin on sched_yield for 2^28 CPU cycles (about
// 0.1 s) before sleeping. A BIM evaluation calls LAPACK every few milliseconds, so the worker
// never sleeps: it takes the second core from the influence-coefficient assembly's own thread
// and from the renderer, and a third of the run's CPU time went to sched_yield in `perf record`.
// quiet_blas_threads() restarts the workers with a short spin (OPENBLAS_THREAD_TIMEOUT): they
// sleep between BLAS calls and a call wakes them. The results do not change (OpenBLAS splits
// the work by the thread count, not by timing).
#pragma once

namespace bs::bim {

// The spin exponent used when the user has not set OPENBLAS_THREAD_TIMEOUT: 2^kBlasSpinExponent
// cycles (OpenBLAS clamps the exponent to [4, 30]; its default is 28).
inline constexpr int kBlasSpinExponent = 4;

// Once per process (the program's main() calls it before it starts any thread; the
// weak-scatterer model calls it again, a no-op then, for other hosts such as the Python module),
// before the first BLAS call of a weak-scatterer model: when
// OPENBLAS_THREAD_TIMEOUT is unset, sets it to kBlasSpinExponent (it stays set, so child
// processes inherit it) and restarts OpenBLAS's worker threads with it; when it is set, leaves
// OpenBLAS as it is (the user's choice wins). Must not run while another thread is inside BLAS.
void quiet_blas_threads();

// The spin exponent OpenBLAS uses for its worker threads from now on (its environment reading).
int blas_spin_exponent();

}  // namespace bs::bim
