// The step recorder on histories given in closed form: the onsets and
// releases it locates, the peaks it refines between step ends, and the
// integrals it accumulates are compared with the closed form's values.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordrop/trajectory/StepHistoryRecorder.h"

namespace rotordrop {
namespace {

// One contact whose penetration is A sin(w t) - b: it overlaps while
// sin(w t) > b / A, with onsets at asin(b/A)/w + k 2 pi / w.
struct SineContact {
  double amplitude_m = 10e-6, offset_m = 5e-6, omega_1_s = 2 * M_PI * 100;
  double stiffness_N_m = 1e8;
  TrajectorySample at(double t) const {
    TrajectorySample s;
    s.time_s = t;
    s.stations.resize(1);
    s.stations[0].x_m = 1e-4 * std::cos(omega_1_s * t);
    s.contacts.resize(1);
    s.contacts[0].penetration_m = amplitude_m * std::sin(omega_1_s * t) - offset_m;
    s.contacts[0].normal_force_N = std::max(0.0, stiffness_N_m * s.contacts[0].penetration_m);
    // Constant friction power of 2 W while in contact.
    s.contacts[0].friction_force_N = s.contacts[0].normal_force_N > 0 ? -1.0 : 0.0;
    s.contacts[0].slip_velocity_m_s = 2.0;
    return s;
  }
};

StepHistory record(const SineContact& contact, double step_s, double end_s) {
  StepHistoryRecorder recorder(1, 0, 1);
  // Kinetic energy t^2 / 2 with power t: the balance closes exactly for the
  // trapezoid except for its quadrature error (zero for a linear power).
  recorder.restart(contact.at(0), 0.0, 0.0);
  for (double t = step_s; t <= end_s + 1e-12; t += step_s)
    recorder.step(contact.at(t), 0.5 * t * t, t, [&](double at) { return contact.at(at); });
  return recorder.finish();
}

TEST(StepHistory, LocatesOnsetsAndReleasesWithinTheTolerance) {
  const SineContact contact;
  const StepHistory history = record(contact, 7e-4, 0.05);  // steps far coarser than an episode
  const double w = contact.omega_1_s, phase = std::asin(contact.offset_m / contact.amplitude_m);
  const auto& episodes = history.contacts[0].episodes;
  ASSERT_EQ(episodes.size(), 5u);  // 100 Hz over 50 ms
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const double onset = (phase + 2 * M_PI * k) / w, release = (M_PI - phase + 2 * M_PI * k) / w;
    EXPECT_NEAR(episodes[k].onset_s, onset, 2 * StepHistoryRecorder::kLocationTolerance_s);
    EXPECT_NEAR(episodes[k].release_s, release, 2 * StepHistoryRecorder::kLocationTolerance_s);
  }
}

// An engine may locate onsets and releases with the penetration alone
// (ContactPenetrationProbe): the same episodes to the bit, without a whole
// sample per bisection probe.
TEST(StepHistory, APenetrationProbeLocatesTheSameEpisodesWithoutSamples) {
  const SineContact contact;
  const double step_s = 7e-4, end_s = 0.05;
  const StepHistory from_samples = record(contact, step_s, end_s);
  StepHistoryRecorder recorder(1, 0, 1);
  recorder.restart(contact.at(0), 0.0, 0.0);
  int samples_asked = 0, probes = 0;
  for (double t = step_s; t <= end_s + 1e-12; t += step_s)
    recorder.step(
        contact.at(t), 0.5 * t * t, t,
        [&](double at) {
          ++samples_asked;
          return contact.at(at);
        },
        [&](std::size_t c, double at) {
          ++probes;
          return contact.at(at).contacts.at(c).penetration_m;
        });
  const StepHistory from_probe = recorder.finish();
  const auto& expected = from_samples.contacts[0].episodes;
  const auto& located = from_probe.contacts[0].episodes;
  ASSERT_EQ(located.size(), expected.size());
  ASSERT_FALSE(located.empty());
  for (std::size_t k = 0; k < located.size(); ++k) {
    EXPECT_EQ(located[k].onset_s, expected[k].onset_s);
    EXPECT_EQ(located[k].release_s, expected[k].release_s);
  }
  EXPECT_EQ(samples_asked, 0) << "the bisection asked for whole samples";
  EXPECT_GT(probes, 10 * static_cast<int>(located.size()));
}

TEST(StepHistory, RefinesPeaksBetweenStepEnds) {
  const SineContact contact;
  const double peak_N = contact.stiffness_N_m * (contact.amplitude_m - contact.offset_m);
  const double step_s = 2.7e-4;  // about 12 steps per episode of 1.67 ms
  const StepHistory history = record(contact, step_s, 0.05);
  for (const auto& episode : history.contacts[0].episodes) {
    // The step ends alone miss the peak by up to (w h / 2)^2 / 2 of the
    // amplitude (0.7 % here); the parabola through three of them is good to
    // a few parts in ten thousand.
    EXPECT_NEAR(episode.peak_normal_force_N, peak_N, 1e-3 * peak_N);
    EXPECT_LE(episode.peak_normal_force_N, peak_N * (1 + 1e-9));
    EXPECT_NEAR(std::fmod(episode.peak_normal_force_time_s, 0.01), 0.0025, 2e-5);
  }
  EXPECT_NEAR(history.contacts[0].max_penetration_m, contact.amplitude_m - contact.offset_m,
              0.01 * contact.amplitude_m);
}

TEST(StepHistory, IntegratesFrictionWorkAndTheEnergyBalance) {
  const SineContact contact;
  const StepHistory history = record(contact, 1e-5, 0.05);
  // 2 W for the time in contact: five episodes of (pi - 2 phase) / w each.
  const double phase = std::asin(contact.offset_m / contact.amplitude_m);
  const double in_contact_s = 5 * (M_PI - 2 * phase) / contact.omega_1_s;
  EXPECT_NEAR(history.contacts[0].friction_energy_J, 2.0 * in_contact_s, 2.0 * 2e-5 * 5);
  // Power t integrates to t^2 / 2: the residual vanishes.
  EXPECT_TRUE(history.energy.available);
  EXPECT_NEAR(history.energy.applied_work_J, 0.5 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(history.energy.residual_J(), 0.0, 1e-12);
  EXPECT_NEAR(history.stations[0].max_radius_m, 1e-4, 1e-12);
}

TEST(StepHistory, AJumpAtAnEventOpensTheEpisodeAtTheEventTime) {
  StepHistoryRecorder recorder(1, 0, 1);
  TrajectorySample s;
  s.time_s = 0;
  s.stations.resize(1);
  s.contacts.resize(1);
  s.contacts[0].penetration_m = -1e-6;
  recorder.restart(s, 0, 0);
  s.time_s = 0.01;
  recorder.step(s, 0, 0, [&](double) { return s; });
  s.contacts[0].penetration_m = 2e-6;  // a perturbation pushes the shaft in
  recorder.restart(s, 0, 0);
  const StepHistory history = recorder.finish();
  ASSERT_EQ(history.contacts[0].episodes.size(), 1u);
  EXPECT_EQ(history.contacts[0].episodes[0].onset_s, 0.01);
  EXPECT_TRUE(std::isnan(history.contacts[0].episodes[0].release_s));
}

}  // namespace
}  // namespace rotordrop
