#include "shard/parallel/cell_graph_partition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace shard::parallel {

namespace {

using Coords = std::array<std::int64_t, 3>;

// METIS sums vertex and edge weights while it coarsens the graph: the totals handed to it are
// kept below kWeightBudget, a 32nd of the largest idx_t, so no partial sum can overflow.
constexpr double kWeightBudget = static_cast<double>(std::numeric_limits<idx_t>::max()) / 32.0;
// A METIS result whose work imbalance is at most this is taken without trying the alternatives.
constexpr double kAcceptImbalance = 0.05;
// Fixed seed of METIS' randomised matching and initial partitioning: reproducible partitions.
constexpr idx_t kMetisSeed = 20240611;

double effective_work(const CoarseCell& c) {
  return std::isfinite(c.work) && c.work > 0 ? c.work : 0.0;
}

struct CoordsHash {
  std::size_t operator()(const Coords& c) const {
    std::size_t h = 0;
    for (const std::int64_t v : c)
      h = h * 0x9e3779b97f4a7c15ULL + std::hash<std::int64_t>{}(v);
    return h;
  }
};

Coords used_coords(const CoarseCell& c, int dim) {
  Coords k{0, 0, 0};
  for (int d = 0; d < dim; ++d)
    k[static_cast<std::size_t>(d)] = c.coords[static_cast<std::size_t>(d)];
  return k;
}

// Map from the used coordinates to the cell index; throws on duplicates.
std::unordered_map<Coords, std::size_t, CoordsHash>
index_cells(const std::vector<CoarseCell>& cells, int dim) {
  std::unordered_map<Coords, std::size_t, CoordsHash> index;
  index.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!index.emplace(used_coords(cells[i], dim), i).second)
      throw std::invalid_argument("partition_cells: two cells share the same coordinates");
  return index;
}

// The work of every cell divided by the largest, so that sums cannot overflow.
std::vector<double> normalised_work(const std::vector<CoarseCell>& cells) {
  double wmax = 0;
  for (const CoarseCell& c : cells)
    wmax = std::max(wmax, effective_work(c));
  std::vector<double> w(cells.size(), 0.0);
  if (wmax > 0)
    for (std::size_t i = 0; i < cells.size(); ++i)
      w[i] = effective_work(cells[i]) / wmax;
  return w;
}

// Integer balancing weights: the work scaled so that the total is about kWeightBudget, at least
// 1 per cell; all 1 when no cell has work.
std::vector<std::int64_t> vertex_weights(const std::vector<CoarseCell>& cells) {
  const std::vector<double> w = normalised_work(cells);
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  std::vector<std::int64_t> vw(cells.size(), 1);
  if (total > 0)
    for (std::size_t i = 0; i < cells.size(); ++i)
      vw[i] = std::max<std::int64_t>(1, std::llround(w[i] / total * kWeightBudget));
  return vw;
}

// The cell graph in METIS' compressed sparse row form, zero-based.
struct CellGraph {
  std::vector<idx_t> xadj, adjncy, adjwgt, vwgt;
};

