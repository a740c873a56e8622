// SPDX-License-Identifier: Apache-2.0
// The allowed range of a scalar parameter, inclusive or exclusive at each end.
#pragma once
#include <limits>
#include <string>

namespace shatter {

// `v` with 6 significant digits, as printf's %g writes it: "1e+308", not 309 digits.
std::string formatNumber(double v);

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;
  static constexpr Range positive() {
    return {0.0, std::numeric_limits<double>::infinity(), true, false};
  }
  static constexpr Range nonNegative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static constexpr Range any() { return {}; }
  constexpr bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  std::string str() const;  // "(0, 1]", "> 0", "any value"
};

}  // namespace shatter
