#pragma once
// Adds the wall-clock seconds of a scope to an accumulator (MPI_Wtime).
#include <mpi.h>

namespace shard::core {

class ScopedTimer {
public:
  explicit ScopedTimer(double& accumulator) : acc_(accumulator), t0_(MPI_Wtime()) {}
  ~ScopedTimer() { acc_ += MPI_Wtime() - t0_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& acc_;
  double t0_;
};

} // namespace shard::core
