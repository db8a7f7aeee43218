#include "core/interrupt.hpp"

#include <csignal>

namespace bs {

namespace {
volatile std::sig_atomic_t g_signal = 0;
int g_depth = 0;
struct sigaction g_prev_int, g_prev_term;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  std::signal(sig, SIG_DFL);  // a second signal ends the process the usual way
}
}  // namespace

InterruptGuard::InterruptGuard() {
  if (g_depth++ > 0) return;  // nested guards share the outermost handlers
  g_signal = 0;
  struct sigaction sa = {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_prev_int);
  sigaction(SIGTERM, &sa, &g_prev_term);
}

InterruptGuard::~InterruptGuard() {
  if (--g_depth > 0) return;
  sigaction(SIGINT, &g_prev_int, nullptr);
  sigaction(SIGTERM, &g_prev_term, nullptr);
}

bool InterruptGuard::requested() {
  return g_signal != 0;
}

void InterruptGuard::reset() {
  g_signal = 0;
}

int InterruptGuard::signal_number() {
  return static_cast<int>(g_signal);
}

}  // namespace bs
