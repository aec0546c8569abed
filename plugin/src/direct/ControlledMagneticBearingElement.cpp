// An active magnetic bearing as the controlled actuator it is: an opposed
// magnet pair per lateral axis at the actuator station, a position sensor at
// the sensor station, a PID or transfer-function controller
// (TransferFunctionController.h) and an amplifier whose coil currents
// lag the command (at most at the slew rate limit); a failure is a power loss
// of one or both axes, after which their coil currents decay with L/R and the
// force with them, or a sensor or amplifier fault (AmbFaultState.h)
// (docs/theory.md, "Controlled magnetic bearing"; the Simbody twin is
// ControlledMagneticBearing.cpp).

#include <algorithm>
#include <cmath>

#include "DirectElementFactory.h"
#include "rotordrop/model/AmbFaultState.h"
#include "rotordrop/model/TransferFunctionController.h"

namespace rotordrop::direct {
namespace {

class ControlledMagneticBearingElement final : public DirectElement {
 public:
  // Internal states per axis a (x: 0, y: 1), all in units of the bias
  // current i0 so that the integrators resolve them on one scale; with c
  // controller states per axis (the PID: 1; a transfer function: its n)
  // and p = c + 2:
  //   pa + 0 ... pa + c - 1: the controller's states; the PID's is the
  //     integral term I / i0, I = ki_ctrl * integral of the sensed x
  //   pa + c: (i+ - i0) / i0, the coil that pulls towards +x (+y)
  //   pa + c + 1: (i- - i0) / i0, the opposed coil
  static constexpr int kMaxStatesPerAxis = kMaxTransferFunctionOrder + 2;

  ControlledMagneticBearingElement(const ElementSetUp& setup,
                                   const ControlledMagneticBearingDescription& m)
      : DirectElement(m.name),
        actuator_(setup.station(m.station, m.name)),
        sensor_(setup.station(m.sensor_station, m.name)),
        actuator_stator_(setup.housingPoint(m.housing, setup.model().stations[actuator_].position_m)),
        sensor_stator_(setup.housingPoint(m.housing, setup.model().stations[sensor_].position_m)),
        law_(m.law),
        ki_N_A_(m.current_stiffness_N_A),
        ks_N_m_(m.position_stiffness_N_m),
        km_(m.magnet_constant_N_m2_A2),
        i0_A_(m.bias_current_A),
        g0_m_(m.air_gap_m),
        kp_(m.proportional_gain_A_m),
        ki_ctrl_(m.integral_gain_A_m_s),
        kd_(m.derivative_gain_A_s_m),
        i_max_A_(m.current_limit_A),
        tau_amplifier_s_(m.amplifier_time_constant_s),
        tau_coil_s_(m.coil_time_constant_s),
        slew_rate_limit_A_s_(m.slew_rate_limit_A_s),
        transfer_function_(m.controller == AmbController::TransferFunction),
        controller_(transfer_function_ ? TransferFunctionController(m.numerator, m.denominator, m.bias_current_A,
                                                                    1 / m.amplifier_time_constant_s)
                                       : TransferFunctionController()),
        controller_states_(transfer_function_ ? controller_.stateCount() : 1),
        states_per_axis_(controller_states_ + 2) {
    // The fastest of the closed loop's own rates: the current lag, the coil
    // decay, and the levitated mass's oscillator on the loop stiffness (a
    // transfer function: on its feedthrough, and its own poles, which lie
    // within twice its rate).
    const double mass_kg = setup.bodyMass_kg(actuator_);
    if (transfer_function_)
      rate_1_s_ = std::max({1 / tau_amplifier_s_, 1 / tau_coil_s_, 2 * controller_.rate_1_s(),
                            oscillatorRate_1_s(std::abs(ki_N_A_ * controller_.feedthrough() - ks_N_m_),
                                               0.0, mass_kg)});
    else
      rate_1_s_ = std::max({1 / tau_amplifier_s_, 1 / tau_coil_s_,
                            oscillatorRate_1_s(std::abs(ki_N_A_ * kp_ - ks_N_m_), ki_N_A_ * kd_,
                                               mass_kg)});
  }

