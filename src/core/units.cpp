// SPDX-License-Identifier: Apache-2.0
#include "core/units.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace shatter {

Dimension Dimension::operator*(const Dimension& o) const {
  return {mass + o.mass, length + o.length, time + o.time, temperature + o.temperature};
}

Dimension Dimension::operator/(const Dimension& o) const {
  return {mass - o.mass, length - o.length, time - o.time, temperature - o.temperature};
}

Dimension Dimension::pow(int k) const {
  return {mass * k, length * k, time * k, temperature * k};
}

std::string Dimension::str() const {
  std::string out;
  auto add = [&out](const char* symbol, int exponent) {
    if (exponent == 0) return;
    if (!out.empty()) out += ' ';
    out += symbol;
    if (exponent != 1) out += '^' + std::to_string(exponent);
  };
  add("kg", mass);
  add("m", length);
  add("s", time);
  add("K", temperature);
  return out.empty() ? "dimensionless" : out;
}

namespace {

constexpr Dimension kForce{1, 1, -2, 0};
constexpr Dimension kPower{1, 2, -3, 0};

struct NamedDimension {
  Dimension dim;
  const char* name;
};

// Pressure and energy density share a dimension; it is reported as pressure.
// clang-format off
constexpr NamedDimension kNamedDimensions[] = {
    {dim::none, "dimensionless"}, {dim::mass, "mass"}, {dim::length, "length"},
    {dim::time, "time"}, {dim::temperature, "temperature"}, {dim::velocity, "velocity"},
    {dim::acceleration, "acceleration"}, {dim::density, "density"}, {dim::pressure, "pressure"},
    {dim::energy, "energy"}, {dim::specific_energy, "specific energy"},
    {dim::energy_per_area, "energy per area"}, {dim::rate, "rate"},
    {dim::specific_heat, "specific heat"}, {kForce, "force"}, {kPower, "power"},
};
// clang-format on

struct UnitDef {
  std::string_view name;
  double factor;  // SI value of one unit
  Dimension dim;
};

constexpr double kPsi = 6894.757293168;  // lbf/in^2 in Pa (exact by definition)

// Every accepted spelling, prefixed forms included; micro is "u", U+00B5 and U+03BC.
// clang-format off
constexpr UnitDef kUnits[] = {
    {"m", 1.0, dim::length}, {"km", 1e3, dim::length}, {"cm", 1e-2, dim::length},
    {"mm", 1e-3, dim::length}, {"um", 1e-6, dim::length}, {"\u00b5m", 1e-6, dim::length},
    {"\u03bcm", 1e-6, dim::length}, {"nm", 1e-9, dim::length},
    {"s", 1.0, dim::time}, {"ms", 1e-3, dim::time}, {"us", 1e-6, dim::time},
    {"\u00b5s", 1e-6, dim::time}, {"\u03bcs", 1e-6, dim::time}, {"ns", 1e-9, dim::time},
    {"min", 60.0, dim::time}, {"h", 3600.0, dim::time},
    {"kg", 1.0, dim::mass}, {"g", 1e-3, dim::mass}, {"mg", 1e-6, dim::mass},
    {"tonne", 1e3, dim::mass}, {"t", 1e3, dim::mass},
    {"N", 1.0, kForce}, {"kN", 1e3, kForce}, {"MN", 1e6, kForce},
    {"Pa", 1.0, dim::pressure}, {"kPa", 1e3, dim::pressure}, {"MPa", 1e6, dim::pressure},
    {"GPa", 1e9, dim::pressure}, {"TPa", 1e12, dim::pressure}, {"bar", 1e5, dim::pressure},
    {"kbar", 1e8, dim::pressure}, {"Mbar", 1e11, dim::pressure}, {"psi", kPsi, dim::pressure},
    {"ksi", 1e3 * kPsi, dim::pressure},
    {"J", 1.0, dim::energy}, {"kJ", 1e3, dim::energy}, {"MJ", 1e6, dim::energy},
    {"W", 1.0, kPower}, {"K", 1.0, dim::temperature},
    {"Hz", 1.0, dim::rate}, {"kHz", 1e3, dim::rate}, {"MHz", 1e6, dim::rate},
    {"rad", 1.0, dim::none}, {"deg", 0.017453292519943295, dim::none},
};
// clang-format on

const UnitDef* findUnit(std::string_view name) {
  for (const UnitDef& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

// Character offset of byte `pos`: UTF-8 continuation bytes are not counted.
int columnOf(std::string_view text, std::size_t pos) {
  int column = 0;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
  return column;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
// Unit names are ASCII letters plus any non-ASCII bytes (UTF-8 micro signs).
bool isUnitChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || static_cast<unsigned char>(c) >= 0x80;
}

// Parentheses nest at most this deep: the parser recurses once per level.
constexpr int kMaxDepth = 64;
// Largest magnitude of a dimension exponent (m^1000 is already far beyond any physical unit).
constexpr int kMaxExponent = 1000;

bool exponentsWithin(const Dimension& d, long limit) {
  for (const long e : {d.mass, d.length, d.time, d.temperature})
    if (e > limit || e < -limit) return false;
  return true;
}

std::string describeChar(char c) {
  if (c > ' ' && c < 0x7f) return std::string("unexpected '") + c + "'";
  return "unexpected character";
}

// Recursive-descent parser over the grammar documented in units.hpp.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  struct Result {
    Quantity quantity;
    std::string_view unit;  // unit expression as written, empty for a bare number
    std::size_t unitBegin = 0;
  };

  Result parse() {
    skipSpace();
    if (atEnd()) fail("empty quantity", 0);
    const double number = parseNumber();
    skipSpace();
    Result r;
    r.unitBegin = pos_;
    Quantity unit{1.0, dim::none};
    if (!atEnd()) {
      unit = parseExpr(0);
      std::size_t end = text_.size();
      while (end > r.unitBegin && isSpace(text_[end - 1])) --end;
      r.unit = text_.substr(r.unitBegin, end - r.unitBegin);
    }
    r.quantity = {number * unit.value, unit.dim};
    if (!std::isfinite(r.quantity.value)) fail("value out of range (overflows a double)", 0);
    if (number != 0 && !std::isnormal(r.quantity.value))
      fail("value out of range (below a double's normal range)", 0);
    return r;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;

  [[noreturn]] void fail(const std::string& message, std::size_t at) const {
    throw UnitError(message, columnOf(text_, at));
  }
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }
  bool skipSpace() {
    const std::size_t start = pos_;
    while (!atEnd() && isSpace(peek())) ++pos_;
    return pos_ != start;
  }
  std::size_t skipDigits() {
    const std::size_t start = pos_;
    while (!atEnd() && isDigit(peek())) ++pos_;
    return pos_ - start;
  }

  // [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
  double parseNumber() {
    const std::size_t start = pos_;
    const bool negative = peek() == '-';
    if (peek() == '+' || peek() == '-') ++pos_;
    const std::size_t digitsBegin = pos_;
    std::size_t mantissaDigits = skipDigits();
    if (peek() == '.') {
      ++pos_;
      mantissaDigits += skipDigits();
    }
    if (mantissaDigits == 0) fail("expected a number", start);
    if (peek() == 'e' || peek() == 'E') {
      const std::size_t mark = pos_++;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (skipDigits() == 0) pos_ = mark;  // a lone 'e' begins the unit instead
    }
    double value = 0;
    const char* first = text_.data() + digitsBegin;
    const char* last = text_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range)
      fail("number out of range (beyond a double's normal range)", start);
    if (ec != std::errc() || ptr != last) fail("malformed number", start);
    return negative ? -value : value;
  }

