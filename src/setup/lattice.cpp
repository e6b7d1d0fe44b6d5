#include "shard/setup/lattice.hpp"

#include <cmath>

namespace shard::setup {

namespace {
int cells_along(double length, double dx) {
  return std::max(1, static_cast<int>(std::lround(length / dx)));
}
} // namespace

LatticePoints make_lattice(config::Lattice type, int dim, const config::Vec3& lo,
                           const config::Vec3& hi, double dx, bool fit_box) {
  LatticePoints out;
  if (type == config::Lattice::cubic || dim == 1) {
    std::array<int, 3> n{1, 1, 1};
    std::array<double, 3> step{dx, dx, dx};
    out.cell_volume = 1.0;
    for (int d = 0; d < dim; ++d) {
      const double len = hi[static_cast<std::size_t>(d)] - lo[static_cast<std::size_t>(d)];
      if (fit_box) {
        n[static_cast<std::size_t>(d)] = cells_along(len, dx);
        step[static_cast<std::size_t>(d)] = len / n[static_cast<std::size_t>(d)];
      } else {
        n[static_cast<std::size_t>(d)] = static_cast<int>(std::floor(len / dx)) + 1;
      }
      out.cell_volume *= step[static_cast<std::size_t>(d)];
    }
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          std::array<double, 3> p{0, 0, 0};
          const int idx[3] = {i, j, k};
          for (int d = 0; d < dim; ++d) {
            const auto u = static_cast<std::size_t>(d);
            if (fit_box) {
              p[u] = lo[u] + (idx[d] + 0.5) * step[u];
            } else {
              // Centred on the box so that symmetric shapes give symmetric lattices.
              const double span = (n[u] - 1) * step[u];
              p[u] = 0.5 * (lo[u] + hi[u]) - 0.5 * span + idx[d] * step[u];
            }
          }
          out.points.push_back(p);
        }
    return out;
  }
  // Hexagonal (2D) and hexagonal close packed (3D).
  const double row = dx * std::sqrt(3.0) / 2.0;
  const double layer = dx * std::sqrt(2.0 / 3.0);
  out.cell_volume = dim == 2 ? dx * row : dx * dx * dx / std::sqrt(2.0);
  const int nx = static_cast<int>(std::floor((hi[0] - lo[0]) / dx)) + 2;
  const int ny = static_cast<int>(std::floor((hi[1] - lo[1]) / row)) + 2;
  const int nz = dim == 3 ? static_cast<int>(std::floor((hi[2] - lo[2]) / layer)) + 2 : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        std::array<double, 3> p{0, 0, 0};
        // HCP: B layers shift by (dx/2, row/3) and keep the in-layer row offsets.
        const double shift_x = (j % 2) * 0.5 * dx + (k % 2) * 0.5 * dx;
        const double shift_y = (k % 2) * row / 3.0;
        p[0] = lo[0] + (i + 0.25) * dx + shift_x;
        p[1] = lo[1] + 0.5 * row + j * row + shift_y;
        if (dim == 3)
          p[2] = lo[2] + 0.5 * layer + k * layer;
        bool inside = true;
        for (int d = 0; d < dim; ++d)
          inside = inside && p[static_cast<std::size_t>(d)] >= lo[static_cast<std::size_t>(d)] &&
                   p[static_cast<std::size_t>(d)] <= hi[static_cast<std::size_t>(d)];
        if (inside)
          out.points.push_back(p);
      }
  return out;
}

} // namespace shard::setup
