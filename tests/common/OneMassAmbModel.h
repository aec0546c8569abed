#pragma once
// One rigid mass on one controlled AMB (linearised law), as model XML: the
// machine of tests/direct/ControlledAmbTest.cpp, with gravity along x and y,
// extra attributes on the bearing (a slew rate limit) and extra elements
// (failures, perturbations), for the fault tests whose closed forms need a
// single mass.

#include <stdexcept>
#include <string>

#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::test {

/// The closed loop: ki kp - ks = 1e6 N/m on 10 kg (50 Hz), ki kd = 1200
/// N s/m, integral zero at kI / kp = 10 1/s; the air gap i0 ki / ks = 0.8 mm.
struct OneMassAmb {
  double mass_kg = 10;
  double ki = 200, ks = 1e6, i0 = 4;
  double kp = 1e4, kI = 1e5, kd = 6;
  double tau_amplifier_s = 2e-4, tau_coil_s = 5e-3;
  double current_limit_A = 4;
};

/// The PID's attributes of a.
inline std::string pidAttributes(const OneMassAmb& a) {
  auto n = [](double v) { return std::to_string(v); };
  return "proportional_gain=\"" + n(a.kp) + "\" integral_gain=\"" + n(a.kI) +
         "\" derivative_gain=\"" + n(a.kd) + "\"";
}

/// The machine with the controller's attributes given (a transfer
/// function's controller=, numerator=, denominator=; or pidAttributes(a)).
inline std::string oneMassAmbModelWithController(const OneMassAmb& a, const std::string& controller,
                                                 double gravity_x, double gravity_y,
                                                 const std::string& bearing_extra,
                                                 const std::string& elements, double end_time_s,
                                                 double interval_s) {
  auto n = [](double v) { return std::to_string(v); };
  return R"(<rotordrop format="1" title="one mass on a controlled AMB">
  <gravity x=")" + n(gravity_x) + R"(" y=")" + n(gravity_y) + R"("/>
  <station name="m" mass=")" + n(a.mass_kg) + R"(" polar_inertia="0.02" shaft_radius="20 mm"/>
  <controlled_magnetic_bearing name="amb" station="m" law="linearised" current_stiffness=")" + n(a.ki) +
         R"(" position_stiffness=")" + n(a.ks) + R"(" bias_current=")" + n(a.i0) + R"(" )" +
         controller + R"( current_limit=")" + n(a.current_limit_A) +
         R"(" amplifier_time_constant=")" + n(a.tau_amplifier_s) + R"(" coil_time_constant=")" +
         n(a.tau_coil_s) + R"(" )" + bearing_extra + R"(/>
  )" + elements + R"(
  <simulation end_time=")" + n(end_time_s) + R"(" output_interval=")" + n(interval_s) +
         R"(" integrator="dormand-prince" accuracy="1e-10"/>
</rotordrop>)";
}

inline std::string oneMassAmbModel(const OneMassAmb& a, double gravity_x, double gravity_y,
                                   const std::string& bearing_extra, const std::string& elements,
                                   double end_time_s, double interval_s) {
  return oneMassAmbModelWithController(a, pidAttributes(a), gravity_x, gravity_y, bearing_extra,
                                       elements, end_time_s, interval_s);
}

/// The value of a channel ("amb.control_current_x") in one sample.
inline double channelValue(const Trajectory& t, std::size_t sample, const std::string& column) {
  const int c = t.channelIndex(column);
  if (c < 0) throw std::runtime_error("no channel " + column);
  return t.samples[sample].channels[static_cast<std::size_t>(c)];
}

/// The first sample at or after time_s.
inline std::size_t firstSampleAt(const Trajectory& t, double time_s) {
  std::size_t k = 0;
  while (k < t.samples.size() && t.samples[k].time_s < time_s - 1e-12) ++k;
  return k;
}

}  // namespace rotordrop::test
