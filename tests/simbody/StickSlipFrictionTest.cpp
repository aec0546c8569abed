// Stick-slip friction between a shaft and an auxiliary-bearing race pressed
// together by the shaft's weight: spin-up under full slip, rolling in stick,
// breakaway when the demand exceeds mu_s N.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/TestModels.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

using namespace SimTK;

constexpr double kShaftMass_kg = 14.9;
constexpr double kClearance_m = 0.25e-3;
constexpr double kMuStatic = 0.5, kMuKinetic = 0.2;
constexpr double kRaceInertia_kg_m2 = 0.01;

// One shaft station resting on one race; no drag, no torsional damping, so
// the only torque on the race is the contact friction's.
ModelDescription shaftOnRace(double shaft_spin_rad_s, double shaft_inertia_kg_m2) {
  ModelDescription m;
  m.stations = {test::station("shaft", kShaftMass_kg, shaft_inertia_kg_m2, 0.0635, shaft_spin_rad_s)};
  m.races = {test::race("race", 2, kRaceInertia_kg_m2)};
  m.race_supports = {test::support("support", "race", 1e7, 2000)};
  auto contact = test::contact("contact", "shaft", "race", kClearance_m);
  contact.contact_damping_N_s_m = 2e4;  // settle the initial placement quickly
  contact.static_friction = kMuStatic;
  contact.kinetic_friction = kMuKinetic;
  m.ring_contacts = {contact};
  return m;
}

// Places the shaft in static contact at the bottom (+x is down).
State restingState(SimbodyRotorModel& rotor) {
  State state = rotor.makeInitialState();
  const double weight_N = kShaftMass_kg * 9.81;
  const double race_sag_m = (weight_N + 2 * 9.81) / 1e7;
  const double penetration_m = weight_N / 5e8;
  rotor.races()[0].setQ(state, Vec3(0, race_sag_m, 0));
  rotor.stations()[0].setQ(state, Vec3(0, race_sag_m + kClearance_m + penetration_m, 0));
  return state;
}

struct Sample {
  double t, race_spin, shaft_spin;
  RingContact::Report contact;
  double sliding;
};

std::vector<Sample> run(SimbodyRotorModel& rotor, State state, double end_s, double dt_s) {
  RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(1e-8);
  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(state);
  std::vector<Sample> samples;
  for (double t = 0; t <= end_s + 1e-12; t += dt_s) {
    if (t > 0) stepper.stepTo(t);
    const State& s = stepper.getState();
    samples.push_back({t, rotor.races()[0].getU(s)[0], rotor.stations()[0].getU(s)[0],
                       rotor.contacts()[0].calcReport(s),
                       rotor.contacts()[0].getSlidingState(s)});
  }
  return samples;
}

TEST(StickSlipFriction, RaceSpinsUpAtKineticFrictionTorqueUnderFullSlip) {
  SimbodyRotorModel rotor(shaftOnRace(100, 0.083));
  const auto samples = run(rotor, restingState(rotor), 0.03, 1e-5);
  // From 5 ms on the contact slides with sigma = 1 (kinetic friction).
  double predicted_spin_gain = 0;
  std::size_t start = 0;
  while (samples[start].t < 0.005) ++start;
  for (std::size_t i = start; i < samples.size(); ++i) {
    const auto& c = samples[i].contact;
    ASSERT_GT(c.slip_velocity_m_s, 1.0) << "full slip expected at t = " << samples[i].t;
    ASSERT_NEAR(samples[i].sliding, 1.0, 1e-3);
    ASSERT_NEAR(std::abs(c.friction_force_N), kMuKinetic * c.normal_force_N,
                1e-3 * c.normal_force_N);
    if (i > start) {
      const auto& p = samples[i - 1].contact;
      const double torque_now = kMuKinetic * c.normal_force_N * c.ring_arm_m;
      const double torque_before = kMuKinetic * p.normal_force_N * p.ring_arm_m;
      predicted_spin_gain += 0.5 * (torque_now + torque_before) * (samples[i].t - samples[i - 1].t) /
                             kRaceInertia_kg_m2;
    }
  }
  const double spin_gain = samples.back().race_spin - samples[start].race_spin;
  EXPECT_NEAR(spin_gain, predicted_spin_gain, 0.01 * predicted_spin_gain);
  // The load is the shaft's weight, within the few per cent by which the
  // friction force tilts the line of centres (1/sqrt(1 + mu^2) at most), so
  // the spin-up rate is mu_d W R / J to that accuracy.
  const double weight_N = kShaftMass_kg * 9.81;
  const double expected_rate = kMuKinetic * weight_N * (0.0635 + kClearance_m) / kRaceInertia_kg_m2;
  EXPECT_NEAR(spin_gain / (samples.back().t - samples[start].t), expected_rate, 0.03 * expected_rate);
}

