// METIS partition of the coarse cell graph: balance, compactness (edge cut against a random
// assignment, connected parts), determinism, the fallbacks and the migration-minimising
// relabelling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/parallel/cell_graph_partition.hpp"

using shard::parallel::CoarseCell;
using shard::parallel::partition_cells;
using shard::parallel::PartitionResult;
using shard::parallel::relabel_to_minimise_migration;

namespace {

using Coords = std::array<std::int64_t, 3>;

// An nx x ny x nz block of cells (ny = nz = 1 for fewer dimensions) with work(coords) and 8
// particles each.
std::vector<CoarseCell> block(int nx, int ny, int nz,
                              const std::function<double(const Coords&)>& work) {
  std::vector<CoarseCell> cells;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const Coords c{x, y, z};
        cells.push_back({c, work(c), 8});
      }
  return cells;
}

double uniform(const Coords&) {
  return 1.0;
}

bool touch(const CoarseCell& a, const CoarseCell& b, int dim) {
  bool same = true;
  for (int d = 0; d < dim; ++d) {
    const auto k = static_cast<std::size_t>(d);
    const std::int64_t delta = a.coords[k] - b.coords[k];
    if (delta < -1 || delta > 1)
      return false;
    same = same && delta == 0;
  }
  return !same;
}

// Number of touching cell pairs in different parts, by brute force over all pairs.
std::size_t edge_cut(const std::vector<CoarseCell>& cells, int dim, const std::vector<int>& part) {
  std::size_t cut = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::size_t j = i + 1; j < cells.size(); ++j)
      if (part[i] != part[j] && touch(cells[i], cells[j], dim))
        ++cut;
  return cut;
}

std::vector<double> part_work(const std::vector<CoarseCell>& cells, const std::vector<int>& part,
                              int nparts) {
  std::vector<double> load(static_cast<std::size_t>(nparts), 0.0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    load[static_cast<std::size_t>(part[i])] += cells[i].work;
  return load;
}

double imbalance(const std::vector<CoarseCell>& cells, const std::vector<int>& part, int nparts) {
  const std::vector<double> load = part_work(cells, part, nparts);
  const double mean = std::accumulate(load.begin(), load.end(), 0.0) / nparts;
  return *std::max_element(load.begin(), load.end()) / mean - 1.0;
}

// True when the cells of part p form one connected set under the touching relation.
bool connected(const std::vector<CoarseCell>& cells, int dim, const std::vector<int>& part, int p) {
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (part[i] == p)
      members.push_back(i);
  if (members.empty())
    return false;
  std::vector<bool> seen(members.size(), false);
  std::vector<std::size_t> stack{0};
  seen[0] = true;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const std::size_t a = stack.back();
    stack.pop_back();
    for (std::size_t b = 0; b < members.size(); ++b)
      if (!seen[b] && touch(cells[members[a]], cells[members[b]], dim)) {
        seen[b] = true;
        ++reached;
        stack.push_back(b);
      }
  }
  return reached == members.size();
}

// Every label in [0, nparts) and every part non-empty.
void expect_valid_and_full(const PartitionResult& r, std::size_t ncells, int nparts) {
  ASSERT_EQ(r.part.size(), ncells);
  std::vector<std::size_t> count(static_cast<std::size_t>(nparts), 0);
  for (const int p : r.part) {
    ASSERT_GE(p, 0);
    ASSERT_LT(p, nparts);
    ++count[static_cast<std::size_t>(p)];
  }
  for (int p = 0; p < nparts; ++p)
    EXPECT_GT(count[static_cast<std::size_t>(p)], 0U) << "part " << p << " is empty";
}

std::size_t random_cut(const std::vector<CoarseCell>& cells, int dim, int nparts) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, nparts - 1);
  std::vector<int> part(cells.size());
  for (int& p : part)
    p = pick(rng);
  return edge_cut(cells, dim, part);
}

} // namespace

