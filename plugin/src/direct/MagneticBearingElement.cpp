// A failed-safe active magnetic bearing as the paper models it: an isotropic
// linear spring-damper between a rotor station and its stator (the ground
// or a housing point).

#include <algorithm>

#include "StationStatorElement.h"

namespace rotordrop::direct {
namespace {

class MagneticBearingElement final : public StationStatorElement {
 public:
  MagneticBearingElement(const ElementSetUp& setup, const MagneticBearingDescription& m)
      : StationStatorElement(setup, m.name, m.station, m.housing),
        stiffness_N_m_(m.stiffness_N_m),
        damping_N_s_m_(m.damping_N_s_m),
        rate_1_s_(oscillatorRate_1_s(m.stiffness_N_m, m.damping_N_s_m, setup.bodyMass_kg(body()))) {}

  const char* modelElement() const override { return "magnetic_bearing"; }
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    return 0.5 * stiffness_N_m_ * (r[0] * r[0] + r[1] * r[1]);
  }
  double fastestRate_1_s() const override { return rate_1_s_; }
  bool linearBearing(int& body, LinearBearingCoefficients& coefficients) const override {
    body = this->body();
    coefficients = LinearBearingCoefficients::isotropic(stiffness_N_m_, damping_N_s_m_);
    return true;
  }

 private:
  /// The force on the rotor station.
  void force(const ElementStateView& state, double& fx, double& fy) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    fx = -stiffness_N_m_ * r[0] - damping_N_s_m_ * r[2];
    fy = -stiffness_N_m_ * r[1] - damping_N_s_m_ * r[3];
  }

  double stiffness_N_m_, damping_N_s_m_;
  double rate_1_s_;
};

}  // namespace

std::unique_ptr<DirectElement> makeMagneticBearing(const ElementSetUp& setup,
                                                   const MagneticBearingDescription& bearing) {
  return std::make_unique<MagneticBearingElement>(setup, bearing);
}

}  // namespace rotordrop::direct
