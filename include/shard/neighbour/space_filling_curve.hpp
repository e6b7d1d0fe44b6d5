#pragma once
// Morton (Z-order) keys for ordering particles along a space-filling curve (Warren & Salmon
// 1993), so that particles close in space are close in memory.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shard::neighbour {

// Interleave the bits of integer cell coordinates (at most 21 bits each in 3D, 32 in 2D).
std::uint64_t morton_key(int dim, const std::uint32_t* cell);

// The permutation that sorts n points (dim interleaved coordinates) along the Morton curve of a
// 2^bits grid over their bounding box; ties keep their current order (stable).
std::vector<std::size_t> morton_order(int dim, const double* x, std::size_t n);

} // namespace shard::neighbour
