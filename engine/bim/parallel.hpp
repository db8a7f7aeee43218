// Both cores for the BIM's influence-coefficient assembly: a column loop split over threads
// (column k on thread k mod T, so that near and far columns share out evenly), the thread count
// taken from OpenBLAS (OPENBLAS_NUM_THREADS, which sweep workers set to 1) so that the assembly
// and the BLAS-3 solve never oversubscribe the cores. Every column is computed by exactly the
// code of the serial loop: the matrix is bit for bit the same for any thread count.
#pragma once

#include <exception>
#include <thread>
#include <vector>

namespace bs::bim {

// Threads the assembly uses: OpenBLAS's thread count (at least 1).
int assembly_threads();

// f(k) for every k in [0, n), on `threads` threads (the caller's included). An exception
// thrown by f on any thread is rethrown here after all threads have finished.
template <class F>
void parallel_columns(int n, int threads, F&& f) {
  if (threads <= 1 || n < 2 * threads) {
    for (int k = 0; k < n; ++k) f(k);
    return;
  }
  std::vector<std::exception_ptr> errors(threads);
  auto run = [&](int t) {
    try {
      for (int k = t; k < n; k += threads) f(k);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace bs::bim