// Build the graph; nullopt when it is too large for idx_t. Every vertex weight is at most
// kWeightBudget and the graph has at most kWeightBudget / 2 vertices and directed edges, so the
// vertex and edge weight totals stay below 2 kWeightBudget.
std::optional<CellGraph>
build_graph(const std::vector<CoarseCell>& cells, int dim,
            const std::unordered_map<Coords, std::size_t, CoordsHash>& index,
            const std::vector<std::int64_t>& vw) {
  const std::size_t n = cells.size();
  const auto size_limit = static_cast<std::size_t>(kWeightBudget / 2);
  if (n > size_limit)
    return std::nullopt;

  // The 3^dim - 1 offsets to the cells touching a face, an edge or a corner.
  std::vector<Coords> offsets;
  const std::int64_t hi1 = dim >= 2 ? 1 : 0, hi2 = dim >= 3 ? 1 : 0;
  for (std::int64_t dz = -hi2; dz <= hi2; ++dz)
    for (std::int64_t dy = -hi1; dy <= hi1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0 || dz != 0)
          offsets.push_back({dx, dy, dz});

  auto raw_edge_weight = [&](std::size_t a, std::size_t b) {
    return std::max<std::int64_t>(1, std::min(cells[a].particles, cells[b].particles));
  };

  std::vector<std::size_t> xadj(n + 1, 0), adjncy;
  adjncy.reserve(n * offsets.size());
  double raw_edge_total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Coords c = used_coords(cells[i], dim);
    for (const Coords& o : offsets) {
      Coords nb = c;
      bool inside = true;
      for (std::size_t d = 0; d < 3; ++d) {
        if ((o[d] > 0 && nb[d] == std::numeric_limits<std::int64_t>::max()) ||
            (o[d] < 0 && nb[d] == std::numeric_limits<std::int64_t>::min())) {
          inside = false;
          break;
        }
        nb[d] += o[d];
      }
      if (!inside)
        continue;
      const auto it = index.find(nb);
      if (it == index.end())
        continue;
      adjncy.push_back(it->second);
      raw_edge_total += static_cast<double>(raw_edge_weight(i, it->second));
    }
    xadj[i + 1] = adjncy.size();
  }
  if (adjncy.size() > size_limit)
    return std::nullopt;

  CellGraph g;
  g.xadj.assign(xadj.begin(), xadj.end());
  g.adjncy.assign(adjncy.begin(), adjncy.end());
  g.vwgt.assign(vw.begin(), vw.end());
  // Edge weights: min(particles) per pair, scaled down (by the same factor in both directions of
  // an edge, so they stay symmetric) when their total would exceed the budget.
  const double edge_scale = raw_edge_total > kWeightBudget ? kWeightBudget / raw_edge_total : 1.0;
  g.adjwgt.resize(adjncy.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = xadj[i]; k < xadj[i + 1]; ++k) {
      const double w = static_cast<double>(raw_edge_weight(i, adjncy[k])) * edge_scale;
      g.adjwgt[k] = static_cast<idx_t>(std::max<long long>(1, std::llround(w)));
    }
  return g;
}

// True when the graph is connected (breadth-first search from vertex 0).
bool is_connected(const CellGraph& g) {
  const std::size_t n = g.vwgt.size();
  std::vector<bool> seen(n, false);
  std::vector<std::size_t> queue{0};
  seen[0] = true;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    for (auto k = static_cast<std::size_t>(g.xadj[v]); k < static_cast<std::size_t>(g.xadj[v + 1]);
         ++k) {
      const auto u = static_cast<std::size_t>(g.adjncy[k]);
      if (!seen[u]) {
        seen[u] = true;
        queue.push_back(u);
      }
    }
  }
  return queue.size() == n;
}

double work_imbalance(const std::vector<CoarseCell>& cells, const std::vector<int>& part,
                      int nparts) {
  const std::vector<double> w = normalised_work(cells);
  std::vector<double> load(static_cast<std::size_t>(nparts), 0.0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    load[static_cast<std::size_t>(part[i])] += w[i];
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  if (total <= 0)
    return 0.0;
  return *std::max_element(load.begin(), load.end()) / (total / nparts) - 1.0;
}

enum class Scheme { KwayContig, Kway, Recursive };

// One METIS run; nullopt when METIS fails or leaves a part empty.
std::optional<std::vector<int>> run_metis(CellGraph& g, int nparts, Scheme scheme) {
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = kMetisSeed;
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_CONTIG] = scheme == Scheme::KwayContig ? 1 : 0;
  idx_t nvtxs = static_cast<idx_t>(g.vwgt.size());
  idx_t ncon = 1;
  idx_t np = static_cast<idx_t>(nparts);
  idx_t edgecut = 0;
  std::vector<idx_t> where(g.vwgt.size(), -1);
  const int status =
      scheme == Scheme::Recursive
          ? METIS_PartGraphRecursive(&nvtxs, &ncon, g.xadj.data(), g.adjncy.data(), g.vwgt.data(),
                                     nullptr, g.adjwgt.data(), &np, nullptr, nullptr, options,
                                     &edgecut, where.data())
          : METIS_PartGraphKway(&nvtxs, &ncon, g.xadj.data(), g.adjncy.data(), g.vwgt.data(),
                                nullptr, g.adjwgt.data(), &np, nullptr, nullptr, options, &edgecut,
                                where.data());
  if (status != METIS_OK)
    return std::nullopt;
  std::vector<int> part(where.size());
  std::vector<bool> used(static_cast<std::size_t>(nparts), false);
  for (std::size_t i = 0; i < where.size(); ++i) {
    if (where[i] < 0 || where[i] >= np)
      return std::nullopt;
    part[i] = static_cast<int>(where[i]);
    used[static_cast<std::size_t>(part[i])] = true;
  }
  if (std::find(used.begin(), used.end(), false) != used.end())
    return std::nullopt;
  return part;
}

