#include "shard/parallel/row_route.hpp"

#include <stdexcept>
#include <utility>

namespace shard::parallel {

namespace {

std::vector<int> displacements(const std::vector<int>& counts, int width) {
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r)
    displs[r] = displs[r - 1] + checked_count(static_cast<std::size_t>(counts[r - 1]) *
                                              static_cast<std::size_t>(width));
  return displs;
}

std::vector<int> scaled(std::vector<int> counts, int width) {
  for (int& c : counts)
    c = checked_count(static_cast<std::size_t>(c) * static_cast<std::size_t>(width));
  return counts;
}

} // namespace

RowRoute::RowRoute(MPI_Comm comm, std::vector<std::size_t> rows, std::vector<int> counts)
    : comm_(comm), rows_(std::move(rows)), send_counts_(std::move(counts)),
      recv_counts_(send_counts_.size(), 0) {
  if (send_counts_.size() != static_cast<std::size_t>(size(comm_)))
    throw std::logic_error("RowRoute: one count per rank");
  std::size_t listed = 0;
  for (const int c : send_counts_)
    listed += static_cast<std::size_t>(c);
  if (listed != rows_.size())
    throw std::logic_error("RowRoute: the counts do not add up to the rows");
  MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, comm_);
  for (const int c : recv_counts_)
    received_ += static_cast<std::size_t>(c);
}

RowRoute::RowRoute(MPI_Comm comm, const std::vector<std::vector<std::size_t>>& rows_per_rank)
    : RowRoute(
          comm,
          [&] {
            std::vector<std::size_t> rows;
            for (const auto& r : rows_per_rank)
              rows.insert(rows.end(), r.begin(), r.end());
            return rows;
          }(),
          [&] {
            std::vector<int> counts;
            for (const auto& r : rows_per_rank)
              counts.push_back(checked_count(r.size()));
            return counts;
          }()) {}

void RowRoute::alltoallv(const void* sent, void* arrived, std::size_t width,
                         MPI_Datatype type) const {
  const int w = checked_count(width);
  const std::vector<int> sc = scaled(send_counts_, w), rc = scaled(recv_counts_, w);
  const std::vector<int> sd = displacements(send_counts_, w), rd = displacements(recv_counts_, w);
  MPI_Alltoallv(sent, sc.data(), sd.data(), type, arrived, rc.data(), rd.data(), type, comm_);
}

} // namespace shard::parallel
