// The orbit animation's data and plan (OrbitAnimation.h) on synthetic
// trajectories with known answers: a shaft kept exactly on the clearance
// circle of a moving race lies on the drawn circle in every row, the force
// arrow points from the shaft centre to the ring centre with a length in
// proportion to the force, and the frames are every k-th sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/OrbitAnimation.h"
#include "rotordrop/analysis/RunSummary.h"

namespace rotordrop {
namespace {
using namespace rotordrop::testing;

// M1 rides on the clearance circle of race1 (aux1), which itself circles
// the housing centre; the force grows linearly with time after the drop.
Trajectory shaftOnTheRing(const ModelDescription& model) {
  return makeTrajectory(model, 1e-4, 0.2, [](int i, TrajectorySample& sample) {
    const double t = i * 1e-4;
    const double race_x = 50e-6 * std::cos(2 * kPi * 20 * t), race_y = 50e-6 * std::sin(2 * kPi * 20 * t);
    const double psi = -2 * kPi * 45 * t;
    sample.races[0].x_m = race_x;
    sample.races[0].y_m = race_y;
    sample.stations[0].x_m = race_x + kAuxClearance_m * std::cos(psi);
    sample.stations[0].y_m = race_y + kAuxClearance_m * std::sin(psi);
    sample.contacts[0].penetration_m = 0;
    sample.contacts[0].normal_force_N = t > kDropTime_s ? 1e5 * (t - kDropTime_s) : 0.0;
  });
}

ResultsInfo infoOf(const ModelDescription& model, const Trajectory& trajectory) {
  // The summary the run writes, read back as the command does.
  std::stringstream json;
  writeRunSummaryJson(json, model, trajectory, computeDropMetrics(model, trajectory));
  // One file per test: ctest runs the tests of this file in parallel
  // processes, which must not read each other's half-written summary.
  const std::string path = ::testing::TempDir() + "orbit_animation_summary_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json";
  {
    std::ofstream out(path);
    out << json.str();
  }
  ResultsInfo info = readResultsInfo(path);
  std::remove(path.c_str());
  return info;
}

std::vector<std::vector<double>> rows(const std::string& text) {
  std::vector<std::vector<double>> table;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::vector<double> row;
    for (std::string cell; cells >> cell;) row.push_back(cell == "nan" || cell == "-nan" ? std::nan("") : std::stod(cell));
    table.push_back(row);
  }
  return table;
}

TEST(OrbitAnimation, ShaftOnTheRingLiesOnTheDrawnCircleAndTheArrowPointsToTheRingCentre) {
  const auto model = syntheticModel();
  const auto trajectory = shaftOnTheRing(model);
  const auto info = infoOf(model, trajectory);
  OrbitAnimationSettings settings;
  settings.contact = "aux1";
  settings.start_s = 0.1;
  settings.end_s = 0.15;
  const auto plan = planOrbitAnimation(info, trajectory, settings);
  std::stringstream data;
  writeAnimationData(data, info, trajectory, plan);
  const auto table = rows(data.str());
  ASSERT_FALSE(table.empty());
  const double clearance_um = kAuxClearance_m * 1e6;
  const double force_full_kN = plan.max_normal_force_N * 1e-3;
  EXPECT_NEAR(force_full_kN, 1e5 * 0.05 * 1e-3, 1e-9);  // the force at the window's end
  int arrows = 0;
  for (const auto& row : table) {
    ASSERT_EQ(row.size(), 9u);
    // Columns 2, 3 shaft; 4, 5 ring (page axes, um).
    EXPECT_NEAR(std::hypot(row[1] - row[3], row[2] - row[4]), clearance_um, 1e-6);
    const double force_kN = 1e5 * (row[0] - kDropTime_s) * 1e-3;
    if (row[0] > kDropTime_s + 1e-9) {
      ++arrows;
      EXPECT_NEAR(row[7], force_kN, 1e-9);
      // Towards the ring centre, 0.8 clearance at the largest force.
      const double length = 0.8 * clearance_um * force_kN / force_full_kN;
      EXPECT_NEAR(row[5], length * (row[3] - row[1]) / clearance_um, 1e-6);
      EXPECT_NEAR(row[6], length * (row[4] - row[2]) / clearance_um, 1e-6);
    } else {
      EXPECT_TRUE(std::isnan(row[5])) << "no arrow while there is no force, t = " << row[0];
    }
  }
  EXPECT_GT(arrows, 100);
  // Gravity is along +x: the page's vertical is x, the horizontal y.
  const auto& first = table.front();
  const auto& sample = trajectory.samples[plan.first_row_sample];
  EXPECT_NEAR(first[1], sample.stations[0].y_m * 1e6, 1e-6);
  EXPECT_NEAR(first[2], sample.stations[0].x_m * 1e6, 1e-6);
}

TEST(OrbitAnimation, FramesAreEveryKthSampleForTheSlowDownAndRate) {
  const auto model = syntheticModel();
  const auto trajectory = shaftOnTheRing(model);
  const auto info = infoOf(model, trajectory);
  OrbitAnimationSettings settings;  // window: 2 ms before the drop, 100 ms long
  settings.slow_down = 50;
  settings.frames_per_second = 20;  // 1 / (20 * 50) = 1 ms: every 10th sample
  const auto plan = planOrbitAnimation(info, trajectory, settings);
  EXPECT_EQ(plan.frames.stride, 10u);
  EXPECT_EQ(plan.gif_delay_cs, 5);
  EXPECT_NEAR(plan.slow_down, 50, 1e-9);
  ASSERT_EQ(plan.frames.samples.size(), 101u);  // 98 ms to 198 ms
  EXPECT_NEAR(trajectory.samples[plan.frames.samples.front()].time_s, 0.098, 1e-12);
  EXPECT_NEAR(trajectory.samples[plan.frames.samples.back()].time_s, 0.198, 1e-12);
  // The trail (5 ms = 50 samples) starts the data before the first frame.
  EXPECT_EQ(plan.frames.samples.front() - plan.first_row_sample, 50u);

  std::stringstream script;
  writeAnimationScript(script, info, trajectory, plan, "orbit_animation.dat");
  EXPECT_NE(script.str().find("n_frames = 101"), std::string::npos);
  EXPECT_NE(script.str().find("gif animate delay 5"), std::string::npos);
  EXPECT_NE(script.str().find("slowed down 50 times"), std::string::npos);
}

TEST(OrbitAnimation, OptionsThatDoNotFitTheRunAreRefusedWithTheOptionNamed) {
  const auto model = syntheticModel();
  const auto trajectory = shaftOnTheRing(model);
  const auto info = infoOf(model, trajectory);
  OrbitAnimationSettings settings;
  settings.contact = "nope";
  try {
    planOrbitAnimation(info, trajectory, settings);
    FAIL() << "an unknown contact was accepted";
  } catch (const FigureError& error) {
    EXPECT_NE(std::string(error.what()).find("aux1, journal, aux3"), std::string::npos) << error.what();
  }
  settings.contact = "";
  settings.start_s = 0.5;
  settings.end_s = 0.6;
  EXPECT_THROW(planOrbitAnimation(info, trajectory, settings), FigureError);
  settings.start_s = 0;
  settings.end_s = 0.2;
  settings.slow_down = 1000;  // 2001 frames
  try {
    planOrbitAnimation(info, trajectory, settings);
    FAIL() << "too many frames were accepted";
  } catch (const FigureError& error) {
    EXPECT_NE(std::string(error.what()).find("--slow-down"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace rotordrop
