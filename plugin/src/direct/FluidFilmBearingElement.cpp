// A fluid-film (journal) bearing by its eight linear coefficients: the force
// on the rotor is -[K] r - [C] r' with r the station relative to its stator.

#include <algorithm>

#include "StationStatorElement.h"

namespace rotordrop::direct {
namespace {

class FluidFilmBearingElement final : public StationStatorElement {
 public:
  FluidFilmBearingElement(const ElementSetUp& setup, const FluidFilmBearingDescription& f)
      : StationStatorElement(setup, f.name, f.station, f.housing),
        k_{f.kxx_N_m, f.kxy_N_m, f.kyx_N_m, f.kyy_N_m},
        c_{f.cxx_N_s_m, f.cxy_N_s_m, f.cyx_N_s_m, f.cyy_N_s_m},
        rate_1_s_(oscillatorRate_1_s(std::max(f.kxx_N_m, f.kyy_N_m),
                                     std::max(f.cxx_N_s_m, f.cyy_N_s_m), setup.bodyMass_kg(body()))) {}

  const char* modelElement() const override { return "fluid_film_bearing"; }
  /// 1/2 r^T K r, like docs/theory.md (conserved only for symmetric K).
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    const double x = r[0], yy = r[1];
    return 0.5 * (x * (k_[0] * x + k_[1] * yy) + yy * (k_[2] * x + k_[3] * yy));
  }
  double fastestRate_1_s() const override { return rate_1_s_; }
  bool linearBearing(int& body, LinearBearingCoefficients& coefficients) const override {
    body = this->body();
    coefficients = {k_[0], k_[1], k_[2], k_[3], c_[0], c_[1], c_[2], c_[3]};
    return true;
  }

 private:
  /// The force on the rotor station.
  void force(const ElementStateView& state, double& fx, double& fy) const override {
    const Eigen::Vector4d r = relativeMotion(state);
    const double x = r[0], yy = r[1], vx = r[2], vy = r[3];
    fx = -(k_[0] * x + k_[1] * yy) - (c_[0] * vx + c_[1] * vy);
    fy = -(k_[2] * x + k_[3] * yy) - (c_[2] * vx + c_[3] * vy);
  }

  double k_[4], c_[4];  // xx, xy, yx, yy
  double rate_1_s_;
};

}  // namespace

std::unique_ptr<DirectElement> makeFluidFilmBearing(const ElementSetUp& setup,
                                                    const FluidFilmBearingDescription& bearing) {
  return std::make_unique<FluidFilmBearingElement>(setup, bearing);
}

}  // namespace rotordrop::direct
