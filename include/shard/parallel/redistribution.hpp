#pragma once
// Redistribution by global id: rows held in any order on any rank, moved to contiguous id blocks.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/parallel/collective_error.hpp"
#include "shard/parallel/row_route.hpp"

namespace shard::parallel {

// Rank r owns the ids [start(r), start(r) + count(r)) of n: the contiguous blocks of a
// distributed table in id order (the rows of a dump that rank r writes).
struct BlockLayout {
  std::int64_t n;
  int ranks;
  [[nodiscard]] std::int64_t start(int r) const {
    const std::int64_t base = n / ranks;
    const std::int64_t extra = n % ranks;
    return r * base + std::min<std::int64_t>(r, extra);
  }
  [[nodiscard]] std::int64_t count(int r) const { return start(r + 1) - start(r); }
  [[nodiscard]] int owner(std::int64_t id) const {
    const std::int64_t base = n / ranks;
    const std::int64_t extra = n % ranks;
    if (id < extra * (base + 1)) {
      return static_cast<int>(id / (base + 1));
    }
    return static_cast<int>(extra + (id - extra * (base + 1)) / base);
  }
};

// Moves every local row (given by its global id) to the rank whose block holds the id, and into
// id order there. Collective; every id of 0..n-1 must be present exactly once over the ranks.
class Redistribution {
public:
  Redistribution(const CollectiveCheck& col, const BlockLayout& layout,
                 std::span<const std::int64_t> ids);

  [[nodiscard]] std::int64_t block_count() const { return block_count_; }

  // Rows of `components` values each, local order in, block (id) order out.
  template <typename T> std::vector<T> to_blocks(const T* local, int components) const {
    const auto width = static_cast<std::size_t>(components);
    const std::vector<T> arrived = route_.exchange(local, width);
    std::vector<T> block(arrived.size());
    for (std::size_t k = 0; k < slot_.size(); ++k) {
      std::copy_n(arrived.data() + k * width, width, block.data() + slot_[k] * width);
    }
    return block;
  }

private:
  RowRoute route_;                // local rows, grouped by destination rank
  std::vector<std::size_t> slot_; // arrived row k goes to block row slot_[k]
  std::int64_t block_count_ = 0;
};

} // namespace shard::parallel
