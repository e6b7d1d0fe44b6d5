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
                     std::size_t dim, double reach)
    : comm_(comm) {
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
  send_counts_.assign(P, 0);
  send_displs_.assign(P, 0);
  recv_counts_.assign(P, 0);
  recv_displs_.assign(P, 0);
  for (std::size_t r = 0; r < P; ++r) {
    Box box;
    std::copy_n(&corners[6 * r], 3, box.lo.begin());
    std::copy_n(&corners[6 * r + 3], 3, box.hi.begin());
    send_displs_[r] = checked_count(send_.size());
    if (static_cast<int>(r) != here && !box.empty()) {
      for (std::size_t i = 0; i < n; ++i) {
        if (distance2(box, x(i), dim) <= reach * reach) {
          send_.push_back(i);
        }
      }
    }
    send_counts_[r] = checked_count(send_.size()) - send_displs_[r];
  }
  MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, comm);
  for (std::size_t r = 1; r < P; ++r) {
    recv_displs_[r] = recv_displs_[r - 1] + recv_counts_[r - 1];
  }
}

std::size_t PointHalo::received() const {
  return recv_counts_.empty() ? 0
                              : static_cast<std::size_t>(recv_displs_.back() + recv_counts_.back());
}

std::vector<int> PointHalo::scaled(std::vector<int> counts, int factor) {
  for (int& c : counts) {
    c *= factor;
  }
  return counts;
}

} // namespace shard::parallel
