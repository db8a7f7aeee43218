// SIGINT / SIGTERM as a request to stop, written once for every command that keeps its work on
// an interrupt (simulate, render, sweep): while an InterruptGuard lives, the first signal only
// sets a flag that the long loops poll (interrupt_requested()) so that they finish the current
// step, write what they computed and exit 130; a second signal ends the process the usual way.
// The handlers that were installed before are restored when the guard ends.
#pragma once

#include "core/error.hpp"  // kExitInterrupted

namespace bs {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool requested();
  static void reset();
  static int signal_number();  // the signal that asked to stop, 0 when none
};

inline bool interrupt_requested() {
  return InterruptGuard::requested();
}

// A command stopped by an interrupt exits kExitInterrupted (130: 128 + SIGINT, the shells'
// convention; core/error.hpp has the table).

}  // namespace bs
