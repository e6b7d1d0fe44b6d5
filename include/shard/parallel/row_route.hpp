#pragma once
// Rows of a local table sent to other ranks: the one exchange under the particle migration and
// halo (domain.hpp), the point halo of the fragment bonds (point_halo.hpp) and the redistribution
// of a dump by id (redistribution.hpp). A route is a list of local row indices grouped by
// destination rank; made once (a collective call exchanges the counts), it then carries any
// number of fields, each row with its components, and returns what arrived, grouped by source
// rank in rank order and, within a source, in the order that rank listed its rows.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <mpi.h>

#include "shard/parallel/collectives.hpp"

namespace shard::parallel {

class RowRoute {
public:
  RowRoute() = default;
  // Collective. `rows`: local row indices, those for rank 0 first, then rank 1, ...; `counts`:
  // how many go to each rank (one entry per rank, summing to rows.size()).
  RowRoute(MPI_Comm comm, std::vector<std::size_t> rows, std::vector<int> counts);
  // The same from one list of rows per destination rank.
  RowRoute(MPI_Comm comm, const std::vector<std::vector<std::size_t>>& rows_per_rank);

  // The local rows sent, in route order.
  const std::vector<std::size_t>& rows() const { return rows_; }
  // The number of rows that arrive.
  std::size_t received() const { return received_; }

  // Collective: sends `width` values per row, given packed in route order (row k of the route
  // at packed[k * width]), and returns the rows that arrived.
  template <class T> std::vector<T> exchange_packed(const T* packed, std::size_t width) const {
    std::vector<T> arrived(received_ * width);
    alltoallv(packed, arrived.data(), width, mpi_type<T>());
    return arrived;
  }
  // Collective: sends the route's rows of `values` (`components` values per local row).
  template <class T> std::vector<T> exchange(const T* values, std::size_t components) const {
    std::vector<T> packed(rows_.size() * components);
    for (std::size_t k = 0; k < rows_.size(); ++k)
      std::copy_n(values + rows_[k] * components, components, packed.data() + k * components);
    return exchange_packed(packed.data(), components);
  }

private:
  void alltoallv(const void* sent, void* arrived, std::size_t width, MPI_Datatype type) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<std::size_t> rows_;
  std::vector<int> send_counts_, recv_counts_;
  std::size_t received_ = 0;
};

} // namespace shard::parallel
