#pragma once
// Partition of a coarse cell graph for the domain decomposition: the cells of a coarse grid
// over the particles, weighted by the measured work of their particles, are split into one
// part per rank with METIS (Karypis & Kumar 1998), with a Morton-curve fallback. Pure
// functions without MPI: the caller gathers the cells onto one rank and broadcasts the result.
// The graph, the weights, the METIS options and the fallbacks are described in
// docs/parallel-partition.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shard::parallel {

// A coarse cell of the domain: integer cell coordinates (the first dim are used), the measured
// work of its particles (the vertex weight) and its particle count.
struct CoarseCell {
  std::array<std::int64_t, 3> coords;
  double work;
  std::int64_t particles;
};

struct PartitionResult {
  std::vector<int> part; // per input cell, in [0, nparts)
  double imbalance = 0;  // max part work / mean part work - 1 (0 when the total work is 0)
  std::string method;    // "metis-kway", "metis-recursive", "sfc-fallback", "single"
};

// Partition the non-empty cells (each listed once, coordinates unique) into nparts parts.
// Graph: one vertex per cell, an edge between every two listed cells that touch (face, edge or
// corner), edge weight min(particles_a, particles_b) (at least 1), vertex weight the work scaled
// to integers (at least 1). Deterministic: the same input gives the same output. A work that is
// negative or not finite counts as 0. Throws std::invalid_argument if dim is not 1, 2 or 3,
// nparts < 1 or two cells share coordinates. With fewer cells than parts the result is the
// Morton-curve fallback and parts cells.size() .. nparts-1 are empty; otherwise every part is
// non-empty.
PartitionResult partition_cells(const std::vector<CoarseCell>& cells, int dim, int nparts);

// Relabel the parts of `fresh` so that as much work as possible stays where it is now:
// current[i] is the rank that owns cell i now (-1, or any value outside [0, nparts), when
// unknown). Matches fresh parts to current ranks greedily by the largest overlap of work (ties by
// the number of cells in common), so the relabelling is a permutation of [0, nparts). Throws
// std::invalid_argument if the sizes of fresh.part, current and cells differ or a label of fresh
// lies outside [0, nparts).
void relabel_to_minimise_migration(PartitionResult& fresh, const std::vector<int>& current,
                                   const std::vector<CoarseCell>& cells, int nparts);

} // namespace shard::parallel
