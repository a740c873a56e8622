// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <string>

#include "core/units.hpp"

using namespace shatter;

namespace {

// Column of the UnitError thrown by parseQuantity(text), or -1 when none is thrown.
int errorColumn(const std::string& text) {
  try {
    parseQuantity(text);
  } catch (const UnitError& e) {
    return e.column;
  }
  return -1;
}

// Message of the UnitError thrown by parseQuantity(text), or "" when none is thrown.
std::string errorMessage(const std::string& text) {
  try {
    parseQuantity(text);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Units, Velocity) {
  const Quantity q = parseQuantity("91.5 m/s");
  EXPECT_DOUBLE_EQ(q.value, 91.5);
  EXPECT_EQ(q.dim, dim::velocity);
}

TEST(Units, Millimetre) {
  const Quantity q = parseQuantity("12.7 mm");
  EXPECT_DOUBLE_EQ(q.value, 0.0127);
  EXPECT_EQ(q.dim, dim::length);
}

TEST(Units, DensityFromTonnePerCubicMillimetre) {
  const Quantity q = parseQuantity("2.56e-9 tonne/mm^3");
  EXPECT_NEAR(q.value, 2560.0, 2560.0 * 1e-12);
  EXPECT_EQ(q.dim, dim::density);
}

TEST(Units, Gigapascal) {
  const Quantity q = parseQuantity("59.3 GPa");
  EXPECT_DOUBLE_EQ(q.value, 5.93e10);
  EXPECT_EQ(q.dim, dim::pressure);
}

TEST(Units, ParenthesisedDenominator) {
  const Quantity q = parseQuantity("500 J/(kg K)");
  EXPECT_DOUBLE_EQ(q.value, 500.0);
  EXPECT_EQ(q.dim, dim::specific_heat);
  EXPECT_EQ(parseQuantity("500 J / (kg*K)").dim, dim::specific_heat);
  EXPECT_EQ(parseQuantity("500 J/kg/K").dim, dim::specific_heat);
}

TEST(Units, LeadingDivision) {
  const Quantity q = parseQuantity("1e3/s");
  EXPECT_DOUBLE_EQ(q.value, 1000.0);
  EXPECT_EQ(q.dim, dim::rate);
}

TEST(Units, KsiMatchesMegapascal) {
  const double ksi = parseAs("1 ksi", dim::pressure);
  const double mpa = parseAs("6.8946 MPa", dim::pressure);
  EXPECT_NEAR(mpa, ksi, 1e-4 * ksi);
  EXPECT_DOUBLE_EQ(parseAs("1 psi", dim::pressure), 6894.757293168);
}

TEST(Units, BareNumbers) {
  Quantity q = parseQuantity("0.28");
  EXPECT_DOUBLE_EQ(q.value, 0.28);
  EXPECT_EQ(q.dim, dim::none);
  q = parseQuantity("  -3  ");
  EXPECT_DOUBLE_EQ(q.value, -3.0);
  EXPECT_EQ(q.dim, dim::none);
  EXPECT_DOUBLE_EQ(parseAs("4.8", dim::pressure), 4.8);
}

TEST(Units, OtherForms) {
  EXPECT_DOUBLE_EQ(parseQuantity("300 K").value, 300.0);
  EXPECT_EQ(parseQuantity("112.5 J/m^2").dim, dim::energy_per_area);
  EXPECT_DOUBLE_EQ(parseQuantity("5 \u00b5m").value, 5e-6);
  EXPECT_DOUBLE_EQ(parseQuantity("5 \u03bcs").value, 5e-6);
  EXPECT_DOUBLE_EQ(parseQuantity("2 h").value, 7200.0);
  EXPECT_DOUBLE_EQ(parseQuantity("1 N.m").value, 1.0);
  EXPECT_EQ(parseQuantity("1 N.m").dim, dim::energy);
  EXPECT_EQ(parseQuantity("9.81 m s^-2").dim, dim::acceleration);
  EXPECT_DOUBLE_EQ(parseQuantity("1 Mbar").value, 1e11);
}

TEST(Units, DimensionNames) {
  EXPECT_EQ(dim::pressure.str(), "kg m^-1 s^-2");
  EXPECT_EQ(dim::none.str(), "dimensionless");
  EXPECT_EQ(dimensionName(dim::velocity), "velocity");
  EXPECT_EQ(dimensionName(Dimension{1, 0, -3, 0}), "kg s^-3");
}

TEST(Units, WrongDimension) {
  try {
    parseAs("91.5 m/s", dim::pressure);
    FAIL() << "expected UnitError";
  } catch (const UnitError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("pressure"), std::string::npos) << message;
    EXPECT_NE(message.find("velocity"), std::string::npos) << message;
    EXPECT_NE(message.find("'m/s'"), std::string::npos) << message;
    EXPECT_EQ(e.column, 5);
  }
}

TEST(Units, UnknownUnit) {
  try {
    parseQuantity("3 furlongs");
    FAIL() << "expected UnitError";
  } catch (const UnitError& e) {
    EXPECT_EQ(e.column, 2);
    EXPECT_NE(std::string(e.what()).find("unknown unit 'furlongs'"), std::string::npos);
  }
}

TEST(Units, MalformedInput) {
  EXPECT_THROW(parseQuantity("abc"), UnitError);
  EXPECT_EQ(errorColumn("abc"), 0);
  EXPECT_THROW(parseQuantity(""), UnitError);
  EXPECT_THROW(parseQuantity("   "), UnitError);
  EXPECT_THROW(parseQuantity("5 m/"), UnitError);
  EXPECT_EQ(errorColumn("5 m/"), 4);
  EXPECT_EQ(errorColumn("5 m )"), 4);
  EXPECT_EQ(errorColumn("5 (m"), 2);
  EXPECT_EQ(errorColumn("5 m^"), 3);
  EXPECT_EQ(errorColumn("5 m 3"), 4);
  EXPECT_EQ(errorColumn("5 * m"), 2);
}

TEST(Units, NestingDepthIsLimited) {
  auto nested = [](int depth) {
    return "1 " + std::string(depth, '(') + "m" + std::string(depth, ')');
  };
  EXPECT_DOUBLE_EQ(parseAs(nested(64), dim::length), 1.0);
  EXPECT_NE(errorMessage(nested(65)).find("nested deeper than 64"), std::string::npos);
  EXPECT_EQ(errorColumn(nested(65)), 2 + 64);  // the 65th '('
  // Far deeper than the stack allows for a recursive parser: a clear error, not a crash.
  EXPECT_NE(errorMessage(nested(50000)).find("nested deeper than 64"), std::string::npos);
}

TEST(Units, EveryValueIsFinite) {
  for (const char* text : {"1e400", "-1e400 Pa", "1e400 m", "1e300 km^100", "1 m/((km^50)^7)",
                           "1e-300 nm^10", "1e-400 m", "2 (nm^50)^7"})
    EXPECT_NE(errorMessage(text).find("out of"), std::string::npos) << text;
  for (const char* text : {"inf", "nan", "-inf m", ".inf", "infinity"})
    EXPECT_NE(errorMessage(text).find("expected a number"), std::string::npos) << text;
  EXPECT_DOUBLE_EQ(parseQuantity("1e300").value, 1e300);
  EXPECT_DOUBLE_EQ(parseQuantity("0 (nm^10)").value, 0.0);
}

TEST(Units, DimensionExponentsAreBounded) {
  EXPECT_EQ(parseQuantity("1 ((m^10)^10)^10").dim.length, 1000);
  EXPECT_NE(errorMessage("1 (((m^10)^10)^10)^2").find("exponent out of range"), std::string::npos);
  EXPECT_NE(errorMessage("1 ((((m^100)^100)^100)^100)^100").find("exponent out of range"),
            std::string::npos);
}
