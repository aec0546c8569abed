// The transfer-function controller of a controlled AMB (controller=
// "transfer_function", TransferFunctionController.h) and the stuck sensor
// (<failure mode="sensor_stuck">), in both engines, against results derived
// independently of the element code:
//  1. C(s) = (kp s + kI) / s is the PID's law with kd = 0 by another code
//     path (the observable canonical form, not the PID's integral): the
//     same trajectory, nudged off the levitated equilibrium;
//  2. one mass on one AMB with a lead and with a PID with a filtered
//     derivative as C(s): the closed-loop poles (ClosedLoopPoles.h) are the
//     roots of (m s^2 - ks)(1 + tau s) D(s) + ki N(s), multiplied out here,
//     and the amplifier's common-mode pole -1/tau;
//  3. with an integrator (a_0 = 0) the levitated rotor sits at the sensor
//     centre; without one it sags by m g / (ki C(0) - ks);
//  4. a stuck sensor on a PD loop that sags under gravity: the reading
//     holds the sag x_eq, so the command holds ki ic = -(m g + ks x_eq), and
//     a nudge x0 leaves on the open loop's negative stiffness,
//     x = x_eq + x0 cosh(sqrt(ks/m) t);
//  5. the two engines on the shipped compressor rotor with a transfer
//     function in each AMB, a stuck sensor at one and a power loss at the
//     other: they share only the model description.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/CrossEngineChecks.h"
#include "common/ClosedLoopPoleChecks.h"
#include "common/Polynomials.h"
#include "common/OneMassAmbModel.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/direct/ClosedLoopPoles.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

using test::channelValue;
using test::firstSampleAt;
using test::OneMassAmb;
using test::oneMassAmbModelWithController;
using test::pidAttributes;

constexpr double kG = 9.81;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// controller="transfer_function" with the coefficients, highest power first.
std::string transferFunction(const std::vector<double>& numerator, const std::vector<double>& denominator) {
  auto list = [](const std::vector<double>& values) {
    std::string text;
    for (const double v : values) text += (text.empty() ? "" : " ") + number(v);
    return text;
  };
  return "controller=\"transfer_function\" numerator=\"" + list(numerator) + "\" denominator=\"" +
         list(denominator) + "\"";
}

Trajectory run(const std::string& xml, bool simbody) {
  const ModelDescription model = readModelString(xml, "tf.xml");
  return simbody ? simulateWithSimbody(model) : simulateDirect(model);
}

class TransferFunctionAmb : public ::testing::TestWithParam<bool> {};

// 1. Gravity along x, nudged by 2 um at 2 ms (a PI alone leaves the loop
//    without damping: the motion is an oscillation that grows slowly).
TEST_P(TransferFunctionAmb, PiAsATransferFunctionGivesThePidsTrajectory) {
  OneMassAmb a;
  a.kd = 0;
  const std::string nudge = R"(<perturbation time="0.002" body="m" dx="2 um" dy="-1 um"/>)";
  const Trajectory pid =
      run(oneMassAmbModelWithController(a, pidAttributes(a), kG, 0, "", nudge, 0.012, 1e-4), GetParam());
  const Trajectory tf = run(oneMassAmbModelWithController(a, transferFunction({a.kp, a.kI}, {1, 0}), kG,
                                                          0, "", nudge, 0.012, 1e-4),
                            GetParam());
  ASSERT_EQ(pid.samples.size(), tf.samples.size());
  const double i_load = -a.mass_kg * kG / a.ki;
  double largest_x = 0;
  for (std::size_t k = 0; k < pid.samples.size(); ++k) {
    const double time = pid.samples[k].time_s;
    EXPECT_NEAR(tf.samples[k].stations[0].x_m, pid.samples[k].stations[0].x_m, 1e-10 * 2e-6) << time;
    EXPECT_NEAR(tf.samples[k].stations[0].y_m, pid.samples[k].stations[0].y_m, 1e-10 * 2e-6) << time;
    for (const char* column : {"amb.control_current_x", "amb.control_current_y"})
      EXPECT_NEAR(channelValue(tf, k, column), channelValue(pid, k, column), 1e-10 * std::abs(i_load))
          << column << " at " << time;
    largest_x = std::max(largest_x, std::abs(pid.samples[k].stations[0].x_m));
  }
  // The integral carries the load at the start (the rotor at the centre),
  // and the nudge made it move.
  EXPECT_LT(std::abs(tf.samples[0].stations[0].x_m), 1e-12);
  EXPECT_NEAR(channelValue(tf, 0, "amb.control_current_x"), i_load, 1e-9);
  EXPECT_GT(largest_x, 1e-6);
}

