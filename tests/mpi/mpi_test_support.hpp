#pragma once
// Shared by the tests run under mpirun through mpi_test_main.cpp.
#include <filesystem>

#include <mpi.h>

namespace shard::test {

// A fresh directory visible to every rank, made by rank 0 before the tests start. It is removed
// after a fully successful run and kept (with its path printed) otherwise.
const std::filesystem::path& scratch_dir();

inline int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

inline int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

} // namespace shard::test
