#pragma once
// Body shapes: bounding boxes and inside tests (1D segment; 2D rectangle, disk, annulus; 3D box,
// sphere, cylinder, plate).
#include "shard/config/config.hpp"

namespace shard::setup {

struct Bounds {
  config::Vec3 lo{0, 0, 0};
  config::Vec3 hi{0, 0, 0};
};

Bounds bounds_of(const config::Shape& shape, int dim);
bool inside(const config::Shape& shape, int dim, const config::Vec3& p);
// True for shapes that are axis-aligned boxes, which a cubic lattice tiles exactly.
bool is_box(const config::Shape& shape);

} // namespace shard::setup
