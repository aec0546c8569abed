// Synthetic orbits whose class is known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/WhirlClassifier.h"

namespace rotordrop {
namespace {
using testing::kPi;
constexpr double kClearance_m = 200e-6;
constexpr double kSpin_rad_s = 2303.8;  // 22000 rpm
constexpr double kDt_s = 1e-4;
constexpr double kGravityX = 9.81, kGravityY = 0.0;

// A circle slightly beyond the clearance (so the shaft presses on the ring),
// traced at whirl_Hz (negative: clockwise) for duration_s.
std::vector<RelativeOrbitSample> circle(double whirl_Hz, double spin_rad_s,
                                        double duration_s) {
  std::vector<RelativeOrbitSample> orbit;
  for (int i = 0; i * kDt_s <= duration_s + 1e-12; ++i) {
    const double t = i * kDt_s;
    const double psi = 2 * kPi * whirl_Hz * t;
    orbit.push_back({t, 1.01 * kClearance_m * std::cos(psi),
                     1.01 * kClearance_m * std::sin(psi), 80e3, spin_rad_s});
  }
  return orbit;
}

TEST(WhirlClassifier, CircleTracedAgainstTheSpinIsBackwardWhirl) {
  const auto result =
      classifyContactMotion(circle(-50, kSpin_rad_s, 0.1), kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::BackwardWhirl) << describe(result.motion);
  EXPECT_NEAR(result.net_revolutions, -5.0, 1e-6);
  EXPECT_NEAR(result.whirl_frequency_Hz, -50.0, 1e-6);
  EXPECT_NEAR(result.spin_frequency_Hz, kSpin_rad_s / (2 * kPi), 1e-9);
  EXPECT_DOUBLE_EQ(result.contact_fraction, 1.0);
  EXPECT_NEAR(result.max_radius_over_clearance, 1.01, 1e-12);
}

TEST(WhirlClassifier, CircleTracedWithTheSpinIsForwardWhirl) {
  const auto result =
      classifyContactMotion(circle(120, kSpin_rad_s, 0.1), kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::ForwardWhirl) << describe(result.motion);
  EXPECT_NEAR(result.whirl_frequency_Hz, 120.0, 1e-6);
}

TEST(WhirlClassifier, DirectionIsRelativeToTheSpinNotToTheAxes) {
  // Clockwise orbit of a shaft spinning clockwise: forward whirl.
  const auto result =
      classifyContactMotion(circle(-50, -kSpin_rad_s, 0.1), kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::ForwardWhirl) << describe(result.motion);
  EXPECT_NEAR(result.net_revolutions, 5.0, 1e-6);
}

TEST(WhirlClassifier, LessThanOneTurnIsNotAWhirl) {
  // 0.8 turn in 0.1 s at 8 Hz against the spin, pressed on the ring all along:
  // not enough to call a whirl, and it leaves the bottom, so not rest either.
  const auto result =
      classifyContactMotion(circle(-8, kSpin_rad_s, 0.1), kClearance_m, kGravityX, kGravityY);
  EXPECT_NEAR(result.net_revolutions, -0.8, 1e-6);
  EXPECT_EQ(result.motion, ContactMotion::Bouncing) << describe(result.motion);
}

TEST(WhirlClassifier, BounceInTheBottomHalfIsBouncing) {
  // Rebounds off the bottom (x = +c, gravity +x) at 40 Hz: in contact while
  // 0.7 + 0.35 |cos| > 1, about a third of the time; drifting sideways a little.
  std::vector<RelativeOrbitSample> orbit;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt_s;
    const double x = kClearance_m * (0.7 + 0.35 * std::abs(std::cos(2 * kPi * 20 * t)));
    const double y = 0.2 * kClearance_m * std::sin(2 * kPi * 7 * t);
    const double penetration = std::hypot(x, y) - kClearance_m;
    orbit.push_back({t, x, y, penetration > 0 ? 5e8 * penetration : 0.0, kSpin_rad_s});
  }
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::Bouncing) << describe(result.motion);
  EXPECT_GT(result.contact_fraction, 0.1);
  EXPECT_LT(result.contact_fraction, 0.5);
  EXPECT_LT(std::abs(result.net_revolutions), 0.2);
  EXPECT_LT(result.max_contact_angle_from_bottom_rad, kPi / 2);
}

