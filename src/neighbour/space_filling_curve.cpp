#include "shard/neighbour/space_filling_curve.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace shard::neighbour {

namespace {
// Spread the low 21 bits of v so that two zero bits separate consecutive bits.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
// Spread the low 32 bits of v so that one zero bit separates consecutive bits.
std::uint64_t spread2(std::uint64_t v) {
  v &= 0xffffffffULL;
  v = (v | v << 16) & 0x0000ffff0000ffffULL;
  v = (v | v << 8) & 0x00ff00ff00ff00ffULL;
  v = (v | v << 4) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | v << 2) & 0x3333333333333333ULL;
  v = (v | v << 1) & 0x5555555555555555ULL;
  return v;
}
} // namespace

std::uint64_t morton_key(int dim, const std::uint32_t* cell) {
  if (dim == 1)
    return cell[0];
  if (dim == 2)
    return spread2(cell[0]) | spread2(cell[1]) << 1;
  return spread3(cell[0]) | spread3(cell[1]) << 1 | spread3(cell[2]) << 2;
}

std::vector<std::size_t> morton_order(int dim, const double* x, std::size_t n) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (n == 0)
    return order;
  double lo[3], hi[3];
  for (int d = 0; d < dim; ++d) {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      lo[d] = std::min(lo[d], x[i * dim + d]);
      hi[d] = std::max(hi[d], x[i * dim + d]);
    }
  const double cells = dim == 3 ? 2097151.0 : (dim == 2 ? 4294967295.0 : 4294967295.0);
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      const double span = hi[d] - lo[d];
      const double t = span > 0 ? (x[i * dim + d] - lo[d]) / span : 0.0;
      c[d] = static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * cells);
    }
    key[i] = morton_key(dim, c);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

} // namespace shard::neighbour