// True when a precedes b along the Morton (Z-order) curve, dimension dim-1 the most significant
// at every bit level as in neighbour::morton_key. Compares the coordinates directly (the
// dimension whose differing bit is highest decides), so any 64-bit range works.
bool morton_less(const std::array<std::uint64_t, 3>& a, const std::array<std::uint64_t, 3>& b,
                 int dim) {
  auto msb_less = [](std::uint64_t x, std::uint64_t y) { return x < y && x < (x ^ y); };
  std::size_t top = static_cast<std::size_t>(dim - 1);
  for (int d = dim - 2; d >= 0; --d) {
    const auto k = static_cast<std::size_t>(d);
    if (msb_less(a[top] ^ b[top], a[k] ^ b[k]))
      top = k;
  }
  return a[top] < b[top];
}

// Order the cells along the Morton curve of their coordinates and cut the curve into nparts
// contiguous chunks of nearly equal weight, each with at least one cell. With fewer cells than
// parts, the k-th cell along the curve forms part k and the remaining parts are empty.
std::vector<int> sfc_partition(const std::vector<CoarseCell>& cells, int dim, int nparts,
                               const std::vector<std::int64_t>& weight) {
  const std::size_t n = cells.size();
  std::array<std::int64_t, 3> lo{0, 0, 0};
  for (std::size_t d = 0; d < static_cast<std::size_t>(dim); ++d) {
    lo[d] = cells[0].coords[d];
    for (const CoarseCell& c : cells)
      lo[d] = std::min(lo[d], c.coords[d]);
  }
  std::vector<std::array<std::uint64_t, 3>> u(n, {0, 0, 0});
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < static_cast<std::size_t>(dim); ++d)
      u[i][d] = static_cast<std::uint64_t>(cells[i].coords[d]) - static_cast<std::uint64_t>(lo[d]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return morton_less(u[a], u[b], dim); });

  std::vector<int> part(n, 0);
  const auto np = static_cast<std::size_t>(nparts);
  if (n <= np) {
    for (std::size_t k = 0; k < n; ++k)
      part[order[k]] = static_cast<int>(k);
    return part;
  }
  // prefix[k]: weight of the first k cells along the curve.
  std::vector<std::int64_t> prefix(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k)
    prefix[k + 1] = prefix[k] + weight[order[k]];
  const double total = static_cast<double>(prefix[n]);
  std::size_t begin = 0;
  for (std::size_t p = 0; p < np; ++p) {
    std::size_t end = n;
    if (p + 1 < np) {
      // The cut closest to the ideal cumulative weight, leaving at least one cell in this part
      // and one for each part after it.
      const double target = total * static_cast<double>(p + 1) / static_cast<double>(np);
      const auto it = std::lower_bound(prefix.begin(), prefix.end(), target,
                                       [](std::int64_t s, double t) { return s < t; });
      end = static_cast<std::size_t>(it - prefix.begin());
      if (end > 0 &&
          target - static_cast<double>(prefix[end - 1]) < static_cast<double>(prefix[end]) - target)
        --end;
      end = std::clamp(end, begin + 1, n - (np - 1 - p));
    }
    for (std::size_t k = begin; k < end; ++k)
      part[order[k]] = static_cast<int>(p);
    begin = end;
  }
  return part;
}

} // namespace

