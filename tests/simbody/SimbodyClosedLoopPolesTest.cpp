// The closed-loop poles through the Simbody plugin (SimbodyClosedLoopPoles.h)
// against results obtained without it:
//  1. one rigid mass on one controlled AMB (linearised law): per axis the
//     roots of the loop's characteristic polynomial, multiplied out here from
//     its factors, and the amplifier's common-mode pole -1/tau; without
//     integral action the cubic of the PD loop, the integral held (its rate
//     is identically zero, so holding it removes only a zero eigenvalue);
//  2. the shipped compressor on controlled AMBs: the direct engine's
//     linearisation of its own formulation (LevitatedLinearisation.h), with
//     the spin angles and rates held as the plugin holds them, at rest and
//     at the design speed.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "common/ClosedLoopPoleChecks.h"
#include "common/Polynomials.h"
#include "common/OneMassAmbModel.h"
#include "rotordrop/direct/BalancedEigenvalues.h"
#include "rotordrop/direct/ClosedLoopPoles.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/direct/LevitatedLinearisation.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyClosedLoopPoles.h"

namespace rotordrop {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

using test::expectPoles;
using test::Polynomial;
using test::plus;
using test::roots;
using test::times;

// One axis: m s^2 x = ki ic + ks x, the command ic* = -(kp + kI / s + kd s) x
// and the current lag ic = ic* / (1 + tau s). Cleared of fractions:
// (m s^2 - ks) s (1 + tau s) + ki (kd s^2 + kp s + kI) = 0, and without
// integral action (kI = 0) the factor s cancels:
// (m s^2 - ks) (1 + tau s) + ki (kd s + kp) = 0.
// The sum of the two coil currents (common mode), which the force does not
// feel at the equilibrium of the linearised law, has its own pole -1/tau.
std::vector<std::complex<double>> expectedAxisPoles(const test::OneMassAmb& a) {
  const Polynomial mechanics{-a.ks, 0, a.mass_kg}, lag{1, a.tau_amplifier_s};
  Polynomial characteristic;
  if (a.kI > 0)
    characteristic = plus(times(times(mechanics, {0, 1}), lag), {a.ki * a.kI, a.ki * a.kp, a.ki * a.kd});
  else
    characteristic = plus(times(mechanics, lag), {a.ki * a.kp, a.ki * a.kd});
  std::vector<std::complex<double>> poles = roots(characteristic);
  poles.push_back(-1 / a.tau_amplifier_s);
  return poles;
}

ModelDescription oneMass(const test::OneMassAmb& amb) {
  // Gravity along x, so that the equilibrium's integral carries a load (the
  // linearised law's poles do not depend on it).
  return readModelString(test::oneMassAmbModel(amb, 9.81, 0, "", "", 0.01, 1e-3), "one_mass.xml");
}

TEST(SimbodyClosedLoopPoles, RigidMassOnALinearisedAmbHasTheRootsOfItsCharacteristicPolynomial) {
  const test::OneMassAmb amb;
  const SimbodyClosedLoopModel simbody(oneMass(amb));
  // x, y and their rates; per axis the integral and the two coil currents.
  EXPECT_EQ(simbody.stateCount(), 10);
  const auto computed = simbody.poles(314.0);
  EXPECT_EQ(computed.neutral_count, 0);  // the spin is held, not linearised
  // The finite differences' relative error is of order 1e-8 here.
  expectPoles(computed, expectedAxisPoles(amb), 1e-6);
  for (const auto& pole : computed.poles) EXPECT_TRUE(pole.stable);
}

TEST(SimbodyClosedLoopPoles, WithoutIntegralActionTheIntegralIsHeldAndThePdLoopsCubicRemains) {
  test::OneMassAmb amb;
  amb.kI = 0;
  // Without an integral the static load is carried by an offset: no gravity.
  const SimbodyClosedLoopModel simbody(
      readModelString(test::oneMassAmbModel(amb, 0, 0, "", "", 0.01, 1e-3), "pd.xml"));
  EXPECT_EQ(simbody.stateCount(), 8);  // the integrals are not linearised
  const auto computed = simbody.poles(0.0);
  EXPECT_EQ(computed.neutral_count, 0);
  expectPoles(computed, expectedAxisPoles(amb), 1e-6);
}

TEST(SimbodyClosedLoopPoles, TooLittleProportionalGainGivesARightHalfPlanePole) {
  test::OneMassAmb amb;
  amb.kp = 0.5 * amb.ks / amb.ki;  // ki kp - ks = -ks / 2: a negative stiffness
  // The equilibrium of an unstable loop exists (the integral holds it), it
  // just does not attract.
  const auto computed = SimbodyClosedLoopModel(oneMass(amb)).poles(0.0);
  expectPoles(computed, expectedAxisPoles(amb), 1e-6);
  int unstable = 0;
  for (const auto& pole : computed.poles) unstable += pole.stable ? 0 : 1;
  EXPECT_GE(unstable, 2) << "one per axis";
}

// The direct engine's full linearisation with what the plugin's
// linearisation holds removed: the spin angle and rate of every body (the
// rows and columns of held states drop out of A), and the contacts'
// friction states. Those the plugin holds too, but the direct layout does
// not name them, so its model is given frictionless contacts instead: open,
// a contact applies no force with any friction law, and only its bristle
// states (whose own eigenvalues are no pole of the machine) go.

// The two engines reach the same linear closed loop by independent routes
// (Simbody's multibody dynamics of node bodies with the plugin's AMB, and
// the direct formulation's equations). With both matrices balanced before
// the eigenvalues (BalancedEigenvalues.h), the poles agree to 7e-10 of
// |lambda| at either speed, as the open-loop modes of the two do
// (SimbodyModesTest: 3e-10); unbalanced, the eigenvalue iteration alone
// moved them by 1e-5. 1e-6 leaves a margin of a thousand for the
// finite differences on other machines, while a term missing in one of the
// two (a gyroscopic moment, a gain, the sensor's offset from the actuator)
// moves a pole by percents.
TEST(SimbodyClosedLoopPoles, ShippedCompressorOnControlledAmbsHasTheDirectEnginesPoles) {
  const ModelDescription model =
      readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/compressor/drop_controlled_ambs.xml");
  const SimbodyClosedLoopModel simbody(model);
  // (29 nodes x 4 + 2 races x 2) coordinates and their rates, 6 Z states per AMB.
  EXPECT_EQ(simbody.stateCount(), 2 * (29 * 4 + 2 * 2) + 2 * 6);
  const double design_speed = model.rotors.at(0).initial_spin_rad_s;
  ASSERT_GT(design_speed, 0);
  for (const double speed : {0.0, design_speed}) {
    SCOPED_TRACE(std::to_string(speed) + " rad/s");
    const direct::ClosedLoopPoles plugin = simbody.poles(speed);
    const direct::ClosedLoopPoles direct =
        direct::closedLoopPolesWithSpinsHeld(model, speed);
    ASSERT_EQ(plugin.poles.size(), direct.poles.size());
    EXPECT_EQ(plugin.neutral_count, direct.neutral_count);
    // One to one: each direct pole takes the nearest plugin pole not yet taken.
    double largest = 0;
    int unstable = 0;
    const std::vector<direct::PolePair> pairs = direct::matchPoles(direct, plugin);
    ASSERT_EQ(pairs.size(), direct.poles.size());
    for (const direct::PolePair& pair : pairs) {
      const direct::ClosedLoopPole& d = direct.poles[pair.reference];
      largest = std::max(largest, pair.relative_difference);
      EXPECT_LT(pair.relative_difference, 1e-6) << d.natural_frequency_Hz << " Hz, zeta " << d.damping_ratio;
      EXPECT_EQ(plugin.poles[pair.other].stable, d.stable);
      unstable += plugin.poles[pair.other].stable ? 0 : 1;
    }
    EXPECT_EQ(unstable, 0);  // the shipped tuning holds the rotor
    std::printf("%zu poles at %.0f rpm, largest relative difference %.2e\n", plugin.poles.size(),
                speed * 30 / 3.14159265358979323846, largest);
  }
}

}  // namespace
}  // namespace rotordrop
