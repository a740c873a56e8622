// SPDX-License-Identifier: Apache-2.0
// Physical quantities with units: dimensions as integer exponents and a parser that converts
// text such as "59.3 GPa" or "500 J/(kg K)" to an SI value and its dimension.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

namespace shatter {

// Physical dimension as integer exponents of mass, length, time, temperature.
struct Dimension {
  int mass = 0, length = 0, time = 0, temperature = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int k) const;
  std::string str() const;  // e.g. "kg m^-1 s^-2", "dimensionless"
};

namespace dim {
inline constexpr Dimension none{}, mass{1, 0, 0, 0}, length{0, 1, 0, 0}, time{0, 0, 1, 0},
    temperature{0, 0, 0, 1}, velocity{0, 1, -1, 0}, acceleration{0, 1, -2, 0}, density{1, -3, 0, 0},
    pressure{1, -1, -2, 0}, energy{1, 2, -2, 0}, specific_energy{0, 2, -2, 0},
    energy_per_area{1, 0, -2, 0}, rate{0, 0, -1, 0}, specific_heat{0, 2, -2, -1};
}

// Describes a dimension by its usual name where there is one ("pressure", "velocity", ...), else
// str().
std::string dimensionName(const Dimension&);

struct Quantity {
  double value = 0;
  Dimension dim;
};  // value in SI

// Thrown on a malformed quantity; `column` is the 0-based character offset in the text where the
// problem starts.
struct UnitError : std::runtime_error {
  int column;
  UnitError(const std::string& m, int c) : std::runtime_error(m), column(c) {}
};

// Parses "91.5 m/s", "12.7 mm", "2.56e-9 tonne/mm^3", "59.3 GPa", "-3", "1e3/s", "300 K",
// "112.5 J/m^2", "500 J/(kg K)", "4.8" into SI value + dimension. A bare number is dimensionless.
//
// Grammar: [ws] number [ws] [unit-expr] [ws]. The number is decimal with optional sign, fraction
// and exponent. A unit expression is a sequence of factors joined by '*', '.', whitespace
// (multiplication) or '/' (division by the next factor only); it may start with '/'. A factor is
// a unit name or a parenthesised unit expression, optionally followed by '^N' or '^-N'.
// Parentheses nest at most 64 deep and dimension exponents stay within +-1000. The number, every
// unit factor and the value are finite doubles, and a non-zero value is a normal double: "1e400",
// "1e300 km^100" and "1e-300 nm^10" are refused ("inf" and "nan" are not numbers).
Quantity parseQuantity(std::string_view text);

// Parses and checks the dimension; a bare number (no unit) is accepted for any expected dimension
// and taken as SI. Throws UnitError naming the expected and found dimensions, e.g. "expected a
// pressure (kg m^-1 s^-2), got a velocity (m s^-1) from 'm/s'".
double parseAs(std::string_view text, const Dimension& expected);

}  // namespace shatter
