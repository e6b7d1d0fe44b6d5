#include <algorithm>
#include <cmath>
#include <limits>

#include "shard/hydro/artificial_viscosity.hpp"
#include "shard/hydro/sph_equations.hpp"
#include "shard/kernel/for_each_kernel.hpp"
#include "shard/kernel/kernel.hpp"

namespace shard::hydro {

template <int D, class Shape>
double momentum_energy(core::ParticleStore& s, const neighbour::CellList& nl,
                       const ForceParameters& params) {
  using K = kernel::Kernel<Shape, D>;
  const double* x = s.x.data();
  const double* v = s.v.data();
  const double* m = s.m.data();
  const double* h = s.h.data();
  const double* rho = s.rho.data();
  const double* p = s.p.data();
  const double* cs = s.cs.data();
  const auto& av = params.viscosity;
  double dt_min = std::numeric_limits<double>::max();

  for (std::size_t i = nl.first(); i < nl.last(); ++i) {
    const double hi = h[i];
    const double pi_rho2 = p[i] / (rho[i] * rho[i]);
    const double fi = av.balsara ? balsara_factor(s.div_v[i], s.curl_v[i], cs[i], hi) : 1.0;
    double acc[D] = {};
    double xs[D] = {};
    double du = 0.0, drho = 0.0, mu_max = 0.0;
    for (const std::int32_t jj : nl.neighbours(i)) {
      const auto j = static_cast<std::size_t>(jj);
      double dx[D], dv[D];
      double r2 = 0.0, vdotx = 0.0;
      for (int d = 0; d < D; ++d) {
        dx[d] = x[i * D + d] - x[j * D + d];
        dv[d] = v[i * D + d] - v[j * D + d];
        r2 += dx[d] * dx[d];
        vdotx += dv[d] * dx[d];
      }
      if (r2 == 0.0)
        continue;
      const double hj = h[j];
      const double reach = K::support * std::max(hi, hj);
      if (r2 >= reach * reach)
        continue; // in the list's skin only
      const double r = std::sqrt(r2);
      // gW_ij = g x_ij
      const double g = 0.5 * (K::dw_dr(r, hi) + K::dw_dr(r, hj)) / r;
      double visc = 0.0;
      if (vdotx < 0.0) {
        const double fj = av.balsara ? balsara_factor(s.div_v[j], s.curl_v[j], cs[j], hj) : 1.0;
        const auto pv = monaghan_gingold(vdotx, r2, 0.5 * (hi + hj), 0.5 * (cs[i] + cs[j]),
                                         0.5 * (rho[i] + rho[j]), av.alpha, av.beta, av.epsilon);
        visc = 0.5 * (fi + fj) * pv.pi;
        mu_max = std::max(mu_max, pv.mu);
      }
      const double f = pi_rho2 + p[j] / (rho[j] * rho[j]) + visc;
      const double mg = m[j] * g;
      for (int d = 0; d < D; ++d)
        acc[d] -= mg * f * dx[d];
      du += mg * (pi_rho2 + 0.5 * visc) * vdotx;
      drho += mg * vdotx;
      if (params.xsph > 0.0) {
        const double w = 0.5 * (K::w(r, hi) + K::w(r, hj));
        const double c = m[j] / (0.5 * (rho[i] + rho[j])) * w;
        for (int d = 0; d < D; ++d)
          xs[d] -= c * dv[d];
      }
    }
    for (int d = 0; d < D; ++d) {
      s.a[i * D + d] = acc[d];
      s.xsph[i * D + d] = params.xsph * xs[d];
    }
    s.du_dt[i] = du;
    if (params.continuity)
      s.drho_dt[i] = drho;
    const double signal = cs[i] + 1.2 * (av.alpha * cs[i] + av.beta * mu_max);
    if (signal > 0.0)
      dt_min = std::min(dt_min, params.cfl * hi / signal);
  }
  return dt_min;
}

#define SHARD_INSTANTIATE(D, SHAPE)                                                                \
  template double momentum_energy<D, kernel::SHAPE<D>>(                                            \
      core::ParticleStore&, const neighbour::CellList&, const ForceParameters&);
SHARD_FOR_EACH_KERNEL(SHARD_INSTANTIATE)
#undef SHARD_INSTANTIATE

} // namespace shard::hydro
