// Unit suffixes convert to SI; a unit of the wrong kind is rejected by name.

#include <gtest/gtest.h>

#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

double si(const std::string& text, QuantityKind kind) { return parseQuantity(text, kind).value_si; }

std::string problem(const std::string& text, QuantityKind kind) {
  try {
    parseQuantity(text, kind);
  } catch (const QuantityError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(Quantity, RunningSpeedInRpm) {
  // 22000 rev/min * 2 pi rad/rev / 60 s/min
  EXPECT_NEAR(si("22000 rpm", QuantityKind::AngularSpeed), 2303.834612632515, 1e-9);
  EXPECT_NEAR(si("22000rpm", QuantityKind::AngularSpeed), 2303.834612632515, 1e-9);
  EXPECT_NEAR(si("1 Hz", QuantityKind::AngularSpeed), 6.283185307179586, 1e-12);
  EXPECT_DOUBLE_EQ(si("100 rad/s", QuantityKind::AngularSpeed), 100.0);
  EXPECT_DOUBLE_EQ(si("100", QuantityKind::AngularSpeed), 100.0);
}

TEST(Quantity, Lengths) {
  EXPECT_DOUBLE_EQ(si("0.25 mm", QuantityKind::Length), 0.25e-3);
  EXPECT_DOUBLE_EQ(si("0.25mm", QuantityKind::Length), 0.25e-3);
  EXPECT_DOUBLE_EQ(si("250 um", QuantityKind::Length), 250e-6);
  EXPECT_DOUBLE_EQ(si("250 \u00b5m", QuantityKind::Length), 250e-6);
  EXPECT_DOUBLE_EQ(si("250\u03bcm", QuantityKind::Length), 250e-6);
  EXPECT_DOUBLE_EQ(si(" 2 m ", QuantityKind::Length), 2.0);
  EXPECT_DOUBLE_EQ(si("+1e-3", QuantityKind::Length), 1e-3);
  EXPECT_DOUBLE_EQ(si("-5 mm", QuantityKind::Length), -5e-3);
}

TEST(Quantity, TimesMassesAndForces) {
  EXPECT_DOUBLE_EQ(si("100 ms", QuantityKind::Time), 0.1);
  EXPECT_DOUBLE_EQ(si("10 us", QuantityKind::Time), 1e-5);
  EXPECT_DOUBLE_EQ(si("0.3 s", QuantityKind::Time), 0.3);
  EXPECT_DOUBLE_EQ(si("500 g", QuantityKind::Mass), 0.5);
  EXPECT_DOUBLE_EQ(si("14.9 kg", QuantityKind::Mass), 14.9);
  EXPECT_DOUBLE_EQ(si("1e7 N/m", QuantityKind::Stiffness), 1e7);
  EXPECT_DOUBLE_EQ(si("1e7N/m", QuantityKind::Stiffness), 1e7);
  EXPECT_DOUBLE_EQ(si("2 N/mm", QuantityKind::Stiffness), 2e3);
  EXPECT_DOUBLE_EQ(si("3 N/um", QuantityKind::Stiffness), 3e6);
  EXPECT_DOUBLE_EQ(si("200 N*s/m", QuantityKind::Damping), 200.0);
  EXPECT_DOUBLE_EQ(si("200 N.s/m", QuantityKind::Damping), 200.0);
  EXPECT_DOUBLE_EQ(si("200 Ns/m", QuantityKind::Damping), 200.0);
  EXPECT_DOUBLE_EQ(si("1e6 N*m/rad", QuantityKind::TorsionalStiffness), 1e6);
  EXPECT_DOUBLE_EQ(si("15.56 N*m*s/rad", QuantityKind::TorsionalDamping), 15.56);
  EXPECT_DOUBLE_EQ(si("9.81 m/s^2", QuantityKind::Acceleration), 9.81);
  EXPECT_DOUBLE_EQ(si("0.083 kg*m^2", QuantityKind::PolarInertia), 0.083);
  EXPECT_DOUBLE_EQ(si("10 mm/s", QuantityKind::Velocity), 0.01);
  EXPECT_DOUBLE_EQ(si("0.5 s/m", QuantityKind::InverseVelocity), 0.5);
}

TEST(Quantity, WrongKindOfUnitNamesTheAllowedUnits) {
  EXPECT_EQ(problem("22000 rpm", QuantityKind::Length),
            "is '22000 rpm': 'rpm' is a unit of an angular speed; expected a length in one of m, "
            "mm, um, \u00b5m, \u03bcm");
  EXPECT_TRUE(contains(problem("5 mm", QuantityKind::Mass), "expected a mass in one of kg, g"));
  EXPECT_TRUE(contains(problem("3 kg", QuantityKind::Dimensionless),
                       "expected a plain number without a unit"));
  EXPECT_TRUE(contains(problem("5e8 N/m", QuantityKind::ContactStiffness), "no unit suffix"));
}

TEST(Quantity, UnknownUnitAndNonNumbersAreRejected) {
  EXPECT_EQ(problem("3 furlongs", QuantityKind::Length),
            "is '3 furlongs': unknown unit 'furlongs'; expected a length in one of m, mm, um, "
            "\u00b5m, \u03bcm");
  EXPECT_TRUE(contains(problem("heavy", QuantityKind::Mass), "which is not a number"));
  EXPECT_TRUE(contains(problem("", QuantityKind::Mass), "is empty"));
  EXPECT_TRUE(contains(problem("inf", QuantityKind::Mass), "expected a finite number"));
  EXPECT_TRUE(contains(problem("nan", QuantityKind::Mass), "expected a finite number"));
  EXPECT_TRUE(contains(problem("0x10", QuantityKind::Mass), "unknown unit 'x10'"));
}

TEST(Quantity, AsWrittenAppendsTheSiUnitToBareNumbers) {
  EXPECT_EQ(parseQuantity("-3", QuantityKind::Mass).as_written, "-3 kg");
  EXPECT_EQ(parseQuantity("22000 rpm", QuantityKind::AngularSpeed).as_written, "22000 rpm");
  EXPECT_EQ(parseQuantity("0.5", QuantityKind::Dimensionless).as_written, "0.5");
}

}  // namespace
}  // namespace rotordrop
