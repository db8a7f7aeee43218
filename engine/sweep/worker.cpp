// The worker side of a local sweep; see worker.hpp.
#include "sweep/worker.hpp"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace bs::sweep {

void become_worker() {
  const char* parent = std::getenv("BUOYSCOPE_SWEEP_PARENT");
  if (!parent) return;
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  // The parent may have died before the line above: then this process was re-parented.
  if (std::to_string(::getppid()) != parent) std::_Exit(kExitInternal);
}

}  // namespace bs::sweep
