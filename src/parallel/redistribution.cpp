#include "shard/parallel/redistribution.hpp"

namespace shard::parallel {

Redistribution::Redistribution(const CollectiveCheck& col, const BlockLayout& layout,
                               std::span<const std::int64_t> ids) {
  std::vector<int> send_counts(static_cast<std::size_t>(col.size()), 0);
  for (const std::int64_t id : ids) {
    ++send_counts[static_cast<std::size_t>(layout.owner(id))];
  }
  std::vector<int> next(send_counts.size(), 0);
  for (std::size_t r = 1; r < next.size(); ++r) {
    next[r] = next[r - 1] + send_counts[r - 1];
  }
  std::vector<std::size_t> send_order(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    send_order[static_cast<std::size_t>(next[static_cast<std::size_t>(layout.owner(ids[i]))]++)] =
        i;
  }
  route_ = RowRoute(col.comm(), std::move(send_order), std::move(send_counts));

  const auto received = static_cast<std::int64_t>(route_.received());
  const std::int64_t block_start = layout.start(col.rank());
  block_count_ = layout.count(col.rank());
  const std::string block_ids =
      "ids " + std::to_string(block_start) + ".." + std::to_string(block_start + block_count_ - 1);
  col.agree(received == block_count_, "global ids are not each present exactly once (" +
                                          std::to_string(received) + " rows arrived for the " +
                                          std::to_string(block_count_) + " " + block_ids + ")");

  const std::vector<std::int64_t> arrived = route_.exchange(ids.data(), 1);
  slot_.resize(arrived.size());
  std::vector<char> seen(arrived.size(), 0);
  bool unique = true;
  for (std::size_t k = 0; k < arrived.size(); ++k) {
    const auto slot = static_cast<std::size_t>(arrived[k] - block_start);
    unique = unique && seen[slot] == 0;
    seen[slot] = 1;
    slot_[k] = slot;
  }
  col.agree(unique,
            "global ids are not each present exactly once (duplicates among " + block_ids + ")");
}

} // namespace shard::parallel
