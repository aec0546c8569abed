// Metrics on synthetic trajectories with episodes, forces and spins chosen so
// the answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/DropMetrics.h"

namespace rotordrop {
namespace {
using namespace rotordrop::testing;
constexpr double kDt_s = 1e-3;

TEST(ContactEpisodes, CountsRisingEdgesAboveTheThreshold) {
  // Three episodes: [5, 10], [3], [20, 20, 20]; 0.5 N is noise below 1 N.
  EXPECT_EQ(countContactEpisodes({0, 0, 5, 10, 0, 0.5, 3, 0, 20, 20, 20, 0}, 1.0), 3);
  // Starting in contact counts the first episode.
  EXPECT_EQ(countContactEpisodes({7, 7, 0, 7}, 1.0), 2);
  EXPECT_EQ(countContactEpisodes({0, 0.9, 0}, 1.0), 0);
  EXPECT_EQ(countContactEpisodes({}, 1.0), 0);
}

TEST(DefaultWindows, SplitBeforeDuringAndAfterTheDrop) {
  const auto windows = defaultTimeWindows(syntheticModel(), 0.3);
  ASSERT_EQ(windows.size(), 3u);
  EXPECT_EQ(windows[0].label, "before drop");
  EXPECT_DOUBLE_EQ(windows[0].end_s, 0.1);
  EXPECT_DOUBLE_EQ(windows[1].start_s, 0.1);
  EXPECT_DOUBLE_EQ(windows[1].end_s, 0.2);
  EXPECT_DOUBLE_EQ(windows[2].start_s, 0.2);
  EXPECT_DOUBLE_EQ(windows[2].end_s, 0.3);
  // Short run: the drop window is cut at the end and nothing follows it.
  EXPECT_EQ(defaultTimeWindows(syntheticModel(), 0.15).size(), 2u);
  auto no_failure = syntheticModel();
  no_failure.failures.clear();
  const auto whole = defaultTimeWindows(no_failure, 0.3);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].label, "whole run");
}

// aux1 carries a force history with three known episodes after the drop:
// samples 110..114 at 10 kN rising to a peak of 80 kN at sample 112,
// 150..159 at 20 kN, 250..251 at 5 kN. Friction: F_t = -100 N against a slip
// of +2 m/s during the second episode (10 samples -> known trapezoid energy).
Trajectory episodeTrajectory(const ModelDescription& model) {
  return makeTrajectory(model, kDt_s, 0.3, [](int i, TrajectorySample& sample) {
    auto& aux1 = sample.contacts[0];
    if (i >= 110 && i <= 114) aux1.normal_force_N = i == 112 ? 80e3 : 10e3;
    if (i >= 150 && i <= 159) {
      aux1.normal_force_N = 20e3;
      aux1.friction_force_N = -100;
      aux1.slip_velocity_m_s = 2.0;
    }
    if (i >= 250 && i <= 251) aux1.normal_force_N = 5e3;
    if (i == 112) aux1.penetration_m = 160e-6;
  });
}

TEST(DropMetrics, ImpactsFirstContactPeakAndMeanForce) {
  const auto model = syntheticModel();
  const auto metrics = computeDropMetrics(model, episodeTrajectory(model));
  ASSERT_EQ(metrics.contacts.size(), 3u);
  const auto& aux1 = metrics.contacts[0];
  EXPECT_EQ(aux1.name, "aux1");
  EXPECT_TRUE(aux1.touched);
  EXPECT_EQ(aux1.impact_count, 3);
  EXPECT_NEAR(aux1.first_contact_time_s, 0.110, 1e-12);
  EXPECT_DOUBLE_EQ(aux1.peak_normal_force_N, 80e3);
  EXPECT_NEAR(aux1.peak_normal_force_time_s, 0.112, 1e-12);
  EXPECT_DOUBLE_EQ(aux1.peak_penetration_m, 160e-6);
  // (4 * 10 + 80 + 10 * 20 + 2 * 5) kN over 17 contact samples.
  EXPECT_NEAR(aux1.mean_normal_force_in_contact_N, 330e3 / 17, 1e-6);
  // Time in contact over the run: each sample holds until the next, so the
  // three episodes last 5, 10 and 2 ms of the 300 ms.
  EXPECT_NEAR(aux1.contact_fraction, 17e-3 / 0.3, 1e-12);
  // Episode peaks 80, 20 and 5 kN: the median is 20 kN.
  EXPECT_DOUBLE_EQ(aux1.median_impact_peak_N, 20e3);
  EXPECT_DOUBLE_EQ(aux1.first_impact_peak_N, 80e3);
  EXPECT_NEAR(aux1.last_impact_time_s, 0.250, 1e-12);
  EXPECT_TRUE(std::isnan(aux1.settled_since_s));  // open at the end of the run
  // -F_t v = 200 W on 10 samples: 9 full intervals + 2 half intervals.
  EXPECT_NEAR(aux1.friction_energy_J, 200.0 * 10 * kDt_s, 1e-9);

  // Per window: nothing before the drop, two episodes in [0.1, 0.2], one after.
  ASSERT_EQ(aux1.windows.size(), 3u);
  EXPECT_EQ(aux1.windows[0].impact_count, 0);
  EXPECT_EQ(aux1.windows[0].whirl.motion, ContactMotion::NoContact);
  EXPECT_EQ(aux1.windows[1].impact_count, 2);
  EXPECT_DOUBLE_EQ(aux1.windows[1].peak_normal_force_N, 80e3);
  // [0.1, 0.2) holds the first two episodes: 15 ms of 100 ms in contact.
  EXPECT_NEAR(aux1.windows[1].contact_fraction, 15.0 / 100.0, 1e-12);
  EXPECT_EQ(aux1.windows[2].impact_count, 1);
  EXPECT_DOUBLE_EQ(aux1.windows[2].peak_normal_force_N, 5e3);
  // Time average over [0.2, 0.3]: two 5 kN samples -> trapezoid 5 kN * 2 ms / 0.1 s.
  EXPECT_NEAR(aux1.windows[2].mean_normal_force_N, 5e3 * 2 * kDt_s / 0.1, 1e-9);

  // The untouched contacts.
  EXPECT_FALSE(metrics.contacts[1].touched);
  EXPECT_TRUE(std::isnan(metrics.contacts[1].first_contact_time_s));
  EXPECT_EQ(metrics.contacts[1].impact_count, 0);
  EXPECT_DOUBLE_EQ(metrics.contacts[1].peak_penetration_m, -kAuxClearance_m);
}