  const char* modelElement() const override { return "controlled_magnetic_bearing"; }
  bool actsWhenFailed() const override { return true; }
  // Failed (the formulation's flag) once both axes lost power, as before
  // the fault modes; the faults themselves act in evaluate().
  void fail(const FailureEvent& failure, const ElementStateView& state) override {
    const Eigen::Vector4d sensor = state.relativeToStator(sensor_, sensor_stator_);
    fault_.apply(failure, {sensor[0], sensor[1]});
    if (fault_.powerLost()) setFailed();
  }
  int internalStateCount() const override { return 2 * states_per_axis_; }
  void internalStateScales(double /*length_m*/, double* scales) const override {
    std::fill(scales, scales + internalStateCount(), 1.0);
  }
  bool internalStateInEquilibrium(int i) const override {
    // Without integral action the PID's integral state never moves; a
    // transfer function's states all settle (the reader refuses a common
    // factor s, the one that would leave a state without equilibrium).
    return transfer_function_ || i % states_per_axis_ != 0 || ki_ctrl_ > 0;
  }

  void addForces(const ElementStateView& state, const ElementForceView& forces) const override {
    const Evaluation e = evaluate(state);
    forces.addBodyForce(actuator_, e.force[0], e.force[1], 0.0);
    if (actuator_stator_.housing >= 0)
      forces.addHousingForce(actuator_stator_, -e.force[0], -e.force[1]);
    const Eigen::Index z = internalStateOffset();
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < states_per_axis_; ++i)
        forces.setRate(z + states_per_axis_ * a + i, e.rate[a][i]);
  }
  // An actively controlled magnet stores no potential energy a drop could
  // return: its force is what the amplifier drives.
  double potentialEnergy(const ElementStateView& /*state*/) const override { return 0; }
  void actedOnBodies(std::vector<int>& bodies) const override { bodies.push_back(actuator_); }
  double fastestRate_1_s() const override { return rate_1_s_; }

  // One loop per axis, broken at the controller's output (LoopStabilityMargins.h).
  int controlLoopCount() const override { return 2; }
  const char* controlLoopName(int loop) const override { return loop == 0 ? "x" : "y"; }
  double controlLoopScale(int /*loop*/) const override { return i0_A_; }
  double controlLoopOutput(const ElementStateView& state, int loop) const override {
    // evaluate()'s command before the injection and the limit.
    const Eigen::Vector4d sensor = state.relativeToStator(sensor_, sensor_stator_);
    const AmbAxisFault& fault = fault_.axis[loop];
    double controller[kMaxStatesPerAxis];
    controllerStates(state, loop, controller);
    return command_A(fault.sensed_m(sensor[loop]), fault.sensedRate_m_s(sensor[2 + loop]), controller);
  }
  void setControlLoopInjection(int loop, double value_A) override { injection_A_[loop] = value_A; }

  void declareChannels(std::vector<OutputChannel>& channels) const override {
    for (const char* quantity : {"force_x", "force_y"}) channels.push_back({name(), quantity, "N"});
    for (const char* quantity : {"control_current_x", "control_current_y"})
      channels.push_back({name(), quantity, "A"});
    for (const char* quantity : {"sensed_x", "sensed_y"}) channels.push_back({name(), quantity, "m"});
  }
  void writeChannels(const ElementStateView& state, double* out) const override {
    const Evaluation e = evaluate(state);
    for (int a = 0; a < 2; ++a) {
      out[a] = e.force[a];
      out[2 + a] = e.control_current_A[a];
      out[4 + a] = e.sensed_m[a];
    }
  }

 private:
  struct Evaluation {
    double force[2];
    double control_current_A[2];
    double sensed_m[2];
    double rate[2][kMaxStatesPerAxis];
  };

  /// The controller's states of axis a, scaled (the PID: I / i0).
  void controllerStates(const ElementStateView& state, int a, double* out) const {
    const Eigen::Index first = internalStateOffset() + states_per_axis_ * a;
    for (int i = 0; i < controller_states_; ++i) out[i] = state.at(first + i);
  }

