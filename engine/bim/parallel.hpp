// Both cores for the BIM's influence-coefficient assembly: a column loop split over threads
// (columns handed out in order as threads come free), the thread count
// taken from OpenBLAS (OPENBLAS_NUM_THREADS, which sweep workers set to 1) so that the assembly
// and the BLAS-3 solve never oversubscribe the cores. Every column is computed by exactly the
// code of the serial loop: the matrix is bit for bit the same for any thread count.
#pragma once

#include "core/parallel.hpp"

namespace bs::bim {

// Threads the assembly uses: OpenBLAS's thread count (at least 1).
int assembly_threads();

// f(k) for every k in [0, n), on `threads` threads (core/parallel.hpp: an exception thrown by
// f on any thread is rethrown here after all threads have finished).
template <class F>
void parallel_columns(int n, int threads, F&& f) {
  parallel_for(n, threads, f);
}

}  // namespace bs::bim
