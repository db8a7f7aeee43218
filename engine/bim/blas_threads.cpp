// Restarting OpenBLAS's worker threads with a short spin; see blas_threads.hpp. OpenBLAS
// (Debian's libopenblas0-pthread) reads OPENBLAS_THREAD_TIMEOUT into its environment table in
// openblas_read_env() and uses it when it starts its threads (blas_thread_init, called again by
// the next threaded call after blas_thread_shutdown_()); the three are exported by the library
// but not declared in cblas.h.
#include "bim/blas_threads.hpp"

#include <cstdlib>
#include <mutex>
#include <string>

extern "C" {
void openblas_read_env(void);
int openblas_thread_timeout(void);
int blas_thread_shutdown_(void);
}

namespace bs::bim {

void quiet_blas_threads() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("OPENBLAS_THREAD_TIMEOUT")) return;
    const std::string value = std::to_string(kBlasSpinExponent);
    setenv("OPENBLAS_THREAD_TIMEOUT", value.c_str(), 0);
    openblas_read_env();
    blas_thread_shutdown_();
  });
}

int blas_spin_exponent() {
  return openblas_thread_timeout();
}

}  // namespace bs::bim
