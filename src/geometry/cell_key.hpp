// SPDX-License-Identifier: Apache-2.0
// Cells of a uniform grid as sortable keys, for the contact searches (FEM node to surface, the
// particle-surface stage): a point's cell, and the cell's key with 21 bits per axis, offset to
// unsigned and clamped (a point that far out is not in contact with anything near the others).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/types.hpp"

namespace shatter {

inline std::uint64_t cellKey(long ix, long iy, long iz = 0) {
  auto c = [](long i) {
    return static_cast<std::uint64_t>(std::clamp(i, -(1L << 20), (1L << 20) - 1) + (1L << 20));
  };
  return c(ix) << 42 | c(iy) << 21 | c(iz);
}

// The cell of a point, of side `cell`.
template <int Dim>
std::array<long, 3> cellOf(const Vec<Dim>& p, double cell) {
  std::array<long, 3> c{0, 0, 0};
  for (int d = 0; d < Dim; ++d) c[d] = std::lround(std::floor(p[d] / cell));
  return c;
}

}  // namespace shatter