TEST(CellGraphPartition, UniformBlock3D) {
  const auto cells = block(16, 16, 16, uniform);
  for (const int nparts : {2, 3, 4, 7}) {
    SCOPED_TRACE("nparts " + std::to_string(nparts));
    const PartitionResult r = partition_cells(cells, 3, nparts);
    expect_valid_and_full(r, cells.size(), nparts);
    EXPECT_EQ(r.method.rfind("metis-", 0), 0U) << r.method;
    EXPECT_NEAR(r.imbalance, imbalance(cells, r.part, nparts), 1e-12);
    EXPECT_LT(r.imbalance, 0.05);
    const std::size_t cut = edge_cut(cells, 3, r.part);
    const std::size_t cut_random = random_cut(cells, 3, nparts);
    EXPECT_LT(static_cast<double>(cut), 0.25 * static_cast<double>(cut_random))
        << "cut " << cut << " random " << cut_random;
    for (int p = 0; p < nparts; ++p)
      EXPECT_TRUE(connected(cells, 3, r.part, p)) << "part " << p;
    RecordProperty("imbalance_" + std::to_string(nparts), std::to_string(r.imbalance));
    RecordProperty("cut_" + std::to_string(nparts),
                   std::to_string(cut) + "/" + std::to_string(cut_random));
  }
}

TEST(CellGraphPartition, Block2D) {
  const auto cells = block(64, 48, 1, uniform);
  for (const int nparts : {4, 5}) {
    SCOPED_TRACE("nparts " + std::to_string(nparts));
    const PartitionResult r = partition_cells(cells, 2, nparts);
    expect_valid_and_full(r, cells.size(), nparts);
    EXPECT_LT(r.imbalance, 0.05);
    const std::size_t cut = edge_cut(cells, 2, r.part);
    const std::size_t cut_random = random_cut(cells, 2, nparts);
    EXPECT_LT(static_cast<double>(cut), 0.2 * static_cast<double>(cut_random))
        << "cut " << cut << " random " << cut_random;
    for (int p = 0; p < nparts; ++p)
      EXPECT_TRUE(connected(cells, 2, r.part, p)) << "part " << p;
    RecordProperty("imbalance_" + std::to_string(nparts), std::to_string(r.imbalance));
    RecordProperty("cut_" + std::to_string(nparts),
                   std::to_string(cut) + "/" + std::to_string(cut_random));
  }
}

TEST(CellGraphPartition, Line1D) {
  // In 1D contiguous parts are intervals: the cut is nparts - 1 edges.
  const auto cells = block(300, 1, 1, uniform);
  const int nparts = 3;
  const PartitionResult r = partition_cells(cells, 1, nparts);
  expect_valid_and_full(r, cells.size(), nparts);
  EXPECT_LT(r.imbalance, 0.05);
  EXPECT_EQ(edge_cut(cells, 1, r.part), static_cast<std::size_t>(nparts - 1));
  RecordProperty("imbalance", std::to_string(r.imbalance));
}

TEST(CellGraphPartition, Deterministic) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.5, 2.0);
  std::vector<CoarseCell> cells = block(12, 10, 9, uniform);
  for (CoarseCell& c : cells) {
    c.work = U(rng);
    c.particles = static_cast<std::int64_t>(c.work * 20);
  }
  for (const int nparts : {3, 8}) {
    const PartitionResult a = partition_cells(cells, 3, nparts);
    const PartitionResult b = partition_cells(cells, 3, nparts);
    EXPECT_EQ(a.part, b.part);
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.imbalance, b.imbalance);
  }
}

TEST(CellGraphPartition, NonUniformWork) {
  // Half the cells 10x heavier: a spatial half (a dense impact region) and a random half.
  std::mt19937 rng(3);
  std::bernoulli_distribution coin(0.5);
  const auto slab = block(16, 16, 16, [](const Coords& c) { return c[0] < 8 ? 10.0 : 1.0; });
  const auto scattered = block(16, 16, 16, [&](const Coords&) { return coin(rng) ? 10.0 : 1.0; });
  for (const auto* cells : {&slab, &scattered})
    for (const int nparts : {2, 3, 4, 7}) {
      SCOPED_TRACE("nparts " + std::to_string(nparts));
      const PartitionResult r = partition_cells(*cells, 3, nparts);
      expect_valid_and_full(r, cells->size(), nparts);
      EXPECT_NEAR(r.imbalance, imbalance(*cells, r.part, nparts), 1e-12);
      EXPECT_LT(r.imbalance, 0.10);
      RecordProperty(std::string(cells == &slab ? "slab_" : "scattered_") + std::to_string(nparts),
                     std::to_string(r.imbalance));
    }
}

