#include "rotordrop/simbody/ControlledMagneticBearing.h"

#include <algorithm>

#include "AxialFrameKinematics.h"
#include "rotordrop/model/AmbFaultState.h"
#include "rotordrop/model/TransferFunctionController.h"

namespace rotordrop {

using namespace SimTK;

namespace {

// Per axis the controller's states (the PID: its integral; a transfer
// function: its n), then the two coils, as in the direct element.
constexpr int kMaxStatesPerAxis = kMaxTransferFunctionOrder + 2;

class ControlledMagneticBearingImplementation : public FailableForceImplementation {
 public:
  ControlledMagneticBearingImplementation(const GeneralForceSubsystem& forces,
                                          const MobilizedBody& actuator,
                                          const MobilizedBody& sensor, const MobilizedBody& stator,
                                          const Vec3& actuator_centre, const Vec3& sensor_centre,
                                          const ControlledMagneticBearingDescription& d)
      : FailableForceImplementation(forces), actuator_(actuator), sensor_(sensor),
        stator_(stator), actuator_centre_(actuator_centre), sensor_centre_(sensor_centre),
        d_(d), transfer_function_(d.controller == AmbController::TransferFunction),
        controller_(transfer_function_
                        ? TransferFunctionController(d.numerator, d.denominator, d.bias_current_A,
                                                     1 / d.amplifier_time_constant_s)
                        : TransferFunctionController()),
        controller_states_(transfer_function_ ? controller_.stateCount() : 1),
        states_per_axis_(controller_states_ + 2) {}

  struct Evaluation {
    ControlledMagneticBearing::Report report;
    double rate[2][kMaxStatesPerAxis] = {};
  };

  Evaluation evaluate(const State& state) const {
    return evaluate(state, detail::BodyMotion(state, stator_), detail::BodyPose(state, actuator_));
  }

  Evaluation evaluate(const State& state, const detail::BodyMotion& stator,
                      const detail::BodyPose& actuator) const {
    Evaluation e;
    const auto actuator_frame = detail::axialFrame(stator, actuator_centre_);
    const auto sensor_frame = detail::axialFrame(stator, sensor_centre_);
    const Vec2 x_actuator = detail::frameLateralPosition(actuator, Vec3(0), actuator_frame);
    const auto sensed =
        detail::frameLateralMotion(detail::BodyMotion(state, sensor_), Vec3(0), sensor_frame);
    const Vector& z = state.getZ(subsystemIndex());
    const double i0 = d_.bias_current_A;
    const bool failed = isFailed(state);
    const AmbFaultState& faults = faultState(state);
    for (int a = 0; a < 2; ++a) {
      const int first = z_index_ + states_per_axis_ * a;
      double controller[kMaxStatesPerAxis];
      for (int i = 0; i < controller_states_; ++i) controller[i] = z[first + i];
      const int coils = first + controller_states_;
      const double i_plus = i0 * (1 + z[coils]);
      const double i_minus = i0 * (1 + z[coils + 1]);
      double* rate = e.rate[a];
      double* coil_rate = rate + controller_states_;
      const AmbAxisFault& fault = faults.axis[a];
      // The controller sees the sensor's reading, faulty or not.
      const double xs = fault.sensed_m(sensed.position[a]);
      const double vs = fault.sensedRate_m_s(sensed.velocity[a]);
      if (!failed && !fault.power_lost) {
        const double i_max = fault.currentLimit_A(d_.current_limit_A);
        double command;
        if (transfer_function_) {
          command = std::clamp(-controller_.output(controller, xs), -i_max, i_max);
          controller_.rates(controller, xs, rate);
        } else {
          const double integral = controller[0] * i0;
          command = std::clamp(
              -(d_.proportional_gain_A_m * xs + integral + d_.derivative_gain_A_s_m * vs), -i_max,
              i_max);
          rate[0] = d_.integral_gain_A_m_s * xs / i0;
        }
        coil_rate[0] = slewLimited(((i0 + command) - i_plus) / (d_.amplifier_time_constant_s * i0));
        coil_rate[1] = slewLimited(((i0 - command) - i_minus) / (d_.amplifier_time_constant_s * i0));
      } else {
        // Power loss: the controller's states hold (the PID's integral too).
        for (int i = 0; i < controller_states_; ++i) rate[i] = 0;
        coil_rate[0] = -i_plus / (d_.coil_time_constant_s * i0);
        coil_rate[1] = -i_minus / (d_.coil_time_constant_s * i0);
      }
      e.report.control_current_A[a] = 0.5 * (i_plus - i_minus);
      e.report.sensed_m[a] = xs;
      e.report.force_N[a] = magnetForce(x_actuator[a], i_plus, i_minus);
    }
    return e;
  }

  std::vector<ZIndex> equilibriumStates(const State& state) const {
    std::vector<ZIndex> out;
    const int start = state.getZStart(subsystemIndex());  // in State::getZ()
    // The PID's integral only with integral action (else it never moves);
    // a transfer function's states all settle (the reader refuses the
    // common factor s that would leave one without equilibrium).
    for (int i = 0; i < 2 * states_per_axis_; ++i)
      if (transfer_function_ || i % states_per_axis_ != 0 || d_.integral_gain_A_m_s > 0)
        out.push_back(ZIndex(start + z_index_ + i));
    return out;
  }

