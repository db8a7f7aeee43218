// core/parallel.hpp: every index once for any thread count; a worker's exception reaches the
// caller (it used to reach std::terminate in the Chapter 2 study's own copy) and stops the rest.
#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace bs;

TEST(Parallel, EveryIndexOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(1000);
    parallel_for(1000, threads, [&](int i) { ++hits[i]; });
    for (int i = 0; i < 1000; ++i) EXPECT_EQ(hits[i], 1) << threads << " " << i;
  }
  int calls = 0;
  parallel_for(0, 4, [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, AWorkersExceptionReachesTheCaller) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(200, 2,
                            [&](int i) {
                              if (i == 7) throw std::runtime_error("case 7 failed");
                              std::this_thread::sleep_for(std::chrono::microseconds(200));
                              ++done;
                            }),
               std::runtime_error);
  EXPECT_LT(done, 100);  // the handing out stopped (about 8 items of 200 us each came before it)
}
