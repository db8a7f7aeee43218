// Per-pass profiling laps (see pass_timer.hpp).
#include "render/pass_timer.hpp"

#include <glad/gl.h>

#include <chrono>
#include <ctime>

namespace bs::render {

namespace {

double wall_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

Lap::Lap(PassTimes* pt) : p(pt) {
  if (p) {
    t = wall_now();
    c = cpu_now();
  }
}

void Lap::operator()(PassTime PassTimes::*field) {
  if (!p) return;
  glFinish();
  const double n = wall_now(), nc = cpu_now();
  (p->*field).wall += n - t;
  (p->*field).cpu += nc - c;
  t = n;
  c = nc;
}

}  // namespace bs::render
