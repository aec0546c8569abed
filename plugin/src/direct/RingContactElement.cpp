#include "RingContactElement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "DirectElementFactory.h"
#include "rotordrop/model/StepSizeBound.h"

namespace rotordrop::direct {
namespace {

// Below this centre distance the contact normal is undefined; the gap is
// then open by (almost) the whole clearance, so no force depends on the
// choice, and we take the gravity-free convention n = +x.
constexpr double kCoincidentCentres_m = 1e-15;

double saturate(double value, double limit) { return std::min(limit, std::max(-limit, value)); }

}  // namespace

RingContactElement::RingContactElement(const ElementSetUp& setup, const RingContactDescription& c)
    : DirectElement(c.name),
      shaft_(setup.station(c.station, c.name)),
      ring_(c.race.empty() ? -1 : setup.race(c.race, c.name, "contact")),
      clearance_m_(c.radial_clearance_m),
      shaft_radius_m_(setup.model().stations[shaft_].shaft_radius_m),
      normal_law_(c.normal_law),
      kc_(c.contact_stiffness),
      exponent_(c.normal_law == NormalForceLaw::LinearSpringDamper ? 1.0 : c.hertz_exponent),
      cc_(c.contact_damping_N_s_m),
      alpha_(c.hunt_crossley_damping_s_m),
      friction_law_(c.friction_law),
      stick_slip_(c.friction_law == FrictionLaw::ElasticStickSlip),
      mu_s_(c.static_friction),
      mu_d_(c.kinetic_friction),
      kt_(c.stick_stiffness_N_m),
      ct_(c.stick_damping_N_s_m),
      tau_s_(c.slip_transition_time_s),
      v_stribeck_(c.stribeck_velocity_m_s) {
  if (ring_ < 0) fixed_ring_ = setup.housingPoint(c.housing, setup.model().stations[shaft_].position_m);
  if (stick_slip_ && (!(kt_ > 0) || !(ct_ > 0) || !(tau_s_ > 0)))
    throw std::invalid_argument("direct formulation: stick-slip contact '" + c.name +
                                "' needs positive stick stiffness, damping and transition time");
  const double period = contactPeriod(setup.model(), c);
  if (std::isfinite(period)) rate_1_s_ = 2 * M_PI / period;
}

Eigen::Vector2d RingContactElement::relativeCentre(const ElementStateView& state) const {
  double rx = state.x(shaft_), ry = state.y(shaft_);
  if (ring_ >= 0) {
    rx -= state.x(ring_);
    ry -= state.y(ring_);
  } else if (fixed_ring_.housing >= 0) {
    const Eigen::Vector4d ring = state.housingPointMotion(fixed_ring_);
    rx -= ring[0];
    ry -= ring[1];
  }
  return {rx, ry};
}

double RingContactElement::penetration(const ElementStateView& state) const {
  const Eigen::Vector2d r = relativeCentre(state);
  return std::hypot(r[0], r[1]) - clearance_m_;
}

ContactEvaluation RingContactElement::evaluate(const ElementStateView& state) const {
  ContactEvaluation out;
  const Eigen::Vector2d r = relativeCentre(state);
  const double rx = r[0], ry = r[1];
  double vx = state.vx(shaft_), vy = state.vy(shaft_);
  const double shaft_spin = state.spin(shaft_);
  double ring_spin = 0;
  if (ring_ >= 0) {
    vx -= state.vx(ring_);
    vy -= state.vy(ring_);
    ring_spin = state.spin(ring_);
  } else if (fixed_ring_.housing >= 0) {
    const Eigen::Vector4d ring = state.housingPointMotion(fixed_ring_);
    vx -= ring[2];
    vy -= ring[3];
  }
  const double d = std::hypot(rx, ry);
  double nx = 1, ny = 0;
  if (d > kCoincidentCentres_m) {
    nx = rx / d;
    ny = ry / d;
  }
  const double tx = -ny, ty = nx;
  const double delta = d - clearance_m_;
  const double delta_rate = nx * vx + ny * vy;
  out.penetration_m = delta;
  out.penetration_rate_m_s = delta_rate;
  out.normal_x = nx;
  out.normal_y = ny;
  out.shaft_arm_m = shaft_radius_m_ - 0.5 * delta;
  out.ring_arm_m = shaft_radius_m_ + clearance_m_ + 0.5 * delta;
  out.slip_velocity_m_s =
      tx * vx + ty * vy + shaft_spin * out.shaft_arm_m - ring_spin * out.ring_arm_m;
  if (failed()) return out;  // no force, states frozen (rates zero)

  double normal = 0;
  if (delta > 0) {
    switch (normal_law_) {
      case NormalForceLaw::LinearSpringDamper:
        normal = kc_ * delta + cc_ * delta_rate;
        break;
      case NormalForceLaw::HertzViscous:
        normal = kc_ * std::pow(delta, exponent_) + cc_ * delta_rate;
        break;
      case NormalForceLaw::HertzHuntCrossley:
        normal = kc_ * std::pow(delta, exponent_) * (1.0 + 1.5 * alpha_ * delta_rate);
        break;
    }
    normal = std::max(0.0, normal);
  }
  out.normal_force_N = normal;

  const double v = out.slip_velocity_m_s;
  switch (friction_law_) {
    case FrictionLaw::None:
      break;
    case FrictionLaw::Stribeck: {
      const double ratio = v / v_stribeck_;
      out.friction_force_N = -normal * std::tanh(4.0 * ratio) *
                             (mu_d_ + (mu_s_ - mu_d_) * std::exp(-ratio * ratio));
      break;
    }
    case FrictionLaw::ElasticStickSlip: {
      const Eigen::Index z = internalStateOffset();
      const double s = state.at(z), sigma = state.at(z + 1);
      const double mu_eff = mu_s_ - (mu_s_ - mu_d_) * sigma;
      const double limit = mu_eff * normal;
      const double demand = kt_ * s + ct_ * v;
      const double transmitted = saturate(demand, limit);
      out.friction_force_N = -transmitted;
      out.bristle_rate_m_s = (transmitted - kt_ * s) / ct_;
      const double sigma_target = std::abs(demand) > limit ? 1.0 : 0.0;
      out.sliding_rate_1_s = (sigma_target - sigma) / tau_s_;
      break;
    }
  }
  return out;
}

void RingContactElement::addForces(const ElementStateView& state,
                                   const ElementForceView& forces) const {
  const ContactEvaluation e = evaluate(state);
  last_sample_ = {e.penetration_m, e.normal_force_N, e.friction_force_N, e.slip_velocity_m_s};
  if (stick_slip_) {
    forces.setRate(internalStateOffset(), e.bristle_rate_m_s);
    forces.setRate(internalStateOffset() + 1, e.sliding_rate_1_s);
  }
  const double tx = -e.normal_y, ty = e.normal_x;
  // Force on the shaft at the contact point: -N n + F_t t; torque a_s F_t.
  const double fx = -e.normal_force_N * e.normal_x + e.friction_force_N * tx;
  const double fy = -e.normal_force_N * e.normal_y + e.friction_force_N * ty;
  forces.addBodyForce(shaft_, fx, fy, e.shaft_arm_m * e.friction_force_N);
  if (ring_ >= 0) forces.addBodyForce(ring_, -fx, -fy, -e.ring_arm_m * e.friction_force_N);
  // A casing has no spin: the friction torque on a fixed ring goes to the ground.
  else if (fixed_ring_.housing >= 0) forces.addHousingForce(fixed_ring_, -fx, -fy);
}

double RingContactElement::potentialEnergy(const ElementStateView& state) const {
  const ContactEvaluation e = evaluate(state);
  double energy_J = 0;
  if (e.penetration_m > 0) energy_J += kc_ * std::pow(e.penetration_m, exponent_ + 1) / (exponent_ + 1);
  if (stick_slip_) {
    const double s = state.at(internalStateOffset());
    energy_J += 0.5 * kt_ * s * s;
  }
  return energy_J;
}

void RingContactElement::internalStateScales(double length_m, double* scales) const {
  scales[0] = length_m;  // bristle deflection
  scales[1] = 1.0;       // sliding state
}

void RingContactElement::actedOnBodies(std::vector<int>& bodies) const {
  bodies.push_back(shaft_);
  if (ring_ >= 0) bodies.push_back(ring_);
}

}  // namespace rotordrop::direct

