#pragma once
// The one contract every force element of the direct engine fulfils
// (issue 8, "one element contract instead of per-type loops"; compare ROSS's
// element.py). DirectFormulation owns the bodies, the state layout and the
// accumulators and loops once over its elements; an element only knows its
// law and the bodies / housing points it names (its DOF map). How to add
// one: docs/direct-formulation.md, "Elements".

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rotordrop/direct/RotorLinearModel.h"
#include "rotordrop/trajectory/OutputChannel.h"

namespace rotordrop {
struct FailureEvent;
}

namespace rotordrop::direct {

/// Where the coordinates of the formulation's bodies and housings sit in
/// the state y (DirectFormulation's layout), as plain offsets so that
/// elements read y without knowing the rest of it.
struct StateLayout {
  int body_count = 0;
  int housing_count = 0;
  Eigen::Index housing_offset = 0;

  Eigen::Index positionOffset(int body) const { return 3 * body; }
  Eigen::Index velocityOffset(int body) const { return 3 * (body_count + body); }
  Eigen::Index housingOffset(int h) const { return housing_offset + 4 * h; }
  Eigen::Index housingRateOffset(int h) const { return housing_offset + 4 * housing_count + 4 * h; }
};

/// A point on a housing's axis that an element acts on: the housing
/// (-1: the ground, which does not move) and its axial distance from the
/// housing's mass centre [m].
struct HousingPoint {
  int housing = -1;
  double arm_m = 0;
};

/// A read-only, non-allocating view of one state y through the layout.
class ElementStateView {
 public:
  ElementStateView(const double* y, const StateLayout& layout) : y_(y), layout_(&layout) {}

  double at(Eigen::Index i) const { return y_[i]; }
  double x(int body) const { return y_[layout_->positionOffset(body)]; }
  double y(int body) const { return y_[layout_->positionOffset(body) + 1]; }
  double angle(int body) const { return y_[layout_->positionOffset(body) + 2]; }
  double vx(int body) const { return y_[layout_->velocityOffset(body)]; }
  double vy(int body) const { return y_[layout_->velocityOffset(body) + 1]; }
  double spin(int body) const { return y_[layout_->velocityOffset(body) + 2]; }

  /// (x, y, xdot, ydot) of a housing point (small tilts: x + theta_y a,
  /// y - theta_x a); zero for the ground.
  Eigen::Vector4d housingPointMotion(const HousingPoint& point) const {
    if (point.housing < 0) return Eigen::Vector4d::Zero();
    const Eigen::Index q = layout_->housingOffset(point.housing);
    const Eigen::Index u = layout_->housingRateOffset(point.housing);
    const double a = point.arm_m;
    return {y_[q] + y_[q + 3] * a, y_[q + 1] - y_[q + 2] * a, y_[u] + y_[u + 3] * a,
            y_[u + 1] - y_[u + 2] * a};
  }
  /// (x, y, xdot, ydot) of a body's centre relative to a stator point.
  Eigen::Vector4d relativeToStator(int body, const HousingPoint& stator) const {
    Eigen::Vector4d r(x(body), y(body), vx(body), vy(body));
    if (stator.housing >= 0) r -= housingPointMotion(stator);
    return r;
  }

 private:
  const double* y_;
  const StateLayout* layout_;
};

/// The formulation's preallocated accumulators, seen by an element: the
/// generalized forces (Q_x, Q_y, Q_theta) per body, (F_x, F_y, M_x, M_y)
/// per housing, and dy/dt for the element's own internal states.
class ElementForceView {
 public:
  ElementForceView(double* body_force, double* housing_force, double* dydt)
      : body_(body_force), housing_(housing_force), dydt_(dydt) {}

  void addBodyForce(int body, double fx, double fy, double torque) const {
    double* q = body_ + 3 * body;
    q[0] += fx;
    q[1] += fy;
    q[2] += torque;
  }
  /// A force (fx, fy) on the housing at the point, with its moment about the
  /// mass centre (the virtual work of fx, fy on x + theta_y a, y - theta_x a).
  void addHousingForce(const HousingPoint& point, double fx, double fy) const {
    if (point.housing < 0) return;  // the ground takes it
    double* f = housing_ + 4 * point.housing;
    f[0] += fx;
    f[1] += fy;
    f[2] -= fy * point.arm_m;  // about x: y = y_h - theta_x a
    f[3] += fx * point.arm_m;  // about y: x = x_h + theta_y a
  }
  /// Sets the rate of entry i of y (an element's internal state).
  void setRate(Eigen::Index i, double rate) const { dydt_[i] = rate; }

 private:
  double* body_;
  double* housing_;
  double* dydt_;
};

/// One force element of the direct engine: a named law between the bodies
/// and housing points it names. The formulation handles the failure flag
/// (a failed element is skipped, its internal states frozen, its channels
/// zero), so no element tests it in its own law.
class DirectElement {
 public:
  explicit DirectElement(std::string name) : name_(std::move(name)) {}
  virtual ~DirectElement() = default;

