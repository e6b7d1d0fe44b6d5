#include "shard/parallel/point_halo.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace shard::parallel {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

struct Box {
  std::array<double, 3> lo{infinity, infinity, infinity};
  std::array<double, 3> hi{-infinity, -infinity, -infinity};
  bool empty() const { return lo[0] > hi[0]; }
};

double distance2(const Box& box, const double* x, std::size_t dim) {
  double d2 = 0.0;
  for (std::size_t d = 0; d < dim; ++d) {
    const double gap = std::max({box.lo[d] - x[d], 0.0, x[d] - box.hi[d]});
    d2 += gap * gap;
  }
  return d2;
}

} // namespace

PointHalo::PointHalo(MPI_Comm comm, const std::vector<double>& points, std::size_t stride,
                     std::size_t dim, double reach) {
  const std::size_t n = stride > 0 ? points.size() / stride : 0;
  const auto x = [&](std::size_t i) { return &points[i * stride]; };
  Box mine;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < dim; ++d) {
      mine.lo[d] = std::min(mine.lo[d], x(i)[d]);
      mine.hi[d] = std::max(mine.hi[d], x(i)[d]);
    }
  }
  std::array<double, 6> packed{};
  std::copy(mine.lo.begin(), mine.lo.end(), packed.begin());
  std::copy(mine.hi.begin(), mine.hi.end(), packed.begin() + 3);
  const std::vector<double> corners = all_gather(comm, packed.data(), 6);

  const int here = rank(comm);
  const auto P = static_cast<std::size_t>(size(comm));
  std::vector<std::vector<std::size_t>> send(P);
  for (std::size_t r = 0; r < P; ++r) {
    Box box;
    std::copy_n(&corners[6 * r], 3, box.lo.begin());
    std::copy_n(&corners[6 * r + 3], 3, box.hi.begin());
    if (static_cast<int>(r) == here || box.empty())
      continue;
    for (std::size_t i = 0; i < n; ++i) {
      if (distance2(box, x(i), dim) <= reach * reach) {
        send[r].push_back(i);
      }
    }
  }
  route_ = RowRoute(comm, send);
}

} // namespace shard::parallel