TEST(WhirlClassifier, BouncingAcrossTheCentreAddsNoSpuriousTurns) {
  // Hits bottom and top alternately, passing near the centre; an angle
  // tracker that unwrapped through the centre would count half turns.
  std::vector<RelativeOrbitSample> orbit;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt_s;
    const double x = 1.02 * kClearance_m * std::sin(2 * kPi * 30 * t);
    const double y = 0.05 * kClearance_m;
    orbit.push_back({t, x, y, std::abs(x) > kClearance_m ? 1e4 : 0.0, kSpin_rad_s});
  }
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_LT(std::abs(result.net_revolutions), 0.1);
  EXPECT_EQ(result.motion, ContactMotion::Bouncing) << describe(result.motion);
}

TEST(WhirlClassifier, PermanentContactAtTheBottomIsRest) {
  // Sitting on the bottom, rocking +-5 degrees, carrying its weight.
  std::vector<RelativeOrbitSample> orbit;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt_s;
    const double psi = (5.0 * kPi / 180) * std::sin(2 * kPi * 15 * t);
    const double r = kClearance_m + 3e-7;
    orbit.push_back({t, r * std::cos(psi), r * std::sin(psi), 146.0, kSpin_rad_s});
  }
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::RestAtBottom) << describe(result.motion);
  EXPECT_NEAR(result.max_contact_angle_from_bottom_rad, 5.0 * kPi / 180, 1e-3);
}

TEST(WhirlClassifier, PermanentContactOnTheSideIsNotRest) {
  // Pressed against the ring 60 degrees from the bottom: beyond the 30 degree
  // rest threshold.
  std::vector<RelativeOrbitSample> orbit;
  const double psi = 60.0 * kPi / 180;
  for (int i = 0; i <= 1000; ++i)
    orbit.push_back({i * kDt_s, 1.001 * kClearance_m * std::cos(psi),
                     1.001 * kClearance_m * std::sin(psi), 500.0, kSpin_rad_s});
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::Bouncing) << describe(result.motion);
}

TEST(WhirlClassifier, OrbitThatNeverTouchesIsNoContactEvenIfItCircles) {
  // The unbalance orbit before the drop: a few micrometres, forward, synchronous.
  std::vector<RelativeOrbitSample> orbit;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt_s;
    const double psi = 2 * kPi * 30 * t;
    orbit.push_back({t, 150e-6 * std::cos(psi), 150e-6 * std::sin(psi), 0.0, kSpin_rad_s});
  }
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_EQ(result.motion, ContactMotion::NoContact) << describe(result.motion);
  EXPECT_NEAR(result.net_revolutions, 3.0, 1e-6);  // direction is still measured
  EXPECT_TRUE(std::isnan(result.max_contact_angle_from_bottom_rad));
}

TEST(WhirlClassifier, ForceBelowTheThresholdIsNotContact) {
  auto orbit = circle(-50, kSpin_rad_s, 0.1);
  for (auto& sample : orbit) sample.normal_force_N = 0.5;  // below 1 N
  EXPECT_EQ(classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY).motion,
            ContactMotion::NoContact);
  WhirlThresholds strict;
  strict.contact_force_threshold_N = 0.1;
  EXPECT_EQ(classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY, strict).motion,
            ContactMotion::BackwardWhirl);
}

TEST(WhirlClassifier, WhirlNeedsEnoughContact) {
  // Five backward turns but touching only 10 % of the time: a free orbit that
  // grazes the ring, reported as bouncing.
  auto orbit = circle(-50, kSpin_rad_s, 0.1);
  for (std::size_t i = 0; i < orbit.size(); ++i)
    if (i % 10 != 0) orbit[i].normal_force_N = 0;
  const auto result = classifyContactMotion(orbit, kClearance_m, kGravityX, kGravityY);
  EXPECT_NEAR(result.contact_fraction, 0.1, 0.01);
  EXPECT_EQ(result.motion, ContactMotion::Bouncing) << describe(result.motion);
}

TEST(WhirlClassifier, NamesAreDistinct) {
  EXPECT_EQ(describe(ContactMotion::BackwardWhirl), "backward whirl");
  EXPECT_EQ(motionKey(ContactMotion::RestAtBottom), "rest_at_bottom");
  EXPECT_EQ(classifyContactMotion({}, kClearance_m, kGravityX, kGravityY).motion,
            ContactMotion::NoContact);
}

}  // namespace
}  // namespace rotordrop
