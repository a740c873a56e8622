// SPDX-License-Identifier: Apache-2.0
#include "core/range.hpp"

#include <cmath>
#include <sstream>

namespace shatter {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Range::str() const {
  std::ostringstream s;
  const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
  if (hasLo && hasHi)
    s << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
  else if (hasLo)
    s << (loOpen ? "> " : ">= ") << lo;
  else if (hasHi)
    s << (hiOpen ? "< " : "<= ") << hi;
  else
    s << "any value";
  return s.str();
}

}  // namespace shatter