// 3. The levitated start: a PID with a filtered derivative (integrator
//    pole) at the centre, a lead (none) sagged by m g / (ki C(0) - ks).
TEST_P(TransferFunctionAmb, LevitatedStartIsCentredWithAnIntegratorAndSagsWithout) {
  const OneMassAmb a;
  const double p = 5000;  // the derivative filter's pole [1/s]
  const std::vector<double> pidf_n{a.kp + a.kd * p, a.kp * p + a.kI, a.kI * p}, pidf_d{1, p, 0};
  const std::vector<double> lead_n{a.kp + a.kd * p, a.kp * p}, lead_d{1, p};
  const double i_load = -a.mass_kg * kG / a.ki;
  {
    const Trajectory t = run(oneMassAmbModelWithController(a, transferFunction(pidf_n, pidf_d), kG, kG,
                                                           "", "", 0.01, 1e-3),
                             GetParam());
    for (const auto& sample : t.samples) {
      EXPECT_LT(std::abs(sample.stations[0].x_m), 1e-10) << sample.time_s;
      EXPECT_LT(std::abs(sample.stations[0].y_m), 1e-10) << sample.time_s;
    }
    EXPECT_NEAR(channelValue(t, t.samples.size() - 1, "amb.control_current_x"), i_load, 1e-7);
  }
  {
    const Trajectory t = run(oneMassAmbModelWithController(a, transferFunction(lead_n, lead_d), kG, 0, "",
                                                           "", 0.01, 1e-3),
                             GetParam());
    // C(0) = kp: m g = (ki kp - ks) x.
    const double sag = a.mass_kg * kG / (a.ki * a.kp - a.ks);
    for (const auto& sample : t.samples) {
      EXPECT_NEAR(sample.stations[0].x_m, sag, 1e-7 * sag) << sample.time_s;
      EXPECT_LT(std::abs(sample.stations[0].y_m), 1e-12) << sample.time_s;
    }
    EXPECT_NEAR(channelValue(t, 0, "amb.control_current_x"), -a.kp * sag, 1e-7);
  }
}

// 4. A PD loop (no integral) under gravity along x sags to x_eq; the x
//    sensor sticks at 10 ms, the mass is nudged by x0 at 10.5 ms.
TEST_P(TransferFunctionAmb, StuckSensorHoldsTheCommandAndTheMassLeavesOnTheNegativeStiffness) {
  OneMassAmb a;
  a.kI = 0;
  const double t_p = 0.0105, x0 = 1e-6;
  const Trajectory t = run(oneMassAmbModelWithController(a, pidAttributes(a), kG, 0, "",
                                                         R"(<failure time="0.01" elements="amb" mode="sensor_stuck" axis="x"/>
  <perturbation time="0.0105" body="m" dx="1 um"/>)",
                                                         0.018, 1e-4),
                           GetParam());
  const double x_eq = a.mass_kg * kG / (a.ki * a.kp - a.ks);
  const double i_eq = -a.kp * x_eq;  // ki i_eq + ks x_eq + m g = 0
  const double lambda = std::sqrt(a.ks / a.mass_kg);
  int checked = 0;
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const double time = t.samples[k].time_s;
    const double x = t.samples[k].stations[0].x_m;
    EXPECT_NEAR(channelValue(t, k, "amb.control_current_x"), i_eq, 1e-6 * std::abs(i_eq)) << time;
    if (time <= t_p) {
      EXPECT_NEAR(x, x_eq, 1e-9 * x_eq) << time;
      continue;
    }
    EXPECT_NEAR(channelValue(t, k, "amb.sensed_x"), x_eq, 1e-9 * x_eq) << "held at " << time;
    const double expected = x_eq + x0 * std::cosh(lambda * (time - t_p));
    EXPECT_NEAR(x, expected, 1e-5 * (expected - x_eq)) << "t - t_p = " << time - t_p;
    ++checked;
  }
  EXPECT_GT(checked, 60);
  // cosh(2.4): the mass left the sag by some 5 x0, which a working sensor
  // would have pulled back.
  EXPECT_GT(t.samples.back().stations[0].x_m - x_eq, 5 * x0);
  // The y axis (healthy, no load) stays at the centre.
  EXPECT_LT(std::abs(t.samples.back().stations[0].y_m), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothEngines, TransferFunctionAmb, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "Simbody" : "Direct";
                         });

using test::expectPoles;
using test::Polynomial;
using test::plus;
using test::roots;
using test::times;

Polynomial ascending(std::vector<double> highest_first) {
  std::reverse(highest_first.begin(), highest_first.end());
  return highest_first;
}