TEST(DropMetrics, RaceSpinUpAndSurfaceSpeedRatio) {
  const auto model = syntheticModel();
  // race1 spins up linearly from first contact at 0.110 s to 1000 rad/s at
  // 0.130 s, then holds: 90 % is reached 18 ms after first contact.
  const auto trajectory = makeTrajectory(model, kDt_s, 0.3, [](int i, TrajectorySample& sample) {
    if (i >= 110) sample.contacts[0].normal_force_N = 500;
    sample.races[0].spin_rad_s = std::clamp((i - 110) * 50.0, 0.0, 1000.0);
  });
  const auto aux1 = computeDropMetrics(model, trajectory).contacts[0];
  EXPECT_DOUBLE_EQ(aux1.race_peak_spin_rad_s, 1000.0);
  EXPECT_DOUBLE_EQ(aux1.race_final_spin_rad_s, 1000.0);
  EXPECT_NEAR(aux1.race_spin_up_time_s, 0.018, 1e-9);
  const double expected_ratio =
      1000.0 * (kShaftRadius_m + kAuxClearance_m) / (2303.8 * kShaftRadius_m);
  EXPECT_NEAR(aux1.final_surface_speed_ratio, expected_ratio, 1e-12);
  // The journal ring is fixed: no race quantities.
  EXPECT_TRUE(std::isnan(computeDropMetrics(model, trajectory).contacts[1].race_peak_spin_rad_s));
}

TEST(DropMetrics, OrbitExtentRelativeToTheClearance) {
  const auto model = syntheticModel();
  // After the drop M1 sits at 1.5 c from the housing centre while race1 is
  // deflected by 0.5 c: relative to its ring it is exactly at the clearance.
  const auto trajectory = makeTrajectory(model, kDt_s, 0.3, [](int i, TrajectorySample& sample) {
    if (i >= 150) {
      sample.stations[0].x_m = 1.5 * kAuxClearance_m;
      sample.races[0].x_m = 0.5 * kAuxClearance_m;
    }
    sample.stations[1].y_m = -0.25 * kJournalClearance_m;  // M2 in its journal
  });
  const auto metrics = computeDropMetrics(model, trajectory);
  const auto& m1 = metrics.stations[0];
  EXPECT_EQ(m1.contact, "aux1");
  EXPECT_DOUBLE_EQ(m1.radial_clearance_m, kAuxClearance_m);
  EXPECT_NEAR(m1.max_radius_over_clearance, 1.5, 1e-12);
  EXPECT_NEAR(m1.max_relative_radius_over_clearance, 1.0, 1e-12);
  EXPECT_NEAR(m1.windows[0].max_radius_over_clearance, 0.0, 1e-12);  // before drop
  EXPECT_NEAR(m1.windows[1].max_radius_over_clearance, 1.5, 1e-12);
  const auto& m2 = metrics.stations[1];
  EXPECT_EQ(m2.contact, "journal");
  EXPECT_NEAR(m2.max_radius_over_clearance, 0.25, 1e-12);
  EXPECT_NEAR(m2.max_relative_radius_over_clearance, 0.25, 1e-12);
}

