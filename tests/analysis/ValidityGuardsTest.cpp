// Each validity guard on a synthetic history built to trip it (and on one
// built not to): the limits and the quantities are set by construction.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/DropMetrics.h"

namespace rotordrop {
namespace {
using namespace rotordrop::testing;

std::vector<std::string> codes(const DropMetrics& metrics) {
  std::vector<std::string> out;
  for (const auto& w : metrics.warnings) out.push_back(w.code);
  return out;
}

bool has(const DropMetrics& metrics, const std::string& code, const std::string& element = "") {
  return std::any_of(metrics.warnings.begin(), metrics.warnings.end(), [&](const auto& w) {
    return w.code == code && (element.empty() || w.element == element);
  });
}

Trajectory quietTrajectory(const ModelDescription& model) {
  return makeTrajectory(model, 1e-3, 0.3, [](int, TrajectorySample&) {});
}

TEST(ValidityGuards, AQuietRunHasNone) {
  const auto model = syntheticModel();
  EXPECT_TRUE(computeDropMetrics(model, quietTrajectory(model)).warnings.empty());
}

TEST(ValidityGuards, PenetrationBeyondATenthOfTheClearance) {
  const auto model = syntheticModel();
  auto trajectory = [&](double penetration_m) {
    return makeTrajectory(model, 1e-3, 0.3, [=](int i, TrajectorySample& s) {
      if (i >= 150 && i <= 152) {
        s.contacts[0].penetration_m = penetration_m;
        s.contacts[0].normal_force_N = 5e8 * penetration_m;
      }
    });
  };
  const auto over = computeDropMetrics(model, trajectory(0.11 * kAuxClearance_m));
  EXPECT_TRUE(has(over, "penetration_beyond_limit", "aux1")) << ::testing::PrintToString(codes(over));
  const auto under = computeDropMetrics(model, trajectory(0.09 * kAuxClearance_m));
  EXPECT_FALSE(has(under, "penetration_beyond_limit"));
}

TEST(ValidityGuards, RaceAndStationOutOfTheirRange) {
  const auto model = syntheticModel();
  const auto metrics = computeDropMetrics(
      model, makeTrajectory(model, 1e-3, 0.3, [](int i, TrajectorySample& s) {
        if (i == 200) {
          s.races[0].x_m = 1.2 * kAuxClearance_m;     // beyond one clearance
          s.stations[0].x_m = 2.1 * kAuxClearance_m;  // beyond two
          s.races[1].x_m = 0.9 * kAuxClearance_m;     // inside
          s.stations[2].x_m = 1.9 * kAuxClearance_m;  // inside
        }
      }));
  EXPECT_TRUE(has(metrics, "race_beyond_support_range", "race1"));
  EXPECT_FALSE(has(metrics, "race_beyond_support_range", "race3"));
  EXPECT_TRUE(has(metrics, "station_beyond_range", "M1"));
  EXPECT_FALSE(has(metrics, "station_beyond_range", "M3"));
  for (const auto& w : metrics.warnings)
    if (w.element == "race1") EXPECT_DOUBLE_EQ(w.time_s, 0.2);
}

TEST(ValidityGuards, TwoShaftChainsMeetingAtAStation) {
  auto model = syntheticModel();
  ShaftCouplingDescription left, right;
  left.name = "left";
  left.stations = {"M1", "M2"};
  right.name = "right";
  right.stations = {"M2", "M3"};
  model.shaft_couplings = {left, right};
  const auto metrics = computeDropMetrics(model, quietTrajectory(model));
  EXPECT_TRUE(has(metrics, "shaft_chains_meet", "M2"));
  model.shaft_couplings = {left};
  EXPECT_FALSE(has(computeDropMetrics(model, quietTrajectory(model)), "shaft_chains_meet"));
}

TEST(ValidityGuards, AFailureAfterTheEndMeansNoDrop) {
  auto model = syntheticModel();
  model.failures[0].time_s = 0.5;  // the run ends at 0.3 s
  const auto metrics = computeDropMetrics(model, quietTrajectory(model));
  EXPECT_TRUE(has(metrics, "failure_after_end", "amb1 amb3"));
  EXPECT_TRUE(std::isnan(metrics.drop_time_s));
  ASSERT_EQ(metrics.windows.size(), 1u);
  EXPECT_EQ(metrics.windows[0].label, "whole run");
}

TEST(ValidityGuards, ImpactsBetweenSamplesNeedAnEngineHistory) {
  // An engine history with a 20 us impact and a 1 ms output interval.
  auto model = syntheticModel();
  model.simulation.output_interval_s = 1e-3;
  auto trajectory = quietTrajectory(model);
  trajectory.step_history.recorded = true;
  trajectory.step_history.contacts.resize(3);
  trajectory.step_history.stations.resize(3);
  trajectory.step_history.races.resize(2);
  ContactEpisode impact;
  impact.onset_s = 0.15;
  impact.release_s = 0.15002;
  impact.peak_normal_force_N = 1e3;
  impact.peak_normal_force_time_s = 0.15001;
  trajectory.step_history.contacts[0].episodes.push_back(impact);
  const auto metrics = computeDropMetrics(model, trajectory);
  EXPECT_TRUE(has(metrics, "impacts_between_samples", "aux1"));
  EXPECT_EQ(metrics.contacts[0].impact_count, 1);  // counted all the same
  model.simulation.output_interval_s = 1e-5;
  EXPECT_FALSE(has(computeDropMetrics(model, trajectory), "impacts_between_samples"));
}

TEST(ValidityGuards, EnergyResidualBeyondTwoPercentOfTheEnergyExchanged) {
  auto model = syntheticModel();
  auto trajectory = quietTrajectory(model);
  trajectory.step_history.recorded = true;
  trajectory.step_history.contacts.resize(3);
  trajectory.step_history.stations.resize(3);
  trajectory.step_history.races.resize(2);
  auto& energy = trajectory.step_history.energy;
  energy.available = true;
  energy.initial_kinetic_J = 1000;
  energy.absolute_power_integral_J = 100;
  energy.applied_work_J = -100;
  energy.final_kinetic_J = 900 + 2.5;  // 2.5 % of the exchange unexplained
  EXPECT_TRUE(has(computeDropMetrics(model, trajectory), "energy_balance_residual"));
  energy.final_kinetic_J = 900 + 1.5;
  EXPECT_FALSE(has(computeDropMetrics(model, trajectory), "energy_balance_residual"));
}

}  // namespace
}  // namespace rotordrop