  const std::string& name() const { return name_; }
  /// The model file's element it was read from ("magnetic_bearing", ...).
  virtual const char* modelElement() const = 0;
  /// Whether a FailureEvent may name it (every element of the model can today).
  virtual bool canFail() const { return true; }
  bool failed() const { return failed_; }
  void setFailed() { failed_ = true; }
  /// Applies a failure that names the element. By default the whole
  /// element fails (setFailed), whatever the failure's mode: the reader
  /// lets only a controlled AMB take the other modes and one-axis failures,
  /// and that element overrides this to keep its per-axis fault state
  /// (a stuck sensor reads the state at the failure instant).
  virtual void fail(const FailureEvent& /*failure*/, const ElementStateView& /*state*/) {
    setFailed();
  }
  /// Whether the element keeps acting after it failed (a controlled AMB
  /// whose coil currents decay after a power loss): then the formulation
  /// calls addForces, writeChannels and potentialEnergy as before, and the
  /// element reads failed() and sets its own states' rates. False (the
  /// default): a failed element is skipped, its states frozen, its channels
  /// zero.
  virtual bool actsWhenFailed() const { return false; }

  /// Adds the element's generalized forces at the state (and sets the rates
  /// of its internal states). Must not allocate.
  virtual void addForces(const ElementStateView& state, const ElementForceView& forces) const = 0;
  /// Its potential (elastic) energy at the state [J].
  virtual double potentialEnergy(const ElementStateView& state) const = 0;

  /// Internal states (e.g. a stick-slip contact's bristle deflection and
  /// sliding state): how many, where the formulation put them in y, and the
  /// absolute scale of each for the adaptive integrators.
  virtual int internalStateCount() const { return 0; }
  void setInternalStateOffset(Eigen::Index offset) { internal_state_offset_ = offset; }
  Eigen::Index internalStateOffset() const { return internal_state_offset_; }
  virtual void internalStateScales(double /*length_m*/, double* /*scales*/) const {}
  /// Whether internal state i is an unknown of the static equilibrium, with
  /// its rate as the residual (a controller's integral and its coil
  /// currents, so that the rotor starts levitated); false keeps it at zero
  /// there (the default: the contacts' friction states).
  virtual bool internalStateInEquilibrium(int /*i*/) const { return false; }

  /// The formulation bodies the element acts on (its DOF map on the bodies;
  /// housing points are not bodies), e.g. for the modal reduction's static
  /// corrections.
  virtual void actedOnBodies(std::vector<int>& bodies) const = 0;

  /// |lambda| of the element's own fastest linear oscillator [1/s] (0 if it
  /// has none): what bounds an explicit method's stable step.
  virtual double fastestRate_1_s() const { return 0; }
  /// An element linear in one body's lateral motion about the centred state
  /// (a bearing): that body and its stiffness and damping coefficients on
  /// the body's x, y, which the linear model (LevitatedLinearSystem.h, the
  /// modal analysis) adds to the rotor's K and C. False for the others.
  virtual bool linearBearing(int& /*body*/, LinearBearingCoefficients& /*coefficients*/) const {
    return false;
  }

  /// Control loops the element closes (a controlled AMB: one per lateral
  /// axis), for the loop-at-a-time linear analysis of `rotordrop modes`
  /// (LoopStabilityMargins.h, docs/modes.md "Stability margins"): how many,
  /// each one's name ("x", "y"), the size of its signal (for the finite
  /// differences), the controller's output u of loop l at a state (its
  /// command before the injection and before any limit [A]), and an
  /// injection d added to that command ahead of the amplifier. d is zero in
  /// every simulation; only the linearisation sets it, to take df/dd.
  virtual int controlLoopCount() const { return 0; }
  virtual const char* controlLoopName(int /*loop*/) const { return ""; }
  virtual double controlLoopScale(int /*loop*/) const { return 1; }
  virtual double controlLoopOutput(const ElementStateView& /*state*/, int /*loop*/) const { return 0; }
  virtual void setControlLoopInjection(int /*loop*/, double /*value*/) {}

  /// Output channels (OutputChannel.h): appends the element's, and writes
  /// their values at the state into out (as many as it declared). Does not
  /// allocate; not called for a failed element (its values are zero).
  virtual void declareChannels(std::vector<OutputChannel>& /*channels*/) const {}
  virtual void writeChannels(const ElementStateView& /*state*/, double* /*out*/) const {}

 private:
  std::string name_;
  bool failed_ = false;
  Eigen::Index internal_state_offset_ = -1;
};

/// An element whose outputs are the planar force (force_x, force_y [N]) it
/// applies to the body or housing it is named after (a bearing on its
/// rotor station, a mount on its housing): the channels are declared and
/// written here, from the same force() its law applies.
class PlanarForceElement : public DirectElement {
 public:
  using DirectElement::DirectElement;
  void declareChannels(std::vector<OutputChannel>& channels) const override {
    channels.push_back({name(), "force_x", "N"});
    channels.push_back({name(), "force_y", "N"});
  }
  void writeChannels(const ElementStateView& state, double* out) const override {
    force(state, out[0], out[1]);
  }

 protected:
  /// The force (fx, fy) the element applies at the state.
  virtual void force(const ElementStateView& state, double& fx, double& fy) const = 0;
};

/// |lambda| of a spring k and damper c on mass m: omega_n when underdamped,
/// the fast real root when overdamped; 0 without mass.
double oscillatorRate_1_s(double stiffness, double damping, double mass_kg);

}  // namespace rotordrop::direct