// 2. No gravity (the centred equilibrium, where the linearised law is exact).
TEST(TransferFunctionAmbPoles, ClosedLoopPolesAreTheRootsOfTheLoopsCharacteristicPolynomial) {
  const OneMassAmb a;
  const double p = 5000;
  struct Case {
    const char* name;
    std::vector<double> numerator, denominator;
  };
  const std::vector<Case> cases = {
      {"lead", {a.kp + a.kd * p, a.kp * p}, {1, p}},
      {"pid with filtered derivative", {a.kp + a.kd * p, a.kp * p + a.kI, a.kI * p}, {1, p, 0}},
      // The same PIDF with its coefficients scaled (C(s) unchanged) and a
      // lag pole at 2e4 1/s added: a third order.
      {"pidf with a lag", {2 * (a.kp + a.kd * p), 2 * (a.kp * p + a.kI), 2 * a.kI * p},
       {2 / 2e4, 2 * (1 + p / 2e4), 2 * p, 0}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const ModelDescription model = readModelString(
        oneMassAmbModelWithController(a, transferFunction(c.numerator, c.denominator), 0, 0, "", "",
                                      0.01, 1e-3),
        "tf_poles.xml");
    const direct::ClosedLoopPoles computed = direct::closedLoopPoles(model, 0.0);
    const int n = static_cast<int>(c.denominator.size()) - 1;
    // x, y, spin angle and rates; per axis n controller states and two coils.
    ASSERT_EQ(computed.state_count, 6 + 2 * (n + 2));
    const Polynomial mechanics{-a.ks, 0, a.mass_kg}, lag{1, a.tau_amplifier_s};
    Polynomial characteristic = times(times(mechanics, lag), ascending(c.denominator));
    Polynomial controller = ascending(c.numerator);
    for (double& coefficient : controller) coefficient *= a.ki;
    characteristic = plus(characteristic, controller);
    std::vector<std::complex<double>> expected = roots(characteristic);
    expected.push_back(-1 / a.tau_amplifier_s);  // the coils' common mode
    // Each pole once per axis; the free spin is neutral.
    EXPECT_EQ(computed.neutral_count, 2);
    expectPoles(computed, expected, 1e-6);
    // These designs stabilise the levitated mass.
    for (const auto& pole : computed.poles) EXPECT_TRUE(pole.stable) << pole.eigenvalue_1_s;
  }
}

// 5. The compressor rotor (models/compressor/drop_controlled_ambs.xml) with
//    each AMB's PID as a transfer function with a filtered derivative; at
//    2 ms the non-drive end's y sensor sticks and the drive end loses power.
TEST(TransferFunctionAmbCrossEngine, CompressorWithTransferFunctionsAndAStuckSensorAgreesInBothEngines) {
  ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) +
                                     "/compressor/drop_controlled_ambs.xml");
  const double p = 3e4;  // derivative filter pole [1/s], three times the amplifier's
  for (auto& amb : m.controlled_magnetic_bearings) {
    const double kp = amb.proportional_gain_A_m, kI = amb.integral_gain_A_m_s, kd = amb.derivative_gain_A_s_m;
    amb.controller = AmbController::TransferFunction;
    amb.numerator = {kp + kd * p, kp * p + kI, kI * p};
    amb.denominator = {1, p, 0};
    amb.proportional_gain_A_m = amb.integral_gain_A_m_s = amb.derivative_gain_A_s_m = 0;
  }
  const double t_f = 0.002;
  FailureEvent stuck;
  stuck.time_s = t_f;
  stuck.elements = {"amb_nde"};
  stuck.mode = FailureMode::SensorStuck;
  stuck.axis = FailureAxis::Y;
  FailureEvent power_loss;
  power_loss.time_s = t_f;
  power_loss.elements = {"amb_de"};
  m.failures = {stuck, power_loss};
  m.simulation.end_time_s = t_f + 0.006;

  const Trajectory simbody = simulateWithSimbody(m);
  m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
  const Trajectory direct_run = simulateDirect(m);
  ASSERT_EQ(simbody.samples.size(), direct_run.samples.size());

  const double until = expectStationsAgreeBeforeAnyContact(m, simbody, direct_run, 3e-6);
  EXPECT_GT(until, t_f + 2e-3);
  const double clearance = m.ring_contacts[0].radial_clearance_m;

  const double i0 = m.controlled_magnetic_bearings[0].bias_current_A;
  std::size_t compared = 0;
  for (std::size_t k = 0; k < direct_run.samples.size(); ++k) {
    if (direct_run.samples[k].time_s >= until) break;
    for (const auto& amb : m.controlled_magnetic_bearings)
      for (const char* axis : {"x", "y"}) {
        const std::string current = amb.name + ".control_current_" + axis;
        EXPECT_NEAR(channelValue(simbody, k, current), channelValue(direct_run, k, current), 3e-6 * i0)
            << current << " at " << direct_run.samples[k].time_s;
        const std::string sensed = amb.name + ".sensed_" + axis;
        EXPECT_NEAR(channelValue(simbody, k, sensed), channelValue(direct_run, k, sensed), 3e-6 * clearance)
            << sensed << " at " << direct_run.samples[k].time_s;
      }
    ++compared;
  }
  EXPECT_GT(compared, 40u);
  // The stuck reading holds in both (its value at t_f).
  const std::size_t at_fault = firstSampleAt(direct_run, t_f + 1e-9);
  for (const Trajectory* t : {&simbody, &direct_run}) {
    const double held = channelValue(*t, at_fault, "amb_nde.sensed_y");
    EXPECT_EQ(channelValue(*t, t->samples.size() - 1, "amb_nde.sensed_y"), held);
  }
}

}  // namespace
}  // namespace rotordrop