TEST(DropMetrics, SettledSinceTheLastImpactWhenContactLastsToTheEnd) {
  const auto model = syntheticModel();
  // Episodes start at 0.110 and 0.180 s; the second lasts to the end.
  const auto trajectory = makeTrajectory(model, kDt_s, 0.3, [](int i, TrajectorySample& sample) {
    if ((i >= 110 && i < 150) || i >= 180) sample.contacts[0].normal_force_N = 200;
  });
  const auto aux1 = computeDropMetrics(model, trajectory).contacts[0];
  EXPECT_EQ(aux1.impact_count, 2);
  EXPECT_NEAR(aux1.last_impact_time_s, 0.180, 1e-12);
  EXPECT_NEAR(aux1.settled_since_s, 0.180, 1e-12);
  EXPECT_DOUBLE_EQ(aux1.median_impact_peak_N, 200);  // two episodes of 200 N
}

TEST(DropMetrics, RmsMotionMeasuresWhatIsLeftOfTheOrbit) {
  const auto model = syntheticModel();
  // After 0.2 s M1 circles at radius 30 um about (100, 0) um: RMS distance
  // from the mean is the radius. Before, it sits still at the origin.
  const auto trajectory = makeTrajectory(model, 1e-4, 0.3, [](int i, TrajectorySample& sample) {
    const double t = i * 1e-4;
    if (t < 0.2) return;
    sample.stations[0].x_m = 100e-6 + 30e-6 * std::cos(2 * kPi * 100 * t);
    sample.stations[0].y_m = 30e-6 * std::sin(2 * kPi * 100 * t);
  });
  const auto m1 = computeDropMetrics(model, trajectory).stations[0];
  EXPECT_NEAR(m1.windows[0].rms_motion_m, 0.0, 1e-15);
  EXPECT_NEAR(m1.windows[2].rms_motion_m, 30e-6, 0.1e-6);
}

TEST(DropMetrics, RotorSpeedLossIsInertiaWeighted) {
  const auto model = syntheticModel();
  // From the drop on M1 and M3 lose 1000 rad/s per second, M2 nothing:
  // weighted loss over 0.2 s = 200 * (0.083 + 0.083) / (0.083 + 0.149 + 0.083).
  const auto trajectory = makeTrajectory(model, kDt_s, 0.3, [](int i, TrajectorySample& sample) {
    const double t = i * kDt_s;
    if (t > kDropTime_s) {
      sample.stations[0].spin_rad_s -= 1000 * (t - kDropTime_s);
      sample.stations[2].spin_rad_s -= 1000 * (t - kDropTime_s);
    }
  });
  const auto rotor = computeDropMetrics(model, trajectory).rotor;
  EXPECT_DOUBLE_EQ(rotor.initial_spin_rad_s, 2303.8);
  EXPECT_NEAR(rotor.spin_at_drop_rad_s, 2303.8, 1e-9);
  const double expected_loss = 200.0 * 0.166 / 0.315;
  EXPECT_NEAR(rotor.speed_loss_rad_s, expected_loss, 1e-6);
  EXPECT_NEAR(rotor.final_spin_rad_s, 2303.8 - expected_loss, 1e-6);
  EXPECT_NEAR(rotor.speed_loss_fraction, expected_loss / 2303.8, 1e-9);
}

TEST(DropMetrics, BackwardWhirlAfterTheDropIsFoundInTheRightWindow) {
  const auto model = syntheticModel();
  // M1 whirls backward at 60 Hz around race1 from 0.2 s on, pressing on it;
  // before that it sits on the bottom of the race.
  const auto trajectory = makeTrajectory(model, 1e-4, 0.3, [](int i, TrajectorySample& sample) {
    const double t = i * 1e-4;
    auto& m1 = sample.stations[0];
    if (t < kDropTime_s) return;
    const double psi = t < 0.2 ? 0.0 : -2 * kPi * 60 * (t - 0.2);
    m1.x_m = 1.001 * kAuxClearance_m * std::cos(psi);
    m1.y_m = 1.001 * kAuxClearance_m * std::sin(psi);
    sample.contacts[0].normal_force_N = 150;
    sample.contacts[0].penetration_m = 0.001 * kAuxClearance_m;
  });
  const auto aux1 = computeDropMetrics(model, trajectory).contacts[0];
  ASSERT_EQ(aux1.windows.size(), 3u);
  EXPECT_EQ(aux1.windows[0].whirl.motion, ContactMotion::NoContact);
  EXPECT_EQ(aux1.windows[1].whirl.motion, ContactMotion::RestAtBottom)
      << describe(aux1.windows[1].whirl.motion);
  EXPECT_EQ(aux1.windows[2].whirl.motion, ContactMotion::BackwardWhirl)
      << describe(aux1.windows[2].whirl.motion);
  EXPECT_NEAR(aux1.windows[2].whirl.whirl_frequency_Hz, -60.0, 1e-6);
}

TEST(DropMetrics, RejectsATrajectoryOfAnotherModel) {
  const auto model = syntheticModel();
  auto trajectory = episodeTrajectory(model);
  trajectory.contact_names[2] = "other";
  EXPECT_THROW(computeDropMetrics(model, trajectory), std::invalid_argument);
  auto empty = episodeTrajectory(model);
  empty.samples.clear();
  EXPECT_THROW(computeDropMetrics(model, empty), std::invalid_argument);
}

}  // namespace
}  // namespace rotordrop
