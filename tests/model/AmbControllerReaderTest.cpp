// The controller of <controlled_magnetic_bearing> (controller=, numerator=,
// denominator=) and the stuck sensor (<failure mode="sensor_stuck">): what
// the reader fills in, what it refuses with the file and line of the
// offending attribute, and the writer's round trip of both.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rotordrop/model/ModelComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelWriter.h"

namespace rotordrop {
namespace {

// Line 4 is the bearing's controller attributes, line 5 the failure.
std::string withController(const std::string& controller, const std::string& failure = "") {
  return R"(<rotordrop format="1" title="amb controllers">
  <station name="m" mass="10" polar_inertia="0.02" shaft_radius="20 mm"/>
  <controlled_magnetic_bearing name="amb" station="m" current_stiffness="200" position_stiffness="1e6"
      bias_current="4" coil_time_constant="5 ms" )" + controller + R"(/>
  )" + failure + R"(
</rotordrop>)";
}

void expectError(const std::string& xml, int line, const std::string& attribute,
                 const std::string& words) {
  try {
    readModelString(xml, "controllers.xml");
    FAIL() << "expected an error for " << xml;
  } catch (const ModelError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("controllers.xml:" + std::to_string(line)), std::string::npos) << what;
    EXPECT_NE(what.find("'" + attribute + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

const char* const kPidf =
    R"(controller="transfer_function" numerator="40000 5.01e7 5e8" denominator="1 5000 0")";

TEST(AmbControllerReader, DefaultIsThePidOfItsGains) {
  const ModelDescription model = readModelString(withController(R"(proportional_gain="1e4")"), "c.xml");
  const auto& amb = model.controlled_magnetic_bearings.at(0);
  EXPECT_EQ(amb.controller, AmbController::Pid);
  EXPECT_EQ(amb.proportional_gain_A_m, 1e4);
  EXPECT_TRUE(amb.numerator.empty());
  EXPECT_TRUE(amb.denominator.empty());
}

TEST(AmbControllerReader, ReadsATransferFunctionsCoefficientsHighestPowerFirst) {
  const ModelDescription model = readModelString(withController(kPidf), "c.xml");
  const auto& amb = model.controlled_magnetic_bearings.at(0);
  EXPECT_EQ(amb.controller, AmbController::TransferFunction);
  EXPECT_EQ(amb.numerator, (std::vector<double>{40000, 5.01e7, 5e8}));
  EXPECT_EQ(amb.denominator, (std::vector<double>{1, 5000, 0}));
  // No PID gains with a transfer function.
  EXPECT_EQ(amb.proportional_gain_A_m, 0.0);
  EXPECT_EQ(amb.integral_gain_A_m_s, 0.0);
  EXPECT_EQ(amb.derivative_gain_A_s_m, 0.0);
}

TEST(AmbControllerReader, RefusesTheOtherControllersAttributes) {
  expectError(withController(std::string(kPidf) + R"( proportional_gain="1e4")"), 4,
              "proportional_gain", "only with controller=\"pid\"");
  expectError(withController(std::string(kPidf) + R"( derivative_gain="6")"), 4, "derivative_gain",
              "only with controller=\"pid\"");
  expectError(withController(R"(proportional_gain="1e4" numerator="1")"), 4, "numerator",
              "only with controller=\"transfer_function\"");
  expectError(withController(R"(integral_gain="1e5")"), 3, "proportional_gain",
              "required with controller=\"pid\"");
  expectError(withController(R"(controller="transfer_function" numerator="1 2")"), 3, "denominator",
              "required with controller=\"transfer_function\"");
}

TEST(AmbControllerReader, RefusesATransferFunctionThatIsNotProperOrHasNoEquilibrium) {
  auto tf = [](const std::string& numerator, const std::string& denominator) {
    return withController(R"(controller="transfer_function" numerator=")" + numerator +
                          R"(" denominator=")" + denominator + R"(")");
  };
  expectError(tf("1 2 3", "1 4"), 4, "numerator", "proper C(s) (m <= n)");
  expectError(tf("1 2", "0 1 4"), 4, "denominator", "a_n != 0");
  expectError(tf("1", "1 1 1 1 1 1 1 1 1 1"), 4, "denominator", "order 9");
  expectError(tf("0 0", "1 4"), 4, "numerator", "all zeros");
  expectError(tf("1 0", "1 4 0"), 4, "numerator", "common factor s");
  expectError(tf("1 2 A", "1 4 5"), 4, "numerator", "'A'");
  expectError(tf("1 2 mm", "1 4 5"), 4, "numerator", "'mm'");
}

TEST(AmbControllerReader, ReadsAStuckSensorAndRefusesTheSensorFaultsParameters) {
  const ModelDescription model = readModelString(
      withController(R"(proportional_gain="1e4")",
                     R"(<failure time="0.05" elements="amb" mode="sensor_stuck" axis="y"/>)"),
      "c.xml");
  ASSERT_EQ(model.failures.size(), 1u);
  EXPECT_EQ(model.failures[0].mode, FailureMode::SensorStuck);
  EXPECT_TRUE(model.failures[0].actsOnAxis(1));
  EXPECT_FALSE(model.failures[0].actsOnAxis(0));
  expectError(withController(R"(proportional_gain="1e4")",
                             R"(<failure time="0.05" elements="amb" mode="sensor_stuck" sensor_gain="1"/>)"),
              5, "sensor_gain", "only with mode=\"sensor\"");
}

TEST(AmbControllerReader, WriterRoundTripsTheTransferFunctionAndTheStuckSensor) {
  const std::string xml = withController(
      R"(controller="transfer_function" numerator="0.1 3.3e4 1e-300" denominator="2.5e-7 1.25 7e3")",
      R"(<failure time="0.05" elements="amb" mode="sensor_stuck" axis="x"/>)");
  const ModelDescription model = readModelString(xml, "c.xml");
  const std::string written = modelXml(model);
  EXPECT_EQ(written.find("proportional_gain"), std::string::npos) << written;
  EXPECT_EQ(written.find("integral_gain"), std::string::npos) << written;
  const ModelDescription again = readModelString(written, "written.xml");
  EXPECT_EQ(modelDifference(model, again), "");
  EXPECT_EQ(again.controlled_magnetic_bearings[0].numerator, model.controlled_magnetic_bearings[0].numerator);

  const ModelDescription pid = readModelString(withController(R"(proportional_gain="1e4" integral_gain="1e5")"), "c.xml");
  const std::string pid_written = modelXml(pid);
  EXPECT_EQ(pid_written.find("numerator"), std::string::npos) << pid_written;
  EXPECT_EQ(modelDifference(pid, readModelString(pid_written, "written.xml")), "");
}

}  // namespace
}  // namespace rotordrop
