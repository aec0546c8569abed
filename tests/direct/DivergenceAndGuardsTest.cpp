// Runs that must not pass silently: a diverging integration ends with
// SimulationFailed naming the setting at fault and keeping the finite part
// of the trajectory; an inaccurate run trips the validity guards; the paper's
// case C at its own settings trips none.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

const std::string kCaseC = std::string(ROTORDROP_MODELS_DIR) + "/cases/C_journal_lost_Kb1e7_Cb1000.xml";

void expectFailureNaming(const std::function<Trajectory()>& run, const std::string& setting,
                         const std::string& element) {
  try {
    run();
    FAIL() << "the diverging run finished";
  } catch (const SimulationFailed& failure) {
    const std::string message = failure.what();
    EXPECT_NE(message.find(setting), std::string::npos) << message;
    if (!element.empty()) EXPECT_NE(message.find("'" + element + "'"), std::string::npos) << message;
    EXPECT_GT(failure.time(), 0);
    const Trajectory& partial = failure.partial();
    ASSERT_FALSE(partial.samples.empty());
    EXPECT_LE(partial.samples.back().time_s, failure.time() + 1e-12);
    for (const auto& sample : partial.samples)
      for (const auto& station : sample.stations)
        ASSERT_TRUE(std::isfinite(station.x_m) && std::isfinite(station.y_m)) << sample.time_s;
  }
}

TEST(Divergence, DirectRk4AboveItsStabilityLimitNamesTheStepAndTheElement) {
  // The journal bearing's damping, 803e3 N s/m on 14.9 kg, puts the fast
  // eigenvalue at c/m = 5.4e4 1/s: RK4 is unstable for h > 2.78 / 5.4e4 s.
  const ModelDescription model = readModelFile(
      kCaseC, {{"simulation.integrator", "rk4"}, {"simulation.step", "1e-4"}});
  expectFailureNaming([&] { return simulateDirect(model); }, "simulation.step", "jb");
}

TEST(Divergence, SimbodyFixedStepAboveTheStabilityLimitNamesTheStep) {
  const ModelDescription model = readModelFile(
      kCaseC, {{"simulation.integrator", "rk3"}, {"simulation.step", "1e-4"},
               {"simulation.end_time", "0.02"}});
  expectFailureNaming([&] { return simulateWithSimbody(model); }, "simulation.step", "");
}

bool has(const DropMetrics& metrics, const std::string& code) {
  for (const auto& w : metrics.warnings)
    if (w.code == code) return true;
  return false;
}

TEST(ValidityGuardsOnRuns, AccuracyOneHalfIsFlaggedInSimbody) {
  // The seed issue's example: accuracy 0.5 gave a 24.8 c orbit with exit 0.
  const ModelDescription model = readModelFile(kCaseC, {{"simulation.accuracy", "0.5"},
                                                        {"simulation.end_time", "0.15"}});
  const DropMetrics metrics = computeDropMetrics(model, simulateWithSimbody(model));
  EXPECT_TRUE(has(metrics, "energy_balance_residual"));
  EXPECT_TRUE(has(metrics, "penetration_beyond_limit"));
}

TEST(ValidityGuardsOnRuns, CaseCAtItsSettingsIsCleanInBothEngines) {
  const ModelDescription model = readModelFile(kCaseC);
  for (const bool direct : {true, false}) {
    SCOPED_TRACE(direct ? "direct" : "simbody");
    const Trajectory trajectory = direct ? simulateDirect(model) : simulateWithSimbody(model);
    const DropMetrics metrics = computeDropMetrics(model, trajectory);
    for (const auto& w : metrics.warnings) ADD_FAILURE() << w.code << ": " << w.message;
    // The energy balance closes to well inside its limit.
    const auto& energy = trajectory.step_history.energy;
    ASSERT_TRUE(energy.available);
    EXPECT_LT(std::abs(energy.residual_J()), 0.005 * energy.absolute_power_integral_J);
  }
}

}  // namespace
}  // namespace rotordrop
