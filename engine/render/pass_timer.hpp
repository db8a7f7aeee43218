// Per-pass profiling (PassTimes, renderer.hpp): each lap waits for the GL and adds the wall and
// process CPU time since the previous lap to one pass.
#pragma once

#include "render/renderer.hpp"

namespace bs::render {

// Adds the time since the previous lap to a PassTimes field, after waiting for the GL; does
// nothing (and never waits) when p is null.
struct Lap {
  PassTimes* p;
  double t = 0, c = 0;
  explicit Lap(PassTimes* pt);
  void operator()(PassTime PassTimes::*field);
};

}  // namespace bs::render
