#pragma once
// Lattice points filling a body's bounding box: simple cubic (square in 2D) or hexagonal close
// packed (hexagonal in 2D: rows dx sqrt(3)/2 apart, alternate rows shifted by dx/2; 3D: ABAB
// layers dx sqrt(2/3) apart). Each point carries the volume of its lattice cell.
#include <array>
#include <vector>

#include "shard/config/config.hpp"

namespace shard::setup {

struct LatticePoints {
  std::vector<std::array<double, 3>> points;
  double cell_volume = 0.0; // m^d per point
};

// Points of the lattice with spacing dx covering [lo, hi] (componentwise, dim components),
// anchored so that a cubic lattice fills a box exactly with cell centres half a spacing inside
// its faces; for boxes the spacing is adjusted per axis so that the box is tiled exactly.
LatticePoints make_lattice(config::Lattice type, int dim, const config::Vec3& lo,
                           const config::Vec3& hi, double dx, bool fit_box);

} // namespace shard::setup
