#include "shard/setup/setup_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "shard/config/deck.hpp"

namespace shard::setup {

namespace {

std::string body_name(const config::Config& cfg, std::size_t b) {
  return "[[body]] " + std::to_string(b + 1) + " (material '" + cfg.bodies[b].material + "')";
}

[[noreturn]] void refuse(const config::Config& cfg, std::size_t b, const std::string& message) {
  throw config::DeckError(cfg.deck_path, cfg.bodies[b].where, body_name(cfg, b) + " " + message);
}

std::string length(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", metres);
  return text;
}

// Particles of two bodies closer than the allowed gap, found on a grid of cells as wide as the
// largest gap: every such pair lies in the same or adjacent cells.
void check_overlaps(const config::Config& cfg, const core::ParticleStore& s, int D) {
  const std::size_t n = s.n_real();
  const std::size_t nb = cfg.bodies.size();
  if (nb < 2 || n == 0)
    return;
  // The gap below which two bodies' particles overlap: half the smaller spacing, less what
  // the lattices' jitter may bring them closer.
  const auto gap = [&](std::size_t a, std::size_t b) {
    const auto& A = cfg.bodies[a];
    const auto& B = cfg.bodies[b];
    return std::max(0.0, 0.5 * std::min(A.spacing, B.spacing) - A.jitter * A.spacing -
                             B.jitter * B.spacing);
  };
  double cell = 0.0;
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = a + 1; b < nb; ++b)
      cell = std::max(cell, gap(a, b));
  if (!(cell > 0.0))
    return;
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  const auto key_of = [&](std::size_t i) {
    Key k{0, 0, 0};
    for (int d = 0; d < D; ++d)
      k[static_cast<std::size_t>(d)] =
          static_cast<std::int64_t>(std::floor(s.x[i * static_cast<std::size_t>(D) + d] / cell));
    return k;
  };
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> cells;
  for (std::size_t i = 0; i < n; ++i)
    cells[key_of(i)].push_back(i);
  for (std::size_t i = 0; i < n; ++i) {
    const Key k = key_of(i);
    const auto bi = static_cast<std::size_t>(s.body[i]);
    Key o{0, 0, 0};
    const int reach[3] = {1, D > 1 ? 1 : 0, D > 2 ? 1 : 0};
    for (o[0] = k[0] - reach[0]; o[0] <= k[0] + reach[0]; ++o[0])
      for (o[1] = k[1] - reach[1]; o[1] <= k[1] + reach[1]; ++o[1])
        for (o[2] = k[2] - reach[2]; o[2] <= k[2] + reach[2]; ++o[2]) {
          const auto it = cells.find(o);
          if (it == cells.end())
            continue;
          for (const std::size_t j : it->second) {
            const auto bj = static_cast<std::size_t>(s.body[j]);
            if (bj <= bi) // each pair of bodies once, from the earlier body's particle
              continue;
            double r2 = 0.0;
            for (int d = 0; d < D; ++d) {
              const double dx = s.x[i * static_cast<std::size_t>(D) + d] -
                                s.x[j * static_cast<std::size_t>(D) + d];
              r2 += dx * dx;
            }
            const double g = gap(bi, bj);
            if (r2 < g * g)
              refuse(cfg, bj,
                     "overlaps " + body_name(cfg, bi) + " (deck line " +
                         std::to_string(cfg.bodies[bi].where.line) + "): particles " +
                         length(std::sqrt(r2)) + " apart, closer than half a spacing");
          }
        }
  }
}

} // namespace

void check_setup(const config::Config& cfg, const core::ParticleStore& s) {
  const int D = config::dimension(cfg.run.geometry);
  const auto Du = static_cast<std::size_t>(D);
  const std::size_t n = s.n_real();
  const std::size_t nb = cfg.bodies.size();
  // Per body: its particle count, its particles' extent, and those outside the active box.
  std::vector<std::size_t> count(nb, 0), inside_box(nb, 0);
  std::vector<std::array<double, 3>> lo(nb), hi(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    lo[b].fill(std::numeric_limits<double>::max());
    hi[b].fill(std::numeric_limits<double>::lowest());
  }
  const auto& box = cfg.sph.active_box;
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(s.body[i]);
    ++count[b];
    bool in = true;
    for (std::size_t d = 0; d < Du; ++d) {
      const double x = s.x[i * Du + d];
      lo[b][d] = std::min(lo[b][d], x);
      hi[b][d] = std::max(hi[b][d], x);
      if (box)
        in = in && x >= (*box)[0][d] && x <= (*box)[1][d];
    }
    inside_box[b] += in ? 1 : 0;
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const double dx = cfg.bodies[b].spacing;
    if (count[b] == 0)
      continue; // an empty body is the deck reader's error
    for (std::size_t d = 0; d < Du; ++d) {
      // Sites are a spacing apart (a hexagonal lattice's rows closer, by at most a factor 2).
      const double across = (hi[b][d] - lo[b][d]) / dx;
      if (across < 0.5)
        refuse(cfg, b,
               "has " + std::to_string(count[b]) + " particle(s), a single layer along " +
                   std::string(1, "xyz"[d]) + ": its spacing " + length(dx) +
                   " is too coarse for its size (at least two particles across are needed)");
    }
    if (box && inside_box[b] == 0)
      refuse(cfg, b, "lies wholly outside [sph] active_box: every particle would be inert");
  }
  // Particles behind a mirror: the material side of a wall or symmetry plane is that of its
  // normal.
  for (const auto& plane : cfg.boundaries) {
    if (plane.type != config::BoundaryType::wall && plane.type != config::BoundaryType::reflecting)
      continue;
    for (std::size_t i = 0; i < n; ++i) {
      double side = 0.0;
      for (std::size_t d = 0; d < Du; ++d)
        side += (s.x[i * Du + d] - plane.point[d]) * plane.normal[d];
      const auto b = static_cast<std::size_t>(s.body[i]);
      if (side < -1e-9 * cfg.bodies[b].spacing)
        refuse(
            cfg, b,
            "has particles behind the " +
                std::string(plane.type == config::BoundaryType::wall ? "wall" : "symmetry plane") +
                " of deck line " + std::to_string(plane.where.line) + " (" + length(-side) +
                " on the far side of its normal)");
    }
  }
  check_overlaps(cfg, s, D);
}

} // namespace shard::setup
