#pragma once
// A halo of points for pairwise searches outside the particle domain (the fragment bonds): each
// rank copies its points to every other rank whose bounding box lies within `reach` of them, so
// that every pair of points closer than `reach` is seen on both owners' ranks.
#include <cstddef>
#include <vector>

#include <mpi.h>

#include "shard/parallel/collectives.hpp"

namespace shard::parallel {

class PointHalo {
public:
  // Collective. `points` holds n points of `stride` values each, the first `dim` of which are
  // the coordinates.
  PointHalo(MPI_Comm comm, const std::vector<double>& points, std::size_t stride, std::size_t dim,
            double reach);

  // Collective: sends `components` values per point of the send list (values indexed by local
  // point) and returns the values received, in rank order.
  template <class T>
  std::vector<T> exchange(const std::vector<T>& values, std::size_t components) const {
    std::vector<T> out;
    out.reserve(send_.size() * components);
    for (const std::size_t i : send_) {
      const auto first = values.begin() + static_cast<std::ptrdiff_t>(i * components);
      out.insert(out.end(), first, first + static_cast<std::ptrdiff_t>(components));
    }
    const int c = checked_count(components);
    const std::vector<int> sc = scaled(send_counts_, c), sd = scaled(send_displs_, c);
    const std::vector<int> rc = scaled(recv_counts_, c), rd = scaled(recv_displs_, c);
    std::vector<T> in(received() * components);
    MPI_Alltoallv(out.data(), sc.data(), sd.data(), mpi_type<T>(), in.data(), rc.data(), rd.data(),
                  mpi_type<T>(), comm_);
    return in;
  }

  // The number of points received.
  std::size_t received() const;

private:
  static std::vector<int> scaled(std::vector<int> counts, int factor);

  MPI_Comm comm_;
  std::vector<std::size_t> send_; // local point indices, grouped by destination rank
  std::vector<int> send_counts_, send_displs_, recv_counts_, recv_displs_;
};

} // namespace shard::parallel
