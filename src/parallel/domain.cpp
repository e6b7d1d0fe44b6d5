#include "shard/parallel/domain.hpp"

#include <limits>
#include <stdexcept>

namespace shard::parallel {

Domain::Domain(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  partition(0);
}

void Domain::partition(std::size_t n) {
  bounds_.assign(static_cast<std::size_t>(size_) + 1, 0);
  for (int r = 0; r <= size_; ++r)
    bounds_[static_cast<std::size_t>(r)] =
        n * static_cast<std::size_t>(r) / static_cast<std::size_t>(size_);
  first_ = bounds_[static_cast<std::size_t>(rank_)];
  last_ = bounds_[static_cast<std::size_t>(rank_) + 1];
}

void Domain::allgather(std::vector<double>& field, int components) const {
  if (size_ == 1)
    return;
  counts_.resize(static_cast<std::size_t>(size_));
  displs_.resize(static_cast<std::size_t>(size_));
  const auto nc = static_cast<std::size_t>(components);
  for (int r = 0; r < size_; ++r) {
    const std::size_t c = (last_of(r) - first_of(r)) * nc;
    const std::size_t d = first_of(r) * nc;
    if (c > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        d > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::length_error("Domain::allgather: field too large for one MPI message");
    counts_[static_cast<std::size_t>(r)] = static_cast<int>(c);
    displs_[static_cast<std::size_t>(r)] = static_cast<int>(d);
  }
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, field.data(), counts_.data(), displs_.data(),
                 MPI_DOUBLE, comm_);
}

double Domain::min(double value) const {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return out;
}

double Domain::max(double value) const {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

bool Domain::any(bool flag) const {
  int in = flag ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, comm_);
  return out != 0;
}

void Domain::barrier() const {
  MPI_Barrier(comm_);
}

} // namespace shard::parallel
