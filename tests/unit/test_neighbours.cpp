// SPDX-License-Identifier: Apache-2.0
// The cell-list search against brute force: random points with varying search radii, some of
// them far from the rest (a sparse grid), in 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "core/error.hpp"
#include "sph/neighbours.hpp"

using namespace shatter;

namespace {

template <int Dim>
void compareWithBruteForce(std::size_t n, std::size_t nQuery, double r0, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<Dim>> x(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) x[i][d] = u(rng) * 0.02;
    radius[i] = r0 * (0.5 + u(rng));
  }
  for (std::size_t i = 0; i < n / 50; ++i) x[i] *= 20.0;  // fragments far away
  sph::CellList<Dim> cells;
  sph::NeighbourList list;
  cells.build(x, radius, nQuery, list);
  ASSERT_EQ(list.offset.size(), nQuery + 1);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < nQuery; ++i) {
    std::set<std::uint32_t> expected, found;
    for (std::size_t j = 0; j < n; ++j) {
      const double reach = radius[i] + radius[j];
      if (j != i && (x[i] - x[j]).squaredNorm() < reach * reach)
        expected.insert(static_cast<std::uint32_t>(j));
    }
    for (std::size_t k = list.offset[i]; k < list.offset[i + 1]; ++k) found.insert(list.index[k]);
    ASSERT_EQ(found.size(), list.count(i)) << "duplicate neighbour of " << i;
    ASSERT_EQ(found, expected) << "particle " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, 10 * nQuery);  // a real test: about 20-40 neighbours each
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) {
  compareWithBruteForce<2>(3000, 2500, 5e-4, 1);
}
TEST(CellList, MatchesBruteForce3D) {
  compareWithBruteForce<3>(20000, 3000, 8e-4, 2);
}

// Points 10^20 m apart give a grid far too fine to index: it is enlarged before its cell counts
// become integers, and the pair that is close is still found. A cell size of zero or a position
// that is not finite stops the search with an InstabilityError instead of looping for ever.
TEST(CellList, FarApartPointsAndNonFiniteInputs) {
  std::vector<Vec<3>> x = {Vec<3>(0, 0, 0), Vec<3>(1e-4, 0, 0), Vec<3>(1e20, -1e20, 1e20)};
  std::vector<double> radius(3, 1e-4);
  sph::CellList<3> cells;
  sph::NeighbourList list;
  cells.build(x, radius, 3, list);
  ASSERT_EQ(list.count(0), 1u);
  EXPECT_EQ(list.index[list.offset[0]], 1u);
  EXPECT_EQ(list.count(2), 0u);
  EXPECT_THROW(cells.build(x, std::vector<double>(3, 0.0), 3, list), InstabilityError);
  x[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cells.build(x, radius, 3, list), InstabilityError);
}
