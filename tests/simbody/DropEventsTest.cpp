// The drop itself: the AMB force vanishes exactly at the failure time, and a
// rotor that loses every support falls freely through the clearance.
#include <gtest/gtest.h>

#include <cmath>

#include "common/TestModels.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

using namespace SimTK;

constexpr double kDropTime_s = 0.1;

ModelDescription journalBearingLost() {
  ModelDescription model = test::paperRig();
  model.failures.front().elements.push_back("jb");
  return model;
}

TEST(DropEvents, MagneticBearingForceIsExactlyZeroAfterTheDrop) {
  SimbodyRotorModel rotor(journalBearingLost());
  const auto& amb1 = static_cast<const MagneticBearing&>(rotor.element("amb1"));
  RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(1e-6);
  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());
  int checked_after = 0;
  for (double t = 0.09; t <= 0.12 + 1e-12; t += 5e-4) {
    stepper.stepTo(t);
    const State& state = stepper.getState();
    const Vec2 force = amb1.calcForce(state);
    if (state.getTime() < kDropTime_s - 1e-12) {
      EXPECT_GT(force.norm(), 1.0) << "the AMB carries the rotor before the drop";
      EXPECT_FALSE(amb1.isFailed(state));
    } else if (state.getTime() > kDropTime_s + 1e-12) {
      // (At exactly the drop time the stepper may report the state just
      // before the event is handled.)
      EXPECT_TRUE(amb1.isFailed(state));
      EXPECT_EQ(force[0], 0.0);
      EXPECT_EQ(force[1], 0.0);
      ++checked_after;
    }
  }
  EXPECT_GT(checked_after, 10);
}

TEST(DropEvents, FirstContactComesAfterTheFreeFallTime) {
  ModelDescription model = journalBearingLost();
  model.simulation.end_time_s = 0.115;
  model.simulation.output_interval_s = 1e-5;
  const Trajectory trajectory = simulateWithSimbody(model);
  const double clearance_m = 0.25e-3;
  const double free_fall_s = std::sqrt(2 * clearance_m / 9.81);
  for (std::size_t c = 0; c < 2; ++c) {  // contact1, contact3: the auxiliary bearings
    SCOPED_TRACE(trajectory.contact_names[c]);
    double first_contact_s = -1;
    for (const auto& s : trajectory.samples)
      if (s.contacts[c].normal_force_N > 0) {
        first_contact_s = s.time_s;
        break;
      }
    ASSERT_GT(first_contact_s, kDropTime_s) << "no contact before the drop, some after it";
    EXPECT_NEAR(first_contact_s - kDropTime_s, free_fall_s, 0.02 * free_fall_s);
  }
}

// The step history locates onsets and releases with a contact's penetration
// alone (RingContact::calcPenetration, from positions only): it must be the
// report's penetration to the bit, in and out of contact, on a race that
// moves.
TEST(DropEvents, PenetrationFromPositionsIsTheReportsToTheBit) {
  ModelDescription model = journalBearingLost();
  SimbodyRotorModel rotor(model);
  RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(1e-6);
  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());
  int touching = 0, apart = 0;
  for (double t = 0.1; t <= 0.125; t += 1e-4) {
    stepper.stepTo(t);
    for (const RingContact& contact : rotor.contacts()) {
      const double reported_m = contact.calcReport(stepper.getState()).penetration_m;
      // A state realized only to Position: the velocity stage is not needed
      // (Debian's Simbody, built without NDEBUG, refuses stage violations).
      State positions = stepper.getState();
      positions.updY() = stepper.getState().getY();
      rotor.system().realize(positions, Stage::Position);
      ASSERT_EQ(contact.calcPenetration(positions), reported_m) << "at t = " << t;
      (reported_m > 0 ? touching : apart) += 1;
    }
  }
  EXPECT_GT(touching, 10) << "the drop must bring the shaft into its rings";
  EXPECT_GT(apart, 10);
}

// The measured pitfall: Force::disable() on a force owning Z states leaves
// their derivatives at the last value. A failed rotordrop contact must freeze
// its anchor instead, and apply nothing.
TEST(DropEvents, FailedContactFreezesItsFrictionStateAndAppliesNothing) {
  ModelDescription model = journalBearingLost();
  FailureEvent contact_failure;
  contact_failure.time_s = 0.11;  // after the first impact at about 0.107 s
  contact_failure.elements = {"contact1"};
  model.failures.push_back(contact_failure);
  SimbodyRotorModel rotor(model);
  const RingContact& contact1 = rotor.contacts()[0];
  RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(1e-6);
  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());
  stepper.stepTo(0.1099);
  const double anchor_before_m = contact1.getAnchorDeflection(stepper.getState());
  stepper.stepTo(0.1101);
  const double anchor_at_failure_m = contact1.getAnchorDeflection(stepper.getState());
  const double sliding_at_failure = contact1.getSlidingState(stepper.getState());
  ASSERT_NE(anchor_before_m, 0.0) << "the anchor must have been loaded by the impact";
  for (double t = 0.111; t <= 0.13; t += 1e-3) {
    stepper.stepTo(t);
    const State& state = stepper.getState();
    EXPECT_EQ(contact1.getAnchorDeflection(state), anchor_at_failure_m);
    EXPECT_EQ(contact1.getSlidingState(state), sliding_at_failure);
    const auto report = contact1.calcReport(state);
    EXPECT_EQ(report.normal_force_N, 0.0);
    EXPECT_EQ(report.friction_force_N, 0.0);
  }
}

}  // namespace
}  // namespace rotordrop
