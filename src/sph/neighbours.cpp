// SPDX-License-Identifier: Apache-2.0
#include "sph/neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/range.hpp"

namespace shatter::sph {

namespace {

template <int Dim>
struct Grid {
  Vec<Dim> origin;
  double cell = 1;
  std::array<std::int64_t, Dim> n{};

  std::array<std::int64_t, Dim> coords(const Vec<Dim>& p) const {
    std::array<std::int64_t, Dim> c{};
    for (int d = 0; d < Dim; ++d) {
      // Clamped as a double: a position off the grid (or NaN) has no integer cell to convert to.
      const double k = (p[d] - origin[d]) / cell;
      c[d] = k >= 0 ? static_cast<std::int64_t>(std::min(k, static_cast<double>(n[d] - 1))) : 0;
    }
    return c;
  }
  std::int64_t flat(const std::array<std::int64_t, Dim>& c) const {
    std::int64_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) k = k * n[d] + c[d];
    return k;
  }
  std::int64_t total() const {
    std::int64_t t = 1;
    for (int d = 0; d < Dim; ++d) t *= n[d];
    return t;
  }
};

// Grid covering the particles with cells of at least `cell`; enlarged so that the number of
// cells stays below 4 per particle (keeps memory O(N) when fragments fly apart).
template <int Dim>
Grid<Dim> makeGrid(const std::vector<Vec<Dim>>& x, double cell) {
  Grid<Dim> g;
  g.origin = Vec<Dim>::Zero();
  if (x.empty()) {
    g.n.fill(1);
    return g;
  }
  Vec<Dim> lo = x.front(), hi = x.front();
  bool finite = true;
  for (const auto& p : x)
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), finite = finite && p.allFinite();
  g.cell = cell;
  // A cell that is not a positive finite length, or positions that are not finite, have no
  // grid (the enlargement below would never end): the solver's checks stop such a run first.
  if (!(std::isfinite(cell) && cell > 0 && finite))
    throw InstabilityError("neighbour search: cell size " + formatNumber(cell) +
                           " m or particle positions not finite");
  const double limit = 4.0 * static_cast<double>(x.size()) + 64.0;
  for (;;) {
    // The origin sits on a multiple of the cell size, so grids of equal cell size coincide
    // (the space-filling-curve sort and the search then see the same cells). Cells are counted
    // as doubles, so that a grid too fine to index is enlarged before any integer holds it.
    std::array<double, Dim> n{};
    double cells = 1;
    for (int d = 0; d < Dim; ++d) {
      g.origin[d] = std::floor(lo[d] / g.cell) * g.cell;
      n[d] = std::floor((hi[d] - g.origin[d]) / g.cell) + 1;
      cells *= n[d];
    }
    if (cells <= limit) {
      for (int d = 0; d < Dim; ++d) g.n[d] = static_cast<std::int64_t>(n[d]);
      return g;
    }
    g.cell *= 1.5;
  }
}

std::uint64_t spreadBits(std::uint64_t v, int dim) {
  std::uint64_t out = 0;
  const int bits = 63 / dim;
  for (int b = 0; b < bits; ++b) out |= ((v >> b) & 1ULL) << (b * dim);
  return out;
}

}  // namespace

template <int Dim>
void CellList<Dim>::build(const std::vector<Vec<Dim>>& x, const std::vector<double>& radius,
                          std::size_t nQuery, NeighbourList& out) {
  const std::size_t n = x.size();
  const double rMax = *std::max_element(radius.begin(), radius.end());
  // Cells of half the largest reach 2 rMax, searched over a stencil of +-w cells (w = 2 unless
  // makeGrid had to enlarge the cells): the candidates fill 5^Dim half-cells instead of 3^Dim
  // full ones, about half the distance tests in 3D.
  const Grid<Dim> g = makeGrid(x, rMax);
  const auto w = static_cast<std::int64_t>(std::ceil(2.0 * rMax / g.cell * (1 - 1e-12)));
  const std::int64_t nCells = g.total();

  particleCell_.resize(n);
  cellStart_.assign(static_cast<std::size_t>(nCells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    particleCell_[i] = static_cast<std::uint32_t>(g.flat(g.coords(x[i])));
    ++cellStart_[particleCell_[i] + 1];
  }
  std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
  cellParticles_.resize(n);
  {
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cellParticles_[fill[particleCell_[i]]++] = i;
  }

  // Two passes over the same candidates, counting then filling: the list is written in place
  // with no per-thread copies, and each particle's neighbours keep the cell traversal order.
  out.offset.assign(nQuery + 1, 0);
  auto visit = [&](std::size_t i, auto&& onNeighbour) {
    const auto c = g.coords(x[i]);
    std::array<std::int64_t, Dim> lo, hi, k;
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::max<std::int64_t>(c[d] - w, 0);
      hi[d] = std::min<std::int64_t>(c[d] + w, g.n[d] - 1);
      k[d] = lo[d];
    }
    for (;;) {
      const auto cell = static_cast<std::size_t>(g.flat(k));
      for (std::uint32_t s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s) {
        const std::uint32_t j = cellParticles_[s];
        if (j == i) continue;
        const double reach = radius[i] + radius[j];
        if ((x[i] - x[j]).squaredNorm() < reach * reach) onNeighbour(j);
      }
      int d = 0;
      while (d < Dim && ++k[d] > hi[d]) k[d] = lo[d], ++d;
      if (d == Dim) break;
    }
  };
  const auto nq = static_cast<std::int64_t>(nQuery);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < nq; ++i) {
    std::size_t count = 0;
    visit(static_cast<std::size_t>(i), [&](std::uint32_t) { ++count; });
    out.offset[i + 1] = count;
  }
  std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
  // clear() first: a larger list is allocated without copying the old one.
  out.index.clear();
  out.index.resize(out.offset.back());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < nq; ++i) {
    std::size_t slot = out.offset[i];
    visit(static_cast<std::size_t>(i), [&](std::uint32_t j) { out.index[slot++] = j; });
  }
}

template <int Dim>
std::vector<std::uint32_t> CellList<Dim>::mortonOrder(const std::vector<Vec<Dim>>& x, std::size_t n,
                                                      double cell) {
  std::vector<Vec<Dim>> pts(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  const Grid<Dim> g = makeGrid(pts, cell);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = g.coords(pts[i]);
    std::uint64_t key = 0;
    for (int d = 0; d < Dim; ++d) key |= spreadBits(static_cast<std::uint64_t>(c[d]), Dim) << d;
    keys[i] = {key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keys[i].second;
  return order;
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace shatter::sph