 protected:
  // The faults so far (AmbFaultState.h) in a discrete variable beside the
  // failed flag, which is set once both axes lost power (as before the
  // fault modes, and as setFailed() alone still means).
  void applyFailure(State& state, const FailureEvent& failure) const override {
    // A stuck sensor holds the sensor's reading at this instant: its true
    // displacement needs the positions (an earlier handler at this time,
    // a perturbation, may have moved them).
    const System& system = sensor_.getMatterSubsystem().getSystem();
    if (state.getSystemStage() < Stage::Position) system.realize(state, Stage::Position);
    const auto sensor_frame = detail::axialFrame(state, stator_, sensor_centre_);
    const Vec2 sensed = detail::frameLateralPosition(state, sensor_, Vec3(0), sensor_frame);
    AmbFaultState& faults =
        Value<AmbFaultState>::updDowncast(state.updDiscreteVariable(subsystemIndex(), fault_index_)).upd();
    faults.apply(failure, {sensed[0], sensed[1]});
    if (faults.powerLost()) setFailed(state, true);
  }

  void allocateElementState(State& state) const override {
    z_index_ = state.allocateZ(subsystemIndex(), Vector(2 * states_per_axis_, 0.0));
    fault_index_ = state.allocateDiscreteVariable(subsystemIndex(), Stage::Dynamics,
                                                  new Value<AmbFaultState>(AmbFaultState{}));
  }
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    apply(state, bodyForces);
  }
  // A power loss leaves the coils discharging: the force decays with them.
  void calcFailedForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    apply(state, bodyForces);
  }
  // The actively driven magnets store no energy a drop could return.
  Real calcWorkingPotentialEnergy(const State&) const override { return 0; }

 private:
  void apply(const State& state, Vector_<SpatialVec>& bodyForces) const {
    const detail::BodyMotion stator(state, stator_);
    const detail::BodyPose actuator(state, actuator_);
    const Evaluation e = evaluate(state, stator, actuator);
    Vector& zdot = state.updZDot(subsystemIndex());
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < states_per_axis_; ++i)
        zdot[z_index_ + states_per_axis_ * a + i] = e.rate[a][i];
    const auto frame = detail::axialFrame(stator, actuator_centre_);
    const Vec3 force = detail::toGround(frame, e.report.force_N);
    detail::applyWithReaction(actuator, Vec3(0), stator, force, bodyForces);
  }

  const AmbFaultState& faultState(const State& state) const {
    return Value<AmbFaultState>::downcast(state.getDiscreteVariable(subsystemIndex(), fault_index_)).get();
  }

  // A coil's rate (in units of i0 per second) within the slew rate limit.
  double slewLimited(double rate_i0_s) const {
    if (!(d_.slew_rate_limit_A_s > 0)) return rate_i0_s;
    const double limit = d_.slew_rate_limit_A_s / d_.bias_current_A;
    return std::clamp(rate_i0_s, -limit, limit);
  }

  double magnetForce(double x, double i_plus, double i_minus) const {
    if (d_.law == AmbForceLaw::Linearised) {
      const double bias = 0.5 * (i_plus + i_minus) / d_.bias_current_A;
      return d_.current_stiffness_N_A * bias * 0.5 * (i_plus - i_minus) +
             d_.position_stiffness_N_m * bias * bias * x;
    }
    const double g0 = d_.air_gap_m, floor = 1e-3 * g0;
    const double gap_plus = std::max(g0 - x, floor), gap_minus = std::max(g0 + x, floor);
    return d_.magnet_constant_N_m2_A2 *
           (i_plus * i_plus / (gap_plus * gap_plus) - i_minus * i_minus / (gap_minus * gap_minus));
  }

  MobilizedBody actuator_, sensor_, stator_;
  Vec3 actuator_centre_, sensor_centre_;
  ControlledMagneticBearingDescription d_;
  bool transfer_function_;
  TransferFunctionController controller_;
  int controller_states_, states_per_axis_;
  mutable ZIndex z_index_;
  mutable DiscreteVariableIndex fault_index_;
};

}  // namespace

ControlledMagneticBearing::ControlledMagneticBearing(
    GeneralForceSubsystem& forces, const MobilizedBody& actuator_body,
    const MobilizedBody& sensor_body, const MobilizedBody& stator,
    const Vec3& actuator_centre_in_stator, const Vec3& sensor_centre_in_stator,
    const ControlledMagneticBearingDescription& description)
    : FailableForce(forces, new ControlledMagneticBearingImplementation(
                                forces, actuator_body, sensor_body, stator,
                                actuator_centre_in_stator, sensor_centre_in_stator, description)) {}

ControlledMagneticBearing::Report ControlledMagneticBearing::calcReport(const State& state) const {
  return static_cast<const ControlledMagneticBearingImplementation&>(getImplementation())
      .evaluate(state)
      .report;
}

std::vector<ZIndex> ControlledMagneticBearing::equilibriumStates(const State& state) const {
  return static_cast<const ControlledMagneticBearingImplementation&>(getImplementation())
      .equilibriumStates(state);
}

}  // namespace rotordrop