  Evaluation evaluate(const ElementStateView& state) const {
    Evaluation e{};
    const Eigen::Vector4d actuator = state.relativeToStator(actuator_, actuator_stator_);
    const Eigen::Vector4d sensor = state.relativeToStator(sensor_, sensor_stator_);
    const Eigen::Index z = internalStateOffset();
    for (int a = 0; a < 2; ++a) {
      double controller[kMaxStatesPerAxis];
      controllerStates(state, a, controller);
      const Eigen::Index coils = z + states_per_axis_ * a + controller_states_;
      const double i_plus = i0_A_ * (1 + state.at(coils));
      const double i_minus = i0_A_ * (1 + state.at(coils + 1));
      double* rate = e.rate[a];
      double* coil_rate = rate + controller_states_;
      const AmbAxisFault& fault = fault_.axis[a];
      // What the controller sees: the sensor's reading, faulty or not.
      const double xs = fault.sensed_m(sensor[a]), vs = fault.sensedRate_m_s(sensor[2 + a]);
      if (!fault.power_lost && !failed()) {
        const double i_max = fault.currentLimit_A(i_max_A_);
        const double command = std::clamp(command_A(xs, vs, controller) + injection_A_[a], -i_max, i_max);
        if (transfer_function_) controller_.rates(controller, xs, rate);
        else rate[0] = ki_ctrl_ * xs / i0_A_;
        coil_rate[0] = slewLimited(((i0_A_ + command) - i_plus) / (tau_amplifier_s_ * i0_A_));
        coil_rate[1] = slewLimited(((i0_A_ - command) - i_minus) / (tau_amplifier_s_ * i0_A_));
      } else {
        // Power loss: the amplifier drives nothing, each coil discharges
        // through its resistance, and the controller (its processor
        // unpowered) holds its states: the PID's integral, a transfer
        // function's n states.
        for (int i = 0; i < controller_states_; ++i) rate[i] = 0;
        coil_rate[0] = -i_plus / (tau_coil_s_ * i0_A_);
        coil_rate[1] = -i_minus / (tau_coil_s_ * i0_A_);
      }
      e.control_current_A[a] = 0.5 * (i_plus - i_minus);
      e.sensed_m[a] = xs;
      e.force[a] = magnetForce(actuator[a], i_plus, i_minus);
    }
    return e;
  }

  /// The controller's current command [A] from its reading xs, the
  /// reading's rate vs and its states: the PID's, or u = -C(s) xs.
  double command_A(double xs, double vs, const double* controller) const {
    if (transfer_function_) return -controller_.output(controller, xs);
    return -(kp_ * xs + controller[0] * i0_A_ + kd_ * vs);
  }

  /// A coil's rate (in units of i0 per second) within the amplifier's slew
  /// rate limit, if it has one.
  double slewLimited(double rate_i0_s) const {
    if (!(slew_rate_limit_A_s_ > 0)) return rate_i0_s;
    const double limit = slew_rate_limit_A_s_ / i0_A_;
    return std::clamp(rate_i0_s, -limit, limit);
  }

  /// The pair's force on the rotor along one axis at displacement x (towards
  /// the + magnet) with coil currents i+ and i-.
  double magnetForce(double x, double i_plus, double i_minus) const {
    if (law_ == AmbForceLaw::Linearised) {
      // ki and ks scale with the bias current (ki ~ i_b, ks ~ i_b^2), which
      // decays with the control current after a power loss.
      const double bias = 0.5 * (i_plus + i_minus) / i0_A_;
      return ki_N_A_ * bias * 0.5 * (i_plus - i_minus) + ks_N_m_ * bias * bias * x;
    }
    // A gap never closes in a drop (the touchdown clearance is smaller than
    // g0); the floor keeps a wild trial step of the integrator finite.
    const double floor = 1e-3 * g0_m_;
    const double gap_plus = std::max(g0_m_ - x, floor), gap_minus = std::max(g0_m_ + x, floor);
    return km_ * (i_plus * i_plus / (gap_plus * gap_plus) - i_minus * i_minus / (gap_minus * gap_minus));
  }

  int actuator_, sensor_;
  HousingPoint actuator_stator_, sensor_stator_;
  AmbForceLaw law_;
  double ki_N_A_, ks_N_m_, km_, i0_A_, g0_m_;
  double kp_, ki_ctrl_, kd_, i_max_A_;
  double tau_amplifier_s_, tau_coil_s_;
  double slew_rate_limit_A_s_;  // 0: none
  bool transfer_function_;
  TransferFunctionController controller_;
  int controller_states_, states_per_axis_;
  double rate_1_s_ = 0;
  AmbFaultState fault_;
  // The linearisation's command injection per axis [A]; zero in simulation.
  double injection_A_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<DirectElement> makeControlledMagneticBearing(
    const ElementSetUp& setup, const ControlledMagneticBearingDescription& bearing) {
  return std::make_unique<ControlledMagneticBearingElement>(setup, bearing);
}

}  // namespace rotordrop::direct
