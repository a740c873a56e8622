// SPDX-License-Identifier: Apache-2.0
// balancedSplit: contiguous ranges that cover every item once, with costs within one item of the
// mean (the FEM element loop's split among threads).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "core/balance.hpp"

using shatter::balancedSplit;

namespace {

// Each range's cost differs from the mean by no more than the largest item.
void expectBalanced(const std::vector<double>& cost, int parts) {
  const auto s = balancedSplit(cost, parts);
  ASSERT_EQ(s.size(), static_cast<std::size_t>(parts) + 1);
  EXPECT_EQ(s.front(), 0);
  EXPECT_EQ(s.back(), static_cast<std::int64_t>(cost.size()));
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  const double total = std::accumulate(cost.begin(), cost.end(), 0.0);
  const double largest = cost.empty() ? 0 : *std::max_element(cost.begin(), cost.end());
  for (int t = 0; t < parts; ++t) {
    const double part = std::accumulate(cost.begin() + s[t], cost.begin() + s[t + 1], 0.0);
    EXPECT_LE(std::abs(part - total / parts), largest * (1 + 1e-12)) << "range " << t;
  }
}

}  // namespace

TEST(BalancedSplit, EqualCostsSplitByCount) {
  EXPECT_EQ(balancedSplit(std::vector<double>(10, 1.0), 2), (std::vector<std::int64_t>{0, 5, 10}));
  EXPECT_EQ(balancedSplit(std::vector<double>(9, 1.0), 3), (std::vector<std::int64_t>{0, 3, 6, 9}));
  EXPECT_EQ(balancedSplit(std::vector<double>(4, 1.0), 1), (std::vector<std::int64_t>{0, 4}));
}

TEST(BalancedSplit, ACostlyEndMovesTheBoundaryToIt) {
  // The first 100 items cost 3 each and the last 900 cost 1 (a plastic zone at the impact end):
  // a split by count would give the first thread 300 + 400 = 700 of the 1200.
  std::vector<double> cost(1000, 1.0);
  std::fill(cost.begin(), cost.begin() + 100, 3.0);
  const auto s = balancedSplit(cost, 2);
  EXPECT_EQ(s[1], 400);  // 300 + 300 = 600, half of the total
  expectBalanced(cost, 2);
}

TEST(BalancedSplit, EveryRangeWithinOneItemOfTheMean) {
  std::vector<double> cost(777);
  for (std::size_t i = 0; i < cost.size(); ++i) cost[i] = 1 + (i * 2654435761u % 97) / 10.0;
  for (const int parts : {1, 2, 3, 8, 64}) expectBalanced(cost, parts);
}

TEST(BalancedSplit, MorePartsThanItemsNoItemsAndNoCost) {
  const auto s = balancedSplit({2.0, 1.0}, 4);
  EXPECT_EQ(s.front(), 0);
  EXPECT_EQ(s.back(), 2);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  EXPECT_EQ(balancedSplit({}, 2), (std::vector<std::int64_t>{0, 0, 0}));
  EXPECT_EQ(balancedSplit({0.0, 0.0, 0.0, 0.0}, 2), (std::vector<std::int64_t>{0, 2, 4}));
}
