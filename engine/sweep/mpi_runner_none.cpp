// A build without MPI (BUOYSCOPE_WITH_MPI=OFF or no libopenmpi-dev); see mpi_runner.hpp.
#include "core/error.hpp"
#include "sweep/mpi_runner.hpp"

namespace bs::sweep {

bool mpi_built() {
  return false;
}

MpiWorld::MpiWorld() {
  throw InputError(
      "this buoyscope was built without MPI (install libopenmpi-dev and rebuild, or configure "
      "with -DBUOYSCOPE_WITH_MPI=ON); under mpirun every rank would run the whole sweep. Run "
      "`buoyscope sweep SPEC --out DIR -j N` or use --slurm instead");
}

MpiWorld::~MpiWorld() = default;

std::vector<std::string> MpiWorld::gather(const std::string& mine) const {
  return {mine};
}

int MpiWorld::broadcast(int value) const {
  return value;
}

}  // namespace bs::sweep
