// The step history's largest radius is std::hypot's value at the first step
// end that reaches it, bit for bit, even though the recorder skips hypot
// where a sum of squares shows the radius cannot be a new maximum: on orbits
// whose radii differ from the maximum so far by a few ulps (where the
// squares' rounding and hypot's could disagree), the recorded maximum and
// its time must be those of hypot over every step end. (A shortcut whose
// margin leans the wrong way, or that compares a square with a radius,
// skips these new maxima and fails here.)
// (The recorder's other tests are in tests/analysis/StepHistoryTest.cpp.)

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "rotordrop/trajectory/StepHistoryRecorder.h"

namespace rotordrop {
namespace {

TEST(StepHistoryRadius, TheMaximumIsHypotsAtTheFirstStepEndThatReachesIt) {
  std::mt19937_64 random(20);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::uniform_int_distribution<int> ulps(-4, 4);
  StepHistoryRecorder recorder(1, 0, 0);
  TrajectorySample s;
  s.stations.resize(1);
  s.stations[0] = {2.5e-4, 0, 0};
  recorder.restart(s, 0, 0);
  double expected = std::hypot(s.stations[0].x_m, s.stations[0].y_m), expected_time = 0;
  auto hold = [&s](double) { return s; };
  const int steps = 20000;
  for (int k = 1; k <= steps; ++k) {
    // A radius within a few ulps of the largest so far, at any angle; every
    // 500th step a clearly smaller one, which the shortcut does skip.
    double radius = expected;
    for (int u = ulps(random); u != 0; u += u > 0 ? -1 : 1)
      radius = std::nextafter(radius, u > 0 ? 1.0 : 0.0);
    if (k % 500 == 0) radius *= 0.5;
    const double a = angle(random);
    s.time_s = 1e-6 * k;
    s.stations[0].x_m = radius * std::cos(a);
    s.stations[0].y_m = radius * std::sin(a);
    const double r = std::hypot(s.stations[0].x_m, s.stations[0].y_m);
    if (r > expected) {
      expected = r;
      expected_time = s.time_s;
    }
    recorder.step(s, 0, 0, hold);
  }
  const StepHistory history = recorder.finish();
  ASSERT_EQ(history.stations.size(), 1u);
  EXPECT_EQ(history.stations[0].max_radius_m, expected);
  EXPECT_EQ(history.stations[0].max_radius_time_s, expected_time);
  EXPECT_GT(expected_time, 0);  // the maximum moved during the run
}

}  // namespace
}  // namespace rotordrop
