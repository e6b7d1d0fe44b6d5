#include "shard/config/config.hpp"

namespace shard::config {

int dimension(Geometry g) {
  switch (g) {
  case Geometry::one_d:
    return 1;
  case Geometry::two_d:
    return 2;
  case Geometry::three_d:
    return 3;
  }
  return 3;
}

} // namespace shard::config