TEST(StickSlipFriction, RaceRollsWithShaftWithoutSlipInStick) {
  SimbodyRotorModel rotor(shaftOnRace(5, 0.083));
  const auto samples = run(rotor, restingState(rotor), 0.15, 1e-4);
  const auto& end = samples.back();
  ASSERT_GT(end.race_spin, 1.0) << "the race must have been spun up by the shaft";
  // After lock-up: no slip (the shaft still rocks in the clearance, rolling
  // on the race, so spin rates alone need not match), static friction
  // regime, and no creep: the
  // accumulated slip stays within what the elastic anchor can hold without
  // sliding, mu_s N / k_t.
  double creep_m = 0, max_load_N = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].t < 0.1) continue;
    const auto& c = samples[i].contact;
    EXPECT_LT(std::abs(c.slip_velocity_m_s), 1e-4) << "t = " << samples[i].t;
    EXPECT_LT(samples[i].sliding, 1e-3);
    creep_m += c.slip_velocity_m_s * (samples[i].t - samples[i - 1].t);
    max_load_N = std::max(max_load_N, c.normal_force_N);
  }
  EXPECT_LT(std::abs(creep_m), kMuStatic * max_load_N / 1e8);
}

// A torque on the race ramping up at rate_N_m_s, to load the stuck contact.
class RampTorque : public Force::Custom::Implementation {
 public:
  RampTorque(const MobilizedBody& body, double start_s, double rate_N_m_s)
      : body_(body), start_s_(start_s), rate_(rate_N_m_s) {}
  void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    body_.applyBodyTorque(s, Vec3(0, 0, -torque(s.getTime())), bodyForces);
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }
  double torque(double t) const { return t > start_s_ ? rate_ * (t - start_s_) : 0; }

 private:
  MobilizedBody body_;
  double start_s_, rate_;
};

TEST(StickSlipFriction, BreaksAwayWhenDemandExceedsStaticFriction) {
  // A heavy flywheel shaft, already rolling with the race, so that the braking
  // torque on the race must be carried by friction alone.
  const double shaft_spin = 20;
  SimbodyRotorModel rotor(shaftOnRace(shaft_spin, 100.0));
  const double start_s = 0.01, rate_N_m_s = 100;
  auto* ramp = new RampTorque(rotor.races()[0], start_s, rate_N_m_s);
  Force::Custom(rotor.forces(), ramp);
  State state = restingState(rotor);
  const double arm_ratio = 0.0635 / (0.0635 + kClearance_m);
  rotor.races()[0].setU(state, Vec3(shaft_spin * arm_ratio, 0, 0));
  const auto samples = run(rotor, state, 0.08, 2e-5);

  double breakaway_s = -1, peak_ratio = 0;
  for (const auto& s : samples) {
    const double ratio = std::abs(s.contact.friction_force_N) / s.contact.normal_force_N;
    if (breakaway_s < 0) peak_ratio = std::max(peak_ratio, ratio);
    if (breakaway_s < 0 && std::abs(s.contact.slip_velocity_m_s) > 0.01) breakaway_s = s.t;
  }
  ASSERT_GT(breakaway_s, 0) << "the contact never broke away";
  // Demand = braking torque / ring arm; breakaway where it reaches mu_s N.
  const auto& at_break = samples[static_cast<std::size_t>(breakaway_s / 2e-5)].contact;
  const double demand_at_break_N = ramp->torque(breakaway_s) / at_break.ring_arm_m;
  EXPECT_NEAR(demand_at_break_N, kMuStatic * at_break.normal_force_N,
              0.03 * kMuStatic * at_break.normal_force_N);
  EXPECT_NEAR(peak_ratio, kMuStatic, 0.01);
  for (const auto& s : samples) {
    if (s.t < start_s + 0.8 * (breakaway_s - start_s))
      EXPECT_LT(std::abs(s.contact.slip_velocity_m_s), 1e-3) << "slipped early at t = " << s.t;
    if (s.t > breakaway_s + 0.005) {
      EXPECT_NEAR(std::abs(s.contact.friction_force_N), kMuKinetic * s.contact.normal_force_N,
                  0.01 * s.contact.normal_force_N) << "t = " << s.t;
    }
  }
}

}  // namespace
}  // namespace rotordrop
