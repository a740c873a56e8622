// SPDX-License-Identifier: Apache-2.0
// Contiguous ranges of work items with equal cost, for a loop whose items cost unequal time.
#pragma once
#include <cstdint>
#include <vector>

namespace shatter {

// Splits items 0 .. cost.size() into `parts` contiguous ranges: range t is [s[t], s[t+1]), with
// s[0] = 0 and s[parts] = cost.size(). Range t starts at the first item before which the costs
// sum to at least t / parts of the total, so that each range's cost differs from the mean by no
// more than its largest item. Costs are non-negative; if they are all zero, the split is by count.
inline std::vector<std::int64_t> balancedSplit(const std::vector<double>& cost, int parts) {
  const auto n = static_cast<std::int64_t>(cost.size());
  double total = 0;
  for (const double c : cost) total += c;
  const bool byCount = !(total > 0);
  if (byCount) total = static_cast<double>(n);
  std::vector<std::int64_t> s(static_cast<std::size_t>(parts) + 1, n);
  s[0] = 0;
  double sum = 0;
  int t = 1;
  for (std::int64_t i = 0; i < n && t < parts; ++i) {
    while (t < parts && sum >= total * t / parts) s[t++] = i;
    sum += byCount ? 1.0 : cost[i];
  }
  return s;
}

}  // namespace shatter
