// glibc hands allocations above its mmap threshold (128 KiB to 32 MiB, adapting) to fresh mmap
// pages and returns them on free, so a state vector of a few hundred kilobytes copied every
// step (the cummins model keeps its radiation history in the state: ~300 KB for Case I) costs a
// page fault per touched page per copy: measured 10.6 -> 37-41 x real time for Case I cummins
// with the threshold raised (bench_cummins, 2 cores under load). Called once per process by the
// simulation; keeps up to 64 MiB of freed memory for reuse.
#pragma once

namespace bs {

void keep_large_allocations();

}  // namespace bs