PartitionResult partition_cells(const std::vector<CoarseCell>& cells, int dim, int nparts) {
  if (dim < 1 || dim > 3)
    throw std::invalid_argument("partition_cells: dim must be 1, 2 or 3");
  if (nparts < 1)
    throw std::invalid_argument("partition_cells: nparts must be at least 1");

  const auto index = index_cells(cells, dim);
  PartitionResult result;
  if (nparts == 1) {
    result.part.assign(cells.size(), 0);
    result.method = "single";
    return result;
  }
  if (cells.empty()) {
    result.method = "sfc-fallback";
    return result;
  }

  const std::vector<std::int64_t> vw = vertex_weights(cells);
  if (cells.size() >= static_cast<std::size_t>(nparts))
    if (std::optional<CellGraph> graph = build_graph(cells, dim, index, vw)) {
      // k-way with contiguous parts first (only on a connected graph: METIS refuses the
      // constraint otherwise), then k-way without it, then recursive bisection; the first result
      // within kAcceptImbalance is taken, otherwise the best balanced one.
      std::vector<Scheme> schemes{Scheme::Kway, Scheme::Recursive};
      if (is_connected(*graph))
        schemes.insert(schemes.begin(), Scheme::KwayContig);
      std::optional<PartitionResult> best;
      for (const Scheme scheme : schemes) {
        std::optional<std::vector<int>> part = run_metis(*graph, nparts, scheme);
        if (!part)
          continue;
        const double imbalance = work_imbalance(cells, *part, nparts);
        if (!best || imbalance < best->imbalance)
          best = PartitionResult{std::move(*part), imbalance,
                                 scheme == Scheme::Recursive ? "metis-recursive" : "metis-kway"};
        if (best->imbalance <= kAcceptImbalance)
          break;
      }
      if (best)
        return *best;
    }

  result.part = sfc_partition(cells, dim, nparts, vw);
  result.imbalance = work_imbalance(cells, result.part, nparts);
  result.method = "sfc-fallback";
  return result;
}

void relabel_to_minimise_migration(PartitionResult& fresh, const std::vector<int>& current,
                                   const std::vector<CoarseCell>& cells, int nparts) {
  if (fresh.part.size() != cells.size() || current.size() != cells.size())
    throw std::invalid_argument("relabel_to_minimise_migration: sizes of part, current and "
                                "cells differ");
  for (const int p : fresh.part)
    if (p < 0 || p >= nparts)
      throw std::invalid_argument("relabel_to_minimise_migration: label outside [0, nparts)");

  // The non-zero entries of the nparts x nparts overlap matrix (fresh part, current owner):
  // work and number of cells in common.
  struct Overlap {
    int fresh, owner;
    double work;
    std::size_t cells;
  };
  std::vector<Overlap> entries;
  entries.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (current[i] >= 0 && current[i] < nparts)
      entries.push_back({fresh.part[i], current[i], effective_work(cells[i]), 1});
  std::sort(entries.begin(), entries.end(), [](const Overlap& a, const Overlap& b) {
    return a.fresh != b.fresh ? a.fresh < b.fresh : a.owner < b.owner;
  });
  std::vector<Overlap> matrix;
  for (const Overlap& e : entries) {
    if (!matrix.empty() && matrix.back().fresh == e.fresh && matrix.back().owner == e.owner) {
      matrix.back().work += e.work;
      matrix.back().cells += e.cells;
    } else {
      matrix.push_back(e);
    }
  }
  std::sort(matrix.begin(), matrix.end(), [](const Overlap& a, const Overlap& b) {
    if (a.work != b.work)
      return a.work > b.work;
    if (a.cells != b.cells)
      return a.cells > b.cells;
    return a.fresh != b.fresh ? a.fresh < b.fresh : a.owner < b.owner;
  });

  // Greedy matching by largest overlap; the fresh parts left over keep their own label when it
  // is free and take the smallest free labels otherwise.
  const auto np = static_cast<std::size_t>(nparts);
  std::vector<int> label(np, -1);
  std::vector<bool> taken(np, false);
  for (const Overlap& m : matrix) {
    const auto p = static_cast<std::size_t>(m.fresh), q = static_cast<std::size_t>(m.owner);
    if (label[p] < 0 && !taken[q]) {
      label[p] = m.owner;
      taken[q] = true;
    }
  }
  for (std::size_t p = 0; p < np; ++p)
    if (label[p] < 0 && !taken[p]) {
      label[p] = static_cast<int>(p);
      taken[p] = true;
    }
  std::size_t next_free = 0;
  for (std::size_t p = 0; p < np; ++p)
    if (label[p] < 0) {
      while (taken[next_free])
        ++next_free;
      label[p] = static_cast<int>(next_free);
      taken[next_free] = true;
    }

  for (int& p : fresh.part)
    p = label[static_cast<std::size_t>(p)];
}

} // namespace shard::parallel