TEST(CellGraphPartition, DisconnectedGraph) {
  // Two blocks separated by a gap: contiguous parts are impossible for METIS, the partition must
  // still be valid and balanced.
  std::vector<CoarseCell> cells = block(8, 8, 8, uniform);
  for (CoarseCell c : block(8, 8, 8, uniform)) {
    c.coords[0] += 20;
    cells.push_back(c);
  }
  for (const int nparts : {2, 3, 5}) {
    SCOPED_TRACE("nparts " + std::to_string(nparts));
    const PartitionResult r = partition_cells(cells, 3, nparts);
    expect_valid_and_full(r, cells.size(), nparts);
    EXPECT_LT(r.imbalance, 0.05);
  }
}

TEST(CellGraphPartition, MorePartsThanCells) {
  const auto cells = block(5, 1, 1, uniform);
  const PartitionResult r = partition_cells(cells, 1, 8);
  EXPECT_EQ(r.method, "sfc-fallback");
  ASSERT_EQ(r.part.size(), cells.size());
  std::set<int> labels;
  for (const int p : r.part) {
    EXPECT_GE(p, 0);
    EXPECT_LT(p, 8);
    labels.insert(p);
  }
  EXPECT_EQ(labels.size(), cells.size()) << "one cell per part";
  EXPECT_NEAR(r.imbalance, 8.0 / 5.0 - 1.0, 1e-12);

  // As many cells as parts: every part gets one.
  const auto four = block(2, 2, 1, uniform);
  const PartitionResult s = partition_cells(four, 2, 4);
  expect_valid_and_full(s, four.size(), 4);
}

TEST(CellGraphPartition, SmallGraphsFillEveryPart) {
  // With at least as many cells as parts no part may stay empty, also where METIS gives up or
  // leaves parts empty (a few cells per part, some 1000x heavier) and the Morton curve is cut.
  std::mt19937 rng(1);
  int fallbacks = 0;
  for (int n = 2; n <= 30; ++n)
    for (int nparts = std::max(2, n - 2); nparts <= n; ++nparts) {
      SCOPED_TRACE("cells " + std::to_string(n) + " parts " + std::to_string(nparts));
      std::vector<CoarseCell> cells;
      for (std::int64_t x = 0; x < n; ++x)
        cells.push_back({{x, x % 3, 0},
                         rng() % 4 == 0 ? 1000.0 : 1.0,
                         static_cast<std::int64_t>(1 + rng() % 5)});
      const PartitionResult r = partition_cells(cells, 2, nparts);
      expect_valid_and_full(r, cells.size(), nparts);
      EXPECT_NEAR(r.imbalance, imbalance(cells, r.part, nparts), 1e-9);
      fallbacks += r.method == "sfc-fallback" ? 1 : 0;
    }
  RecordProperty("sfc_fallbacks", std::to_string(fallbacks));
}

TEST(CellGraphPartition, SinglePart) {
  const auto cells = block(6, 5, 4, uniform);
  const PartitionResult r = partition_cells(cells, 3, 1);
  EXPECT_EQ(r.method, "single");
  EXPECT_EQ(r.part, std::vector<int>(cells.size(), 0));
  EXPECT_EQ(r.imbalance, 0.0);
}

TEST(CellGraphPartition, ZeroCells) {
  for (const int nparts : {1, 4}) {
    const PartitionResult r = partition_cells({}, 3, nparts);
    EXPECT_TRUE(r.part.empty());
    EXPECT_EQ(r.imbalance, 0.0);
  }
}

