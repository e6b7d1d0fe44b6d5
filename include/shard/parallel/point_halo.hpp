#pragma once
// A halo of points for pairwise searches outside the particle domain (the fragment bonds): each
// rank copies its points to every other rank whose bounding box lies within `reach` of them, so
// that every pair of points closer than `reach` is seen on both owners' ranks.
#include <cstddef>
#include <vector>

#include <mpi.h>

#include "shard/parallel/row_route.hpp"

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
    return route_.exchange(values.data(), components);
  }
  // The number of points received.
  std::size_t received() const { return route_.received(); }

private:
  RowRoute route_; // local point indices, grouped by destination rank
};

} // namespace shard::parallel
