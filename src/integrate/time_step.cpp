#include "shard/integrate/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shard::integrate {

double force_limited_dt(int dim, const double* a, const double* h, std::size_t n, double factor) {
  double dt = std::numeric_limits<double>::max();
  const auto D = static_cast<std::size_t>(dim);
  for (std::size_t i = 0; i < n; ++i) {
    double a2 = 0.0;
    for (std::size_t d = 0; d < D; ++d)
      a2 += a[i * D + d] * a[i * D + d];
    if (a2 > 0.0)
      dt = std::min(dt, factor * std::sqrt(h[i] / std::sqrt(a2)));
  }
  return dt;
}

} // namespace shard::integrate
