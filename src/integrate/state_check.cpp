#include "shard/integrate/state_check.hpp"

#include <cmath>
#include <sstream>

namespace shard::integrate {

void check_state(const core::ParticleStore& s) {
  const auto D = static_cast<std::size_t>(s.dim());
  std::ostringstream msg;
  int bad = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    bool ok = s.rho[i] > 0.0 && s.h[i] > 0.0 && std::isfinite(s.rho[i]) && std::isfinite(s.h[i]) &&
              std::isfinite(s.u[i]) && std::isfinite(s.p[i]);
    for (std::size_t d = 0; d < D; ++d)
      ok = ok && std::isfinite(s.x[i * D + d]) && std::isfinite(s.v[i * D + d]);
    if (ok)
      continue;
    ++count;
    if (bad++ >= 5)
      continue;
    msg << (bad > 1 ? "; " : "") << "particle " << s.id[i] << " (material " << s.material[i]
        << ") at (";
    for (std::size_t d = 0; d < D; ++d)
      msg << (d ? ", " : "") << s.x[i * D + d];
    msg << ") rho=" << s.rho[i] << " h=" << s.h[i] << " u=" << s.u[i] << " p=" << s.p[i];
  }
  if (count > 0)
    throw PhysicsFailure("invalid state in " + std::to_string(count) +
                         " particle(s): " + msg.str());
}

} // namespace shard::integrate
