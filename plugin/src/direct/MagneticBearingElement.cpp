// A failed-safe active magnetic bearing as the paper models it: an isotropic
// linear spring-damper between a rotor station and its stator (the ground
// or a housing point).

#include <algorithm>

#include "DirectElementFactory.h"

namespace rotordrop::direct {
namespace {

class MagneticBearingElement final : public PlanarForceElement {
 public:
  MagneticBearingElement(const ElementSetUp& setup, const MagneticBearingDescription& m)
      : PlanarForceElement(m.name),
        body_(setup.station(m.station, m.name)),
        stiffness_N_m_(m.stiffness_N_m),
        damping_N_s_m_(m.damping_N_s_m),
        stator_(setup.housingPoint(m.housing, setup.model().stations[body_].position_m)),
        rate_1_s_(oscillatorRate_1_s(m.stiffness_N_m, m.damping_N_s_m, setup.bodyMass_kg(body_))) {}

  const char* modelElement() const override { return "magnetic_bearing"; }
  void addForces(const ElementStateView& state, const ElementForceView& forces) const override {
    double fx, fy;
    force(state, fx, fy);
    forces.addBodyForce(body_, fx, fy, 0.0);
    if (stator_.housing >= 0) forces.addHousingForce(stator_, -fx, -fy);
  }
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = state.relativeToStator(body_, stator_);
    return 0.5 * stiffness_N_m_ * (r[0] * r[0] + r[1] * r[1]);
  }
  void actedOnBodies(std::vector<int>& bodies) const override { bodies.push_back(body_); }
  double fastestRate_1_s() const override { return rate_1_s_; }
  bool linearBearing(int& body, LinearBearingCoefficients& coefficients) const override {
    body = body_;
    coefficients = LinearBearingCoefficients::isotropic(stiffness_N_m_, damping_N_s_m_);
    return true;
  }

 private:
  /// The force on the rotor station.
  void force(const ElementStateView& state, double& fx, double& fy) const override {
    const Eigen::Vector4d r = state.relativeToStator(body_, stator_);
    fx = -stiffness_N_m_ * r[0] - damping_N_s_m_ * r[2];
    fy = -stiffness_N_m_ * r[1] - damping_N_s_m_ * r[3];
  }

  int body_;
  double stiffness_N_m_, damping_N_s_m_;
  HousingPoint stator_;
  double rate_1_s_;
};

}  // namespace

std::unique_ptr<DirectElement> makeMagneticBearing(const ElementSetUp& setup,
                                                   const MagneticBearingDescription& bearing) {
  return std::make_unique<MagneticBearingElement>(setup, bearing);
}

}  // namespace rotordrop::direct