TEST(CellGraphPartition, ExtremeInputs) {
  // Huge particle counts and work (the weights must be scaled to fit idx_t), zero and invalid
  // work, coordinates at the ends of the int64 range.
  constexpr std::int64_t big = std::numeric_limits<std::int64_t>::max();
  std::vector<CoarseCell> cells = block(10, 10, 10, [](const Coords& c) {
    return c[0] == 0 ? 0.0 : (c[0] == 1 ? -3.0 : 1e200 * (1.0 + static_cast<double>(c[1])));
  });
  for (CoarseCell& c : cells)
    c.particles = big;
  for (const int nparts : {2, 6}) {
    const PartitionResult r = partition_cells(cells, 3, nparts);
    expect_valid_and_full(r, cells.size(), nparts);
  }

  std::vector<CoarseCell> edge;
  for (std::int64_t k = 0; k < 6; ++k) {
    edge.push_back({{big - k, std::numeric_limits<std::int64_t>::min() + k, 0}, 1.0, 3});
    edge.push_back({{big - k, std::numeric_limits<std::int64_t>::min() + k + 1, 0}, 1.0, 3});
  }
  for (const int nparts : {2, 3, 20}) {
    const PartitionResult r = partition_cells(edge, 2, nparts);
    ASSERT_EQ(r.part.size(), edge.size());
    for (const int p : r.part) {
      EXPECT_GE(p, 0);
      EXPECT_LT(p, nparts);
    }
  }

  const auto idle = block(8, 8, 1, [](const Coords&) { return 0.0; });
  const PartitionResult r = partition_cells(idle, 2, 4);
  expect_valid_and_full(r, idle.size(), 4);
  EXPECT_EQ(r.imbalance, 0.0);

  std::vector<CoarseCell> twice = block(3, 3, 1, uniform);
  twice.push_back(twice.front());
  EXPECT_THROW(partition_cells(twice, 2, 2), std::invalid_argument);
  EXPECT_THROW(partition_cells(cells, 4, 2), std::invalid_argument);
  EXPECT_THROW(partition_cells(cells, 3, 0), std::invalid_argument);
}

TEST(CellGraphPartition, RelabelRecoversPermutation) {
  const auto cells = block(16, 16, 16, [](const Coords& c) { return 1.0 + c[2] % 3; });
  const int nparts = 7;
  const PartitionResult original = partition_cells(cells, 3, nparts);
  const std::vector<int> perm{3, 6, 0, 5, 1, 4, 2};
  std::vector<int> current(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    current[i] = perm[static_cast<std::size_t>(original.part[i])];

  PartitionResult fresh = original;
  relabel_to_minimise_migration(fresh, current, cells, nparts);
  EXPECT_EQ(fresh.part, current);
  EXPECT_EQ(fresh.imbalance, original.imbalance);
  EXPECT_EQ(fresh.method, original.method);
}

TEST(CellGraphPartition, RelabelIsPermutation) {
  // The work moves (a heavy region appears), the cells are repartitioned and relabelled against
  // the old owners, some unknown (-1) and some from a larger rank count (>= nparts).
  const int nparts = 5;
  const auto before = block(20, 12, 6, uniform);
  const auto after = block(20, 12, 6, [](const Coords& c) { return c[0] < 5 ? 6.0 : 1.0; });
  const PartitionResult old = partition_cells(before, 3, nparts);
  std::vector<int> current = old.part;
  for (std::size_t i = 0; i < current.size(); i += 17)
    current[i] = -1;
  for (std::size_t i = 5; i < current.size(); i += 23)
    current[i] = nparts + 2;

  const PartitionResult fresh = partition_cells(after, 3, nparts);
  PartitionResult relabelled = fresh;
  relabel_to_minimise_migration(relabelled, current, after, nparts);

  // The same sets of cells, under a bijective renaming of the labels.
  std::map<int, int> rename;
  std::set<int> images;
  for (std::size_t i = 0; i < fresh.part.size(); ++i) {
    const auto [it, inserted] = rename.emplace(fresh.part[i], relabelled.part[i]);
    EXPECT_EQ(it->second, relabelled.part[i]) << "cell " << i;
    if (inserted)
      images.insert(relabelled.part[i]);
  }
  EXPECT_EQ(rename.size(), static_cast<std::size_t>(nparts));
  EXPECT_EQ(images.size(), static_cast<std::size_t>(nparts));
  for (const int q : images) {
    EXPECT_GE(q, 0);
    EXPECT_LT(q, nparts);
  }
  EXPECT_EQ(relabelled.imbalance, fresh.imbalance);

  // Less work migrates than with the labels METIS happened to choose.
  auto kept = [&](const std::vector<int>& part) {
    double w = 0;
    for (std::size_t i = 0; i < part.size(); ++i)
      if (part[i] == current[i])
        w += after[i].work;
    return w;
  };
  EXPECT_GE(kept(relabelled.part), kept(fresh.part));

  EXPECT_THROW(relabel_to_minimise_migration(relabelled, std::vector<int>(3, 0), after, nparts),
               std::invalid_argument);
}