  // factor { (ws | '*' | '.' | '/') factor }, with an optional leading '/'.
  Quantity parseExpr(int depth) {
    Quantity acc{1.0, dim::none};
    bool first = true;
    for (;;) {
      const bool spaced = skipSpace();
      if (atEnd()) break;
      const char c = peek();
      if (c == ')') {
        if (depth == 0) fail("unmatched ')'", pos_);
        break;
      }
      bool divide = false;
      if (c == '*' || c == '.') {
        if (first) fail(std::string("expected a unit before '") + c + "'", pos_);
        ++pos_;
        skipSpace();
      } else if (c == '/') {
        divide = true;
        ++pos_;
        skipSpace();
      } else if (!first && !spaced) {
        fail(describeChar(c), pos_);
      }
      const std::size_t factorBegin = pos_;
      const Quantity f = parseFactor(depth);
      acc.value = divide ? acc.value / f.value : acc.value * f.value;
      acc.dim = divide ? acc.dim / f.dim : acc.dim * f.dim;
      checkUnit(acc, factorBegin);
      first = false;
    }
    if (first) fail("expected a unit", pos_);
    return acc;
  }

  // atom [ '^' [+-] digits ]
  Quantity parseFactor(int depth) {
    Quantity q = parseAtom(depth);
    if (peek() != '^') return q;
    const std::size_t start = pos_++;
    const std::size_t numberBegin = pos_;
    if (peek() == '+' || peek() == '-') ++pos_;
    if (skipDigits() == 0) fail("expected an integer exponent after '^'", start);
    const char* first = text_.data() + numberBegin + (text_[numberBegin] == '+' ? 1 : 0);
    int k = 0;
    const auto [ptr, ec] = std::from_chars(first, text_.data() + pos_, k);
    if (ec != std::errc() || std::abs(k) > 100) fail("exponent out of range", start);
    if (k != 0 && !exponentsWithin(q.dim, kMaxExponent / std::abs(k)))
      fail("exponent out of range", start);
    q.value = std::pow(q.value, static_cast<double>(k));
    q.dim = q.dim.pow(k);
    checkUnit(q, start);
    return q;
  }

