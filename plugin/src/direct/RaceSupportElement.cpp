// The support of an auxiliary bearing's race: an isotropic lateral
// spring-damper to its stator, a viscous torsional damper and the rolling
// drag mu_brg |F| R sign(w) on the race's spin (docs/theory.md).

#include <cmath>

#include "DirectElementFactory.h"
#include "rotordrop/model/SpinSign.h"

namespace rotordrop::direct {
namespace {

class RaceSupportElement final : public DirectElement {
 public:
  RaceSupportElement(const ElementSetUp& setup, const RaceSupportDescription& s)
      : DirectElement(s.name),
        body_(setup.race(s.race, s.name, "race support")),
        k_(s.stiffness_N_m),
        c_(s.damping_N_s_m),
        ct_(s.torsional_damping_N_m_s_rad),
        drag_coefficient_(s.drag_coefficient),
        drag_radius_m_(s.drag_radius_m) {
    // The drag radius is the description's: the reader derives an absent one
    // from the ring the race forms (theory.md), and a drag without a radius
    // is refused (DescriptionChecks.h), as in the Simbody element.
    const ModelDescription& model = setup.model();
    const int race = body_ - setup.stationCount();
    stator_ = setup.housingPoint(s.housing, model.races[race].position_m);
    rate_1_s_ = oscillatorRate_1_s(k_, c_, model.races[race].mass_kg);
  }

  const char* modelElement() const override { return "race_support"; }
  void addForces(const ElementStateView& state, const ElementForceView& forces) const override {
    double fx, fy, torque;
    force(state, fx, fy, torque);
    if (stator_.housing >= 0) forces.addHousingForce(stator_, -fx, -fy);
    forces.addBodyForce(body_, fx, fy, torque);
  }
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = state.relativeToStator(body_, stator_);
    return 0.5 * k_ * (r[0] * r[0] + r[1] * r[1]);
  }
  void actedOnBodies(std::vector<int>& bodies) const override { bodies.push_back(body_); }
  double fastestRate_1_s() const override { return rate_1_s_; }
  void declareChannels(std::vector<OutputChannel>& channels) const override {
    channels.push_back({name(), "force_x", "N"});
    channels.push_back({name(), "force_y", "N"});
    channels.push_back({name(), "drag_torque", "N m"});
  }
  void writeChannels(const ElementStateView& state, double* out) const override {
    force(state, out[0], out[1], out[2]);
  }
  /// The power its spin torque takes from the race [W] (>= 0: viscous and
  /// rolling drag both oppose the spin).
  double dragPower_W(const ElementStateView& state) const {
    double fx, fy, torque;
    force(state, fx, fy, torque);
    return -torque * state.spin(body_);
  }

 private:
  /// The force on the race and the torque about its spin axis (viscous and
  /// rolling drag together).
  void force(const ElementStateView& state, double& fx, double& fy, double& torque) const {
    const Eigen::Vector4d r = state.relativeToStator(body_, stator_);
    fx = -k_ * r[0] - c_ * r[2];
    fy = -k_ * r[1] - c_ * r[3];
    const double spin = state.spin(body_);
    const double sign = regularizedSpinSign(spin);
    torque = -ct_ * spin - drag_coefficient_ * std::hypot(fx, fy) * drag_radius_m_ * sign;
  }

  int body_;
  double k_, c_, ct_, drag_coefficient_, drag_radius_m_;
  HousingPoint stator_;
  double rate_1_s_ = 0;
};

/// The support's dissipation channel (simulation dissipation_channels):
/// no force of its own; it shares the support's name, so the failure that
/// removes the support zeroes it too.
class RaceSupportDissipation final : public DirectElement {
 public:
  explicit RaceSupportDissipation(const RaceSupportElement& support)
      : DirectElement(support.name()), support_(support) {}
  const char* modelElement() const override { return "race_support"; }
  void addForces(const ElementStateView&, const ElementForceView&) const override {}
  double potentialEnergy(const ElementStateView&) const override { return 0; }
  void actedOnBodies(std::vector<int>&) const override {}
  void declareChannels(std::vector<OutputChannel>& channels) const override {
    channels.push_back({name(), "drag_power", "W"});
  }
  void writeChannels(const ElementStateView& state, double* out) const override {
    out[0] = support_.dragPower_W(state);
  }

 private:
  const RaceSupportElement& support_;
};

}  // namespace

std::unique_ptr<DirectElement> makeRaceSupportDissipation(const DirectElement& support) {
  return std::make_unique<RaceSupportDissipation>(dynamic_cast<const RaceSupportElement&>(support));
}

std::unique_ptr<DirectElement> makeRaceSupport(const ElementSetUp& setup,
                                               const RaceSupportDescription& support) {
  return std::make_unique<RaceSupportElement>(setup, support);
}

}  // namespace rotordrop::direct
