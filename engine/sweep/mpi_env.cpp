// Whether an MPI launcher started this process; see mpi_runner.hpp. Built with and without MPI.
#include <cstdlib>

#include "sweep/mpi_runner.hpp"

namespace bs::sweep {

int mpi_launch_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(var)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  return 0;
}

}  // namespace bs::sweep
