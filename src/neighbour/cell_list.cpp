#include "shard/neighbour/cell_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shard::neighbour {

namespace {

template <int D> struct Grid {
  std::array<double, D> lo{};
  std::array<std::int64_t, D> n{};
  double size = 1.0;
  std::array<std::int64_t, D> coords(const double* xi) const {
    std::array<std::int64_t, D> c{};
    for (int d = 0; d < D; ++d)
      c[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>((xi[d] - lo[d]) / size), 0,
                                      n[d] - 1);
    return c;
  }
  std::int64_t index(const std::array<std::int64_t, D>& c) const {
    std::int64_t k = 0;
    for (int d = D - 1; d >= 0; --d) k = k * n[d] + c[d];
    return k;
  }
  std::int64_t count() const {
    std::int64_t k = 1;
    for (int d = 0; d < D; ++d) k *= n[d];
    return k;
  }
};

// Visit every cell in the box [c - range, c + range] clipped to the grid.
template <int D, class F>
void for_cells(const Grid<D>& g, const std::array<std::int64_t, D>& c, std::int64_t range, F&& f) {
  std::array<std::int64_t, D> lo{}, hi{};
  for (int d = 0; d < D; ++d) {
    lo[d] = std::max<std::int64_t>(0, c[d] - range);
    hi[d] = std::min<std::int64_t>(g.n[d] - 1, c[d] + range);
  }
  if constexpr (D == 1) {
    for (std::int64_t a = lo[0]; a <= hi[0]; ++a) f(std::array<std::int64_t, 1>{a});
  } else if constexpr (D == 2) {
    for (std::int64_t b = lo[1]; b <= hi[1]; ++b)
      for (std::int64_t a = lo[0]; a <= hi[0]; ++a) f(std::array<std::int64_t, 2>{a, b});
  } else {
    for (std::int64_t e = lo[2]; e <= hi[2]; ++e)
      for (std::int64_t b = lo[1]; b <= hi[1]; ++b)
        for (std::int64_t a = lo[0]; a <= hi[0]; ++a) f(std::array<std::int64_t, 3>{a, b, e});
  }
}

template <int D> double dist2(const double* a, const double* b) {
  double s = 0.0;
  for (int d = 0; d < D; ++d) {
    const double t = a[d] - b[d];
    s += t * t;
  }
  return s;
}

} // namespace

template <int D>
void CellList::build(const double* x, const double* h, std::size_t n, std::size_t first,
                     std::size_t last, double kappa) {
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::length_error("CellList: more particles on one rank than 32-bit indices hold");
  first_ = first;
  last_ = last;
  offset_.assign(last - first + 1, 0);
  list_.clear();
  scattered_.clear();
  if (n == 0 || last <= first) return;

  // Cell size: kappa times the median smoothing length.
  std::vector<double> hs(h, h + n);
  std::nth_element(hs.begin(), hs.begin() + static_cast<std::ptrdiff_t>(n / 2), hs.end());
  double size = kappa * hs[n / 2];
  Grid<D> g;
  std::array<double, D> hi{};
  for (int d = 0; d < D; ++d) {
    g.lo[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      g.lo[d] = std::min(g.lo[d], x[i * D + d]);
      hi[d] = std::max(hi[d], x[i * D + d]);
    }
  // Keep the grid no larger than a few cells per particle (sparse, spread-out sets).
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < D; ++d) cells *= std::floor((hi[d] - g.lo[d]) / size) + 1.0;
    if (cells <= max_cells) break;
    size *= 1.5;
  }
  g.size = size;
  for (int d = 0; d < D; ++d)
    g.n[d] = static_cast<std::int64_t>(std::floor((hi[d] - g.lo[d]) / size)) + 1;

  // Counting sort of particles into cells.
  const std::int64_t ncell = g.count();
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(ncell) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = g.index(g.coords(x + i * D));
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::int64_t c = 0; c < ncell; ++c)
    cell_start_[static_cast<std::size_t>(c) + 1] += cell_start_[static_cast<std::size_t>(c)];
  cell_members_.resize(n);
  {
    std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_members_[fill[static_cast<std::size_t>(cell_of_[i])]++] = static_cast<std::int32_t>(i);
  }

  auto range_of = [&](double hi_) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(kappa * hi_ / size)));
  };

  // Wide particles scatter themselves to partners that would not search far enough.
  for (std::size_t j = 0; j < n; ++j) {
    if (kappa * h[j] <= size) continue;
    const auto cj = g.coords(x + j * D);
    const double rj2 = kappa * kappa * h[j] * h[j];
    for_cells<D>(g, cj, range_of(h[j]), [&](const std::array<std::int64_t, D>& c) {
      const auto k = static_cast<std::size_t>(g.index(c));
      for (std::size_t m = cell_start_[k]; m < cell_start_[k + 1]; ++m) {
        const auto i = static_cast<std::size_t>(cell_members_[m]);
        if (i < first || i >= last || i == j) continue;
        if (dist2<D>(x + i * D, x + j * D) >= rj2) continue;
        const auto ci = g.coords(x + i * D);
        const std::int64_t ri = range_of(h[i]);
        bool seen = true;
        for (int d = 0; d < D; ++d) seen = seen && std::abs(ci[d] - cj[d]) <= ri;
        if (!seen) scattered_.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
      }
    });
  }
  std::sort(scattered_.begin(), scattered_.end());

  // Gather: each particle searches the cells its own support needs.
  std::size_t extra = 0;
  for (std::size_t i = first; i < last; ++i) {
    const auto ci = g.coords(x + i * D);
    const double hi_ = h[i];
    for_cells<D>(g, ci, range_of(hi_), [&](const std::array<std::int64_t, D>& c) {
      const auto k = static_cast<std::size_t>(g.index(c));
      for (std::size_t m = cell_start_[k]; m < cell_start_[k + 1]; ++m) {
        const std::int32_t j = cell_members_[m];
        if (static_cast<std::size_t>(j) == i) continue;
        const double hmax = std::max(hi_, h[j]);
        if (dist2<D>(x + i * D, x + static_cast<std::size_t>(j) * D) < kappa * kappa * hmax * hmax)
          list_.push_back(j);
      }
    });
    while (extra < scattered_.size() && static_cast<std::size_t>(scattered_[extra].first) == i)
      list_.push_back(scattered_[extra++].second);
    offset_[i - first + 1] = list_.size();
  }
}

template void CellList::build<1>(const double*, const double*, std::size_t, std::size_t,
                                 std::size_t, double);
template void CellList::build<2>(const double*, const double*, std::size_t, std::size_t,
                                 std::size_t, double);
template void CellList::build<3>(const double*, const double*, std::size_t, std::size_t,
                                 std::size_t, double);

} // namespace shard::neighbour
