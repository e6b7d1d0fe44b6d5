#pragma once
// The Domain hides MPI from the solver: which particles this rank computes, exchange of the
// fields a stage produced, and global reductions.
//
// Decomposition used here: every rank holds the whole particle set (replicated data) in the same
// space-filling-curve order; rank r computes the contiguous block [first, last) of that order and
// the blocks are exchanged after each stage with MPI_Allgatherv. Each particle's sums run over the
// same neighbours in the same order whatever the rank count, so results are identical on any
// number of ranks. Memory per rank grows with the total particle count.
#include <mpi.h>

#include <cstddef>
#include <vector>

namespace shard::parallel {

class Domain {
public:
  explicit Domain(MPI_Comm comm);

  int rank() const { return rank_; }
  int size() const { return size_; }
  MPI_Comm comm() const { return comm_; }
  bool is_root() const { return rank_ == 0; }

  // Split n particles into contiguous blocks, one per rank, balanced by count.
  void partition(std::size_t n);
  std::size_t first() const { return first_; }
  std::size_t last() const { return last_; }
  std::size_t first_of(int r) const { return bounds_[static_cast<std::size_t>(r)]; }
  std::size_t last_of(int r) const { return bounds_[static_cast<std::size_t>(r) + 1]; }

  // Every rank sends its block of `field` (components per particle) and receives the others'.
  void allgather(std::vector<double>& field, int components) const;

  double min(double value) const;
  double max(double value) const;
  bool any(bool flag) const;
  void barrier() const;

private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::vector<std::size_t> bounds_;
  std::size_t first_ = 0, last_ = 0;
  mutable std::vector<int> counts_, displs_;
};

} // namespace shard::parallel