namespace rotordrop::direct {

std::unique_ptr<RingContactElement> makeRingContact(const ElementSetUp& setup,
                                                    const RingContactDescription& contact) {
  return std::make_unique<RingContactElement>(setup, contact);
}

namespace {

/// The contact's dissipation channels (simulation dissipation_channels): no
/// force of its own; it shares the contact's name, so the failure that
/// removes the contact zeroes it too.
class RingContactDissipation final : public DirectElement {
 public:
  explicit RingContactDissipation(const RingContactElement& contact)
      : DirectElement(contact.name()), contact_(contact) {}
  const char* modelElement() const override { return "ring_contact"; }
  void addForces(const ElementStateView&, const ElementForceView&) const override {}
  double potentialEnergy(const ElementStateView&) const override { return 0; }
  void actedOnBodies(std::vector<int>&) const override {}
  void declareChannels(std::vector<OutputChannel>& channels) const override {
    channels.push_back({name(), "friction_power", "W"});
    channels.push_back({name(), "normal_force", "N"});
  }
  void writeChannels(const ElementStateView& state, double* out) const override {
    const ContactEvaluation e = contact_.evaluate(state);
    out[0] = std::abs(e.friction_force_N * e.slip_velocity_m_s);
    out[1] = e.normal_force_N;
  }

 private:
  const RingContactElement& contact_;
};

}  // namespace

std::unique_ptr<DirectElement> makeRingContactDissipation(const RingContactElement& contact) {
  return std::make_unique<RingContactDissipation>(contact);
}

}  // namespace rotordrop::direct
