// The closed-loop poles (ClosedLoopPoles.h) against results derived
// independently of the element code and of the finite differences:
//  1. a rigid mass on one controlled AMB (linearised law, no gravity): per
//     axis the roots of the loop's characteristic polynomial, multiplied out
//     here from its factors, and the amplifier's common-mode pole -1/tau
//     (the sum of the two coil currents, which the force does not feel at
//     zero control current and displacement);
//  2. the nonlinear magnet pair has the poles of its linearisation with
//     ki = 4 k_m i0 / g0^2 and ks = 4 k_m i0^2 / g0^3;
//  3. too little proportional gain (ki kp < ks) leaves a pole in the right
//     half-plane, the real root of the polynomial;
//  4. a flexible rotor on spring-damper bearings: every mode of the
//     assembled M, C, G, K (ModalAnalysis.h, the other formulation) at the
//     design speed is a pole.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/ClosedLoopPoleChecks.h"
#include "common/Polynomials.h"
#include "rotordrop/direct/ClosedLoopPoles.h"
#include "rotordrop/direct/LevitatedLinearSystem.h"
#include "rotordrop/direct/ModalAnalysis.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop {
namespace {

struct Loop {
  double mass_kg = 10;
  double ki = 200, ks = 1e6, i0 = 4;
  double kp = 1e4, kI = 1e5, kd = 6;
  double tau_s = 2e-4;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string oneMassModel(const Loop& l, const std::string& law) {
  return R"(<rotordrop format="1" title="one mass on a controlled AMB">
  <gravity x="0" y="0"/>
  <station name="m" mass=")" + number(l.mass_kg) + R"(" polar_inertia="0.02" shaft_radius="20 mm"/>
  <controlled_magnetic_bearing name="amb" station="m" )" + law + R"( bias_current=")" + number(l.i0) +
         R"(" proportional_gain=")" + number(l.kp) + R"(" integral_gain=")" + number(l.kI) +
         R"(" derivative_gain=")" + number(l.kd) + R"(" current_limit=")" + number(l.i0) +
         R"(" amplifier_time_constant=")" + number(l.tau_s) + R"(" coil_time_constant="5e-3"/>
  <simulation end_time="0.01" output_interval="1e-3"/>
</rotordrop>)";
}

std::string linearisedLaw(const Loop& l) {
  return "law=\"linearised\" current_stiffness=\"" + number(l.ki) + "\" position_stiffness=\"" +
         number(l.ks) + "\"";
}

using test::expectPoles;
using test::Polynomial;
using test::plus;
using test::roots;
using test::times;

// One axis: m s^2 x = ki ic + ks x, the command ic* = -(kp + kI / s + kd s) x
// and the current lag ic = ic* / (1 + tau s). Cleared of fractions:
// (m s^2 - ks) s (1 + tau s) + ki (kd s^2 + kp s + kI) = 0.
std::vector<std::complex<double>> expectedAxisPoles(const Loop& l) {
  const Polynomial mechanics{-l.ks, 0, l.mass_kg}, integrator{0, 1}, lag{1, l.tau_s};
  const Polynomial controller{l.ki * l.kI, l.ki * l.kp, l.ki * l.kd};
  std::vector<std::complex<double>> poles = roots(plus(times(times(mechanics, integrator), lag), controller));
  poles.push_back(-1 / l.tau_s);
  return poles;
}

TEST(ClosedLoopPoles, RigidMassOnALinearisedAmbHasTheRootsOfItsCharacteristicPolynomial) {
  const Loop loop;
  const auto model = readModelString(oneMassModel(loop, linearisedLaw(loop)), "one_mass.xml");
  const auto computed = direct::closedLoopPoles(model, 314.0);
  // x, y, spin angle and rates, three controller states per axis.
  EXPECT_EQ(computed.state_count, 12);
  // The free spin: theta' = w, w' = 0.
  EXPECT_EQ(computed.neutral_count, 2);
  expectPoles(computed, expectedAxisPoles(loop), 1e-6);
  for (const auto& pole : computed.poles) EXPECT_TRUE(pole.stable);
}

TEST(ClosedLoopPoles, NonlinearMagnetPairHasThePolesOfItsLinearisation) {
  Loop loop;
  const double magnet_constant = 4e-6, air_gap_m = 0.5e-3;
  loop.ki = 4 * magnet_constant * loop.i0 / (air_gap_m * air_gap_m);
  loop.ks = 4 * magnet_constant * loop.i0 * loop.i0 / (air_gap_m * air_gap_m * air_gap_m);
  loop.kp = 2 * loop.ks / loop.ki;
  const std::string law = "law=\"nonlinear\" magnet_constant=\"" + number(magnet_constant) +
                          "\" air_gap=\"" + number(air_gap_m) + "\"";
  const auto model = readModelString(oneMassModel(loop, law), "one_mass_nonlinear.xml");
  expectPoles(direct::closedLoopPoles(model, 0.0), expectedAxisPoles(loop), 1e-6);
}

TEST(ClosedLoopPoles, TooLittleProportionalGainLeavesARightHalfPlanePole) {
  Loop loop;
  loop.kp = 0.5 * loop.ks / loop.ki;  // ki kp - ks = -ks / 2: a negative stiffness
  const auto model = readModelString(oneMassModel(loop, linearisedLaw(loop)), "unstable.xml");
  const auto computed = direct::closedLoopPoles(model, 0.0);
  expectPoles(computed, expectedAxisPoles(loop), 1e-6);
  int unstable = 0;
  for (const auto& pole : computed.poles)
    if (pole.eigenvalue_1_s.real() > 0) {
      ++unstable;
      EXPECT_FALSE(pole.stable);
      EXPECT_LT(pole.damping_ratio, 0);
    }
  EXPECT_GE(unstable, 2) << "one per axis";
}

TEST(ClosedLoopPoles, FlexibleRotorOnSpringDamperBearingsHasTheModesOfItsAssembledMatrices) {
  const auto model =
      readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/compressor/compressor_rotor.xml");
  const direct::LevitatedMachine machine = direct::levitatedMachine(model);
  const double speed = machine.design_speed_rad_s;
  ASSERT_GT(speed, 0);
  const auto computed = direct::closedLoopPoles(model, speed);
  int compared = 0;
  for (const auto& mode : direct::modalAnalysis(machine.system, speed)) {
    // The oscillating modes up to 2 kHz; the races on their supports and the
    // bristles add poles of their own, which the rotor's M, C, G, K lack.
    if (mode.rigid_body || !(mode.damped_frequency_Hz > 0) || mode.natural_frequency_Hz > 2000) continue;
    double distance = HUGE_VAL;
    for (const auto& pole : computed.poles)
      distance = std::min(distance, std::abs(pole.eigenvalue_1_s - mode.eigenvalue));
    // The two assemble the same equations by different code; they agree to
    // 6e-10 of |lambda| since the poles' A is balanced before its
    // eigenvalues (BalancedEigenvalues.h; unbalanced, the QR iteration's
    // error left a few 1e-6), while a missing gyroscopic or bearing term
    // moves a pole by percents.
    EXPECT_LT(distance, 1e-8 * std::abs(mode.eigenvalue))
        << "mode at " << mode.natural_frequency_Hz << " Hz, " << direct::toString(mode.whirl);
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

TEST(ClosedLoopPoles, ShippedMachineOnControlledAmbsIsStable) {
  const auto model =
      readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/compressor/drop_controlled_ambs.xml");
  const auto computed = direct::closedLoopPoles(model, model.rotors.at(0).initial_spin_rad_s);
  ASSERT_FALSE(computed.poles.empty());
  for (const auto& pole : computed.poles)
    EXPECT_TRUE(pole.stable) << pole.natural_frequency_Hz << " Hz, zeta " << pole.damping_ratio;
}

}  // namespace
}  // namespace rotordrop
