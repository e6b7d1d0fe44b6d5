// The route under the halo, the point halo and the dump's redistribution: rows grouped by
// destination arrive grouped by source in rank order, each source's rows in the order it listed
// them, with every component of a row.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "mpi_test_support.hpp"
#include "shard/parallel/row_route.hpp"

using namespace shard;

namespace {

// The value component c of local row i of rank r.
double value(int r, std::size_t i, std::size_t c) {
  return 1000.0 * r + 10.0 * static_cast<double>(i) + static_cast<double>(c);
}

} // namespace

TEST(RowRoute, RowsArriveBySourceInListedOrder) {
  const int here = test::world_rank(), P = test::world_size();
  // Rank r holds 2P + r rows; row i goes to rank i mod P, listed from the last row down.
  const std::size_t n = static_cast<std::size_t>(2 * P + here);
  std::vector<std::vector<std::size_t>> rows(static_cast<std::size_t>(P));
  for (std::size_t i = n; i-- > 0;)
    rows[i % static_cast<std::size_t>(P)].push_back(i);
  const parallel::RowRoute route(MPI_COMM_WORLD, rows);
  ASSERT_EQ(route.rows().size(), n);

  constexpr std::size_t width = 3;
  std::vector<double> values(n * width);
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    ids[i] = 100 * here + static_cast<std::int64_t>(i);
    for (std::size_t c = 0; c < width; ++c)
      values[i * width + c] = value(here, i, c);
  }
  const std::vector<double> arrived = route.exchange(values.data(), width);
  const std::vector<std::int64_t> arrived_ids = route.exchange(ids.data(), 1);

  std::vector<double> expected;
  std::vector<std::int64_t> expected_ids;
  for (int r = 0; r < P; ++r)
    for (std::size_t i = static_cast<std::size_t>(2 * P + r); i-- > 0;)
      if (i % static_cast<std::size_t>(P) == static_cast<std::size_t>(here)) {
        expected_ids.push_back(100 * r + static_cast<std::int64_t>(i));
        for (std::size_t c = 0; c < width; ++c)
          expected.push_back(value(r, i, c));
      }
  EXPECT_EQ(route.received(), expected_ids.size());
  EXPECT_EQ(arrived, expected);
  EXPECT_EQ(arrived_ids, expected_ids);
}

TEST(RowRoute, CountsMustMatchTheRows) {
  const auto P = static_cast<std::size_t>(test::world_size());
  std::vector<int> counts(P, 0);
  counts[0] = 2; // two rows counted, one listed
  EXPECT_THROW(parallel::RowRoute(MPI_COMM_WORLD, {0}, counts), std::logic_error);
  std::vector<int> one_too_many(P + 1, 0); // a count for a rank that does not exist
  EXPECT_THROW(parallel::RowRoute(MPI_COMM_WORLD, {}, one_too_many), std::logic_error);
}
