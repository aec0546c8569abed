// The step end's record (DirectFormulation keeps what its last derivatives()
// call evaluated: the contacts' sampled values and the unbalance phases' sin
// and cos, and sampleInto / kineticEnergyAndPower reuse them at that very
// state) must change no value: what it gives must be, bit for bit, what a
// formulation that never evaluated anything computes, and it must not be
// used at any other state (even one in the same memory) or after a failure.

#include <cmath>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "common/TestModels.h"
#include "rotordrop/direct/DirectFormulation.h"

namespace rotordrop {
namespace {

using direct::DirectFormulation;

std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

void expectSameBits(const ContactSample& a, const ContactSample& b, const char* what) {
  EXPECT_EQ(bitsOf(a.penetration_m), bitsOf(b.penetration_m)) << what;
  EXPECT_EQ(bitsOf(a.normal_force_N), bitsOf(b.normal_force_N)) << what;
  EXPECT_EQ(bitsOf(a.friction_force_N), bitsOf(b.friction_force_N)) << what;
  EXPECT_EQ(bitsOf(a.slip_velocity_m_s), bitsOf(b.slip_velocity_m_s)) << what;
}

/// The paper rig with M1 and M3 pressed into their races and sliding, M2
/// (the unbalanced station) off-centre at a phase of 0.7 rad: every contact
/// term and the unbalance's sin and cos matter.
Eigen::VectorXd contactState(const DirectFormulation& f) {
  Eigen::VectorXd y = f.initialState();
  y[f.positionOffset(0)] = 3.0e-4;       // M1: 0.05 mm into contact1 (clearance 0.25 mm)
  y[f.positionOffset(2) + 1] = -2.8e-4;  // M3: 0.03 mm into contact3
  y[f.positionOffset(1)] = 1.0e-4;       // M2: inside the 0.3 mm bore
  y[f.positionOffset(1) + 2] = 0.7;
  for (int k = 0; k < f.bodyCount(); ++k) {
    y[f.velocityOffset(k)] = 0.01 * (k + 1);
    y[f.velocityOffset(k) + 1] = -0.02 * (k + 1);
  }
  for (Eigen::Index i = 6 * f.bodyCount(); i < f.stateSize(); i += 2) y[i] = 1e-7;
  return y;
}

TEST(StepEndRecord, AtTheEvaluatedStateEveryValueIsTheFreshOne) {
  const ModelDescription model = test::paperRig();
  DirectFormulation f(model);
  const DirectFormulation fresh(model);  // never evaluates a derivative
  const Eigen::VectorXd y = contactState(f);
  Eigen::VectorXd dydt(f.stateSize());
  f.derivatives(0, y, dydt);

  TrajectorySample reused;
  f.sampleInto(0.1, y, reused);
  const TrajectorySample expected = fresh.sample(0.1, y);
  ASSERT_EQ(reused.contacts.size(), 3u);
  EXPECT_GT(expected.contacts[0].normal_force_N, 0);  // the record holds forces worth checking
  EXPECT_GT(expected.contacts[1].normal_force_N, 0);
  for (std::size_t j = 0; j < reused.contacts.size(); ++j)
    expectSameBits(reused.contacts[j], expected.contacts[j], "contact");

  const auto both = f.kineticEnergyAndPower(y, dydt);
  const auto both_fresh = fresh.kineticEnergyAndPower(y, dydt);
  EXPECT_EQ(bitsOf(both.kinetic_J), bitsOf(both_fresh.kinetic_J));
  EXPECT_EQ(bitsOf(both.power_W), bitsOf(both_fresh.power_W));
  EXPECT_EQ(bitsOf(both.kinetic_J), bitsOf(fresh.kineticEnergy(y)));
  EXPECT_EQ(bitsOf(both.power_W), bitsOf(fresh.kineticEnergyRate(y, dydt)));

  // Independently: 1/2 m |v_cg|^2 + 1/2 J w^2 with v_cg = v + e w (-sin, cos)
  // from the model, and the power as the energy's rate along dydt (central
  // differences; the energy does not depend on the positions x, y).
  double kinetic_J = 0;
  auto body = [&](int k, double mass, double inertia, double e, double phase0) {
    const double th = y[f.positionOffset(k) + 2] + phase0, w = y[f.velocityOffset(k) + 2];
    const double vx = y[f.velocityOffset(k)] - e * w * std::sin(th);
    const double vy = y[f.velocityOffset(k) + 1] + e * w * std::cos(th);
    kinetic_J += 0.5 * mass * (vx * vx + vy * vy) + 0.5 * inertia * w * w;
  };
  for (int k = 0; k < 3; ++k) {
    const StationDescription& s = model.stations[k];
    body(k, s.mass_kg, s.polar_inertia_kg_m2, s.unbalance_eccentricity_m, s.unbalance_phase_rad);
  }
  for (int r = 0; r < 2; ++r) body(3 + r, model.races[r].mass_kg, model.races[r].polar_inertia_kg_m2, 0, 0);
  EXPECT_NEAR(both.kinetic_J, kinetic_J, 1e-13 * kinetic_J);
  const double h = 1e-7;
  const double rate = (fresh.kineticEnergy(y + h * dydt) - fresh.kineticEnergy(y - h * dydt)) / (2 * h);
  EXPECT_NEAR(both.power_W, rate, 1e-5 * std::abs(rate) + 1e-6);
}

TEST(StepEndRecord, AnotherStateInTheSameMemoryIsEvaluatedAfresh) {
  const ModelDescription model = test::paperRig();
  DirectFormulation f(model);
  const DirectFormulation fresh(model);
  Eigen::VectorXd y = contactState(f);
  Eigen::VectorXd dydt(f.stateSize());
  f.derivatives(0, y, dydt);
  TrajectorySample before;
  f.sampleInto(0, y, before);
  const auto kinetic_before = f.kineticEnergyAndPower(y, dydt);

  // The same vector, changed in place after the evaluation: deeper into
  // contact1, M2 turned on by half a radian, then one ulp of M3's x rate.
  y[f.positionOffset(0)] += 2e-5;
  y[f.positionOffset(1) + 2] += 0.5;
  TrajectorySample after;
  f.sampleInto(0, y, after);
  const TrajectorySample expected = fresh.sample(0, y);
  EXPECT_GT(after.contacts[0].normal_force_N, before.contacts[0].normal_force_N);
  for (std::size_t j = 0; j < after.contacts.size(); ++j)
    expectSameBits(after.contacts[j], expected.contacts[j], "contact, changed state");
  const auto kinetic_after = f.kineticEnergyAndPower(y, dydt);
  EXPECT_NE(kinetic_after.kinetic_J, kinetic_before.kinetic_J);  // the phase enters it
  EXPECT_EQ(bitsOf(kinetic_after.kinetic_J), bitsOf(fresh.kineticEnergy(y)));
  EXPECT_EQ(bitsOf(kinetic_after.power_W), bitsOf(fresh.kineticEnergyRate(y, dydt)));

  f.derivatives(0, y, dydt);
  y[f.velocityOffset(2)] = std::nextafter(y[f.velocityOffset(2)], 1.0);
  f.sampleInto(0, y, after);
  const TrajectorySample expected_ulp = fresh.sample(0, y);
  for (std::size_t j = 0; j < after.contacts.size(); ++j)
    expectSameBits(after.contacts[j], expected_ulp.contacts[j], "contact, one ulp away");
}

TEST(StepEndRecord, AFailureAfterTheEvaluationIsNotHidden) {
  const ModelDescription model = test::paperRig();
  DirectFormulation f(model);
  DirectFormulation fresh(model);
  const Eigen::VectorXd y = contactState(f);
  Eigen::VectorXd dydt(f.stateSize());
  f.derivatives(0, y, dydt);
  ASSERT_TRUE(f.failElement("contact1"));
  ASSERT_TRUE(fresh.failElement("contact1"));
  TrajectorySample s;
  f.sampleInto(0, y, s);
  // A failed contact applies no force (its kinematics are still reported).
  EXPECT_EQ(s.contacts[0].normal_force_N, 0);
  EXPECT_EQ(s.contacts[0].friction_force_N, 0);
  const TrajectorySample expected = fresh.sample(0, y);
  for (std::size_t j = 0; j < s.contacts.size(); ++j)
    expectSameBits(s.contacts[j], expected.contacts[j], "contact after a failure");
}

}  // namespace
}  // namespace rotordrop
