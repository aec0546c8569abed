// The unbalanced magnetic pull of an electric machine
// (rotordrop/model/elements/MagneticPull.h), written independently of the
// Simbody element: a force along the rotor station's offset from the stator
// centre, the reaction on the stator's housing point.

#include <cmath>
#include <stdexcept>

#include "StationStatorElement.h"
#include "rotordrop/model/elements/MagneticPull.h"

namespace rotordrop::direct {
namespace {

class MagneticPullElement final : public StationStatorElement {
 public:
  MagneticPullElement(const ElementSetUp& setup, const MagneticPullDescription& d)
      : StationStatorElement(setup, d.name, d.station, d.housing),
        k_N_m_(d.stiffness_N_m),
        gap_m_(d.air_gap_m),
        // The divergence rate sqrt(k/m) of the pull alone at the centre.
        rate_1_s_(std::sqrt(d.stiffness_N_m / setup.bodyMass_kg(body()))) {}

  const char* modelElement() const override { return "magnetic_pull"; }
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    const double e_squared = r[0] * r[0] + r[1] * r[1];
    if (gap_m_ == 0) return -0.5 * k_N_m_ * e_squared;
    // U(e) = -int_0^e k s / (1 - s^2/g^2)^(3/2) ds.
    const double remaining = gapRemaining(e_squared);
    return k_N_m_ * gap_m_ * gap_m_ * (1.0 - 1.0 / std::sqrt(remaining));
  }
  double fastestRate_1_s() const override { return rate_1_s_; }
  /// Linear about the centred rotor: a negative stiffness -k (the gap's
  /// factor is 1 + O(e^2)).
  bool linearBearing(int& body, LinearBearingCoefficients& coefficients) const override {
    body = this->body();
    coefficients = LinearBearingCoefficients::isotropic(-k_N_m_, 0.0);
    return true;
  }

 private:
  void force(const ElementStateView& state, double& fx, double& fy) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    double gain = k_N_m_;
    if (gap_m_ != 0) {
      const double remaining = gapRemaining(r[0] * r[0] + r[1] * r[1]);
      gain = k_N_m_ / (remaining * std::sqrt(remaining));
    }
    fx = gain * r[0];
    fy = gain * r[1];
  }
  /// 1 - e^2/g^2, which must stay positive.
  double gapRemaining(double e_squared) const {
    const double remaining = 1.0 - e_squared / (gap_m_ * gap_m_);
    if (!(remaining > 0))
      throw std::runtime_error("direct formulation: magnetic pull '" + name() +
                               "': the rotor reached the air gap (the pull is unbounded there)");
    return remaining;
  }

  double k_N_m_, gap_m_;
  double rate_1_s_;
};

}  // namespace

std::unique_ptr<DirectElement> makeMagneticPull(const ElementSetUp& setup,
                                                const MagneticPullDescription& description) {
  return std::make_unique<MagneticPullElement>(setup, description);
}

}  // namespace rotordrop::direct
