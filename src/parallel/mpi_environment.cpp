#include "shard/parallel/mpi_environment.hpp"

#include <cstdlib>

namespace shard::parallel {

MpiEnvironment::MpiEnvironment(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
}

MpiEnvironment::~MpiEnvironment() {
  MPI_Finalize();
}

void MpiEnvironment::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort(); // MPI_Abort does not return
}

} // namespace shard::parallel
