#include "shard/setup/shapes.hpp"

#include <cmath>

namespace shard::setup {

using config::ShapeType;
using config::Vec3;

namespace {
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Plate: a box of `thickness` along its axis (one of x, y, z) centred on `center`, with lateral
// `width` along the two other axes in cyclic order.
int plate_axis(const config::Shape& s) {
  int best = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(s.axis[static_cast<std::size_t>(d)]) >
        std::abs(s.axis[static_cast<std::size_t>(best)]))
      best = d;
  return best;
}
Bounds plate_bounds(const config::Shape& s) {
  const int a = plate_axis(s);
  Bounds b;
  for (int d = 0; d < 3; ++d) {
    const auto u = static_cast<std::size_t>(d);
    double half;
    if (d == a)
      half = 0.5 * s.thickness;
    else
      half = 0.5 * s.width[static_cast<std::size_t>((d - a + 2) % 3)];
    b.lo[u] = s.center[u] - half;
    b.hi[u] = s.center[u] + half;
  }
  return b;
}
} // namespace

bool is_box(const config::Shape& s) {
  return s.type == ShapeType::segment || s.type == ShapeType::rectangle ||
         s.type == ShapeType::box || s.type == ShapeType::plate;
}

Bounds bounds_of(const config::Shape& s, int dim) {
  Bounds b;
  switch (s.type) {
  case ShapeType::segment:
  case ShapeType::rectangle:
  case ShapeType::box:
    b.lo = s.min;
    b.hi = s.max;
    break;
  case ShapeType::plate:
    b = plate_bounds(s);
    break;
  case ShapeType::disk:
  case ShapeType::annulus:
  case ShapeType::sphere:
    for (int d = 0; d < dim; ++d) {
      const auto u = static_cast<std::size_t>(d);
      b.lo[u] = s.center[u] - s.radius;
      b.hi[u] = s.center[u] + s.radius;
    }
    break;
  case ShapeType::cylinder:
    for (int d = 0; d < 3; ++d) {
      const auto u = static_cast<std::size_t>(d);
      const double end = s.center[u] + s.length * s.axis[u];
      // Extent of a disk of the radius perpendicular to the axis: r sqrt(1 - a_d^2).
      const double rad = s.radius * std::sqrt(std::max(0.0, 1.0 - s.axis[u] * s.axis[u]));
      b.lo[u] = std::min(s.center[u], end) - rad;
      b.hi[u] = std::max(s.center[u], end) + rad;
    }
    break;
  }
  return b;
}

bool inside(const config::Shape& s, int dim, const Vec3& p) {
  switch (s.type) {
  case ShapeType::segment:
  case ShapeType::rectangle:
  case ShapeType::box:
  case ShapeType::plate: {
    const Bounds b = bounds_of(s, dim);
    for (int d = 0; d < dim; ++d) {
      const auto u = static_cast<std::size_t>(d);
      if (p[u] < b.lo[u] || p[u] > b.hi[u])
        return false;
    }
    return true;
  }
  case ShapeType::disk:
  case ShapeType::sphere: {
    const Vec3 r = sub(p, s.center);
    return dot(r, r) <= s.radius * s.radius;
  }
  case ShapeType::annulus: {
    const Vec3 r = sub(p, s.center);
    const double r2 = dot(r, r);
    return r2 <= s.radius * s.radius && r2 >= s.inner_radius * s.inner_radius;
  }
  case ShapeType::cylinder: {
    const Vec3 r = sub(p, s.center);
    const double along = dot(r, s.axis);
    if (along < 0.0 || along > s.length)
      return false;
    const double nose_start = s.length - s.radius;
    if (s.hemispherical_nose && along > nose_start) {
      // Inside the hemisphere of the nose, centred on the axis at nose_start.
      const double beyond = along - nose_start;
      return dot(r, r) - along * along + beyond * beyond <= s.radius * s.radius;
    }
    const double perp2 = dot(r, r) - along * along;
    return perp2 <= s.radius * s.radius;
  }
  }
  return false;
}

} // namespace shard::setup
