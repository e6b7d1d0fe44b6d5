#include "shard/analysis/conservation.hpp"

#include <cmath>

namespace shard::analysis {

Totals totals(const core::ParticleStore& s) {
  Totals t;
  const auto D = static_cast<std::size_t>(s.dim());
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const double m = s.m[i];
    double v2 = 0.0;
    for (std::size_t d = 0; d < D; ++d) {
      const double vd = s.v[i * D + d];
      t.momentum[d] += m * vd;
      v2 += vd * vd;
    }
    t.momentum_scale += m * std::sqrt(v2);
    t.mass += m;
    t.kinetic += 0.5 * m * v2;
    t.internal += m * s.u[i];
  }
  return t;
}

} // namespace shard::analysis
