#include "shard/parallel/redistribution.hpp"

namespace shard::parallel {

Redistribution::Redistribution(const CollectiveCheck& col, const BlockLayout& layout,
                               std::span<const std::int64_t> ids)
    : col_(col), ranks_(col.size()), send_counts_(ranks_, 0), recv_counts_(ranks_, 0) {
  for (const std::int64_t id : ids) {
    ++send_counts_[layout.owner(id)];
  }
  MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, col.comm());

  std::vector<int> next = displacements(send_counts_);
  send_order_.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    send_order_[static_cast<std::size_t>(next[layout.owner(ids[i])]++)] = i;
  }

  std::int64_t received = 0;
  for (const int c : recv_counts_) {
    received += c;
  }
  const std::int64_t block_start = layout.start(col.rank());
  block_count_ = layout.count(col.rank());
  const std::string block_ids =
      "ids " + std::to_string(block_start) + ".." + std::to_string(block_start + block_count_ - 1);
  col.agree(received == block_count_, "global ids are not each present exactly once (" +
                                          std::to_string(received) + " rows arrived for the " +
                                          std::to_string(block_count_) + " " + block_ids + ")");

  std::vector<std::int64_t> sent(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    sent[k] = ids[send_order_[k]];
  }
  std::vector<std::int64_t> arrived(static_cast<std::size_t>(block_count_));
  exchange(sent.data(), arrived.data(), 1, MPI_INT64_T);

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

std::vector<int> Redistribution::displacements(const std::vector<int>& counts) {
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) {
    displs[r] = displs[r - 1] + counts[r - 1];
  }
  return displs;
}

void Redistribution::exchange(const void* sent, void* arrived, int components,
                              MPI_Datatype type) const {
  std::vector<int> send_counts(send_counts_);
  std::vector<int> recv_counts(recv_counts_);
  for (int r = 0; r < ranks_; ++r) {
    send_counts[r] *= components;
    recv_counts[r] *= components;
  }
  const std::vector<int> send_displs = displacements(send_counts);
  const std::vector<int> recv_displs = displacements(recv_counts);
  MPI_Alltoallv(sent, send_counts.data(), send_displs.data(), type, arrived, recv_counts.data(),
                recv_displs.data(), type, col_.comm());
}

} // namespace shard::parallel
