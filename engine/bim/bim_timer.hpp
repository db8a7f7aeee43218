// Wall-clock lap timer for the BIM's stage timings (BimTimings).
#pragma once

#include <chrono>

namespace bs::bim {

class Timer {
 public:
  // Seconds since the last lap (or construction).
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t0_).count();
    t0_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace bs::bim
