// Sweeps over MPI ranks (`mpirun -np N buoyscope sweep SPEC --out DIR`): each rank runs its share
// of the cases (sweep/distribute.hpp) with its own worker processes, then rank 0 gathers every
// rank's case records and writes the table. MPI (Debian's libopenmpi-dev) is an optional build
// feature (BUOYSCOPE_WITH_MPI, on when found): mpi_runner.cpp with it, mpi_runner_none.cpp
// without. Nothing else includes MPI.
#pragma once

#include <string>
#include <vector>

namespace bs::sweep {

// The number of processes an MPI launcher started (OpenMPI's OMPI_COMM_WORLD_SIZE, PMI_SIZE of
// MPICH's Hydra and of srun, PMIX_SIZE), 0 when this process was not started by one.
int mpi_launch_size();
// Whether this build has MPI.
bool mpi_built();

// MPI_Init on construction, MPI_Finalize on destruction (InputError without MPI).
class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's string, in rank order, on rank 0 (an empty vector on the others).
  std::vector<std::string> gather(const std::string& mine) const;
  // Rank 0's value, on every rank.
  int broadcast(int value) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace bs::sweep