  // A unit's factor stays a finite, non-zero double and its exponents stay small, so that no
  // later step divides by zero or overflows an int.
  void checkUnit(const Quantity& q, std::size_t at) const {
    if (!std::isfinite(q.value) || q.value == 0) fail("unit out of the range of a double", at);
    if (!exponentsWithin(q.dim, kMaxExponent)) fail("exponent out of range", at);
  }

  // unit-name | '(' expr ')'
  Quantity parseAtom(int depth) {
    if (peek() == '(') {
      const std::size_t open = pos_++;
      if (depth + 1 > kMaxDepth)
        fail("parentheses nested deeper than " + std::to_string(kMaxDepth) + " levels", open);
      const Quantity q = parseExpr(depth + 1);
      if (peek() != ')') fail("missing ')' for this '('", open);
      ++pos_;
      return q;
    }
    const std::size_t start = pos_;
    while (!atEnd() && isUnitChar(peek())) ++pos_;
    if (pos_ == start) fail(atEnd() ? "expected a unit" : describeChar(peek()), pos_);
    const std::string_view name = text_.substr(start, pos_ - start);
    const UnitDef* unit = findUnit(name);
    if (!unit) fail("unknown unit '" + std::string(name) + "'", start);
    return {unit->factor, unit->dim};
  }
};

// "a pressure (kg m^-1 s^-2)", "an energy (kg m^2 s^-2)", "a quantity of dimension kg s^-3".
std::string describe(const Dimension& d) {
  if (d == dim::none) return "a dimensionless quantity";
  const std::string name = dimensionName(d);
  const std::string s = d.str();
  if (name == s) return "a quantity of dimension " + s;
  const bool vowel = std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name + " (" + s + ")";
}

}  // namespace

std::string dimensionName(const Dimension& d) {
  for (const NamedDimension& n : kNamedDimensions)
    if (n.dim == d) return n.name;
  return d.str();
}

Quantity parseQuantity(std::string_view text) {
  return Parser(text).parse().quantity;
}

double parseAs(std::string_view text, const Dimension& expected) {
  const Parser::Result r = Parser(text).parse();
  if (r.unit.empty()) return r.quantity.value;
  if (r.quantity.dim != expected)
    throw UnitError("expected " + describe(expected) + ", got " + describe(r.quantity.dim) +
                        " from '" + std::string(r.unit) + "'",
                    columnOf(text, r.unitBegin));
  return r.quantity.value;
}

}  // namespace shatter
