// A foundation mount: an isotropic lateral spring-damper between a housing
// point and the ground.

#include <stdexcept>

#include "DirectElementFactory.h"

namespace rotordrop::direct {
namespace {

class MountElement final : public PlanarForceElement {
 public:
  MountElement(const ElementSetUp& setup, const MountDescription& m)
      : PlanarForceElement(m.name),
        point_(setup.housingPoint(m.housing, m.position_m)),
        stiffness_N_m_(m.stiffness_N_m),
        damping_N_s_m_(m.damping_N_s_m) {
    if (point_.housing < 0)
      throw std::invalid_argument("direct formulation: mount '" + m.name + "' names no housing");
  }

  const char* modelElement() const override { return "mount"; }
  void addForces(const ElementStateView& state, const ElementForceView& forces) const override {
    double fx, fy;
    force(state, fx, fy);
    forces.addHousingForce(point_, fx, fy);
  }
  double potentialEnergy(const ElementStateView& state) const override {
    const Eigen::Vector4d r = state.housingPointMotion(point_);
    return 0.5 * stiffness_N_m_ * (r[0] * r[0] + r[1] * r[1]);
  }
  void actedOnBodies(std::vector<int>&) const override {}  // a housing, not a body

 private:
  /// The force on the housing.
  void force(const ElementStateView& state, double& fx, double& fy) const override {
    const Eigen::Vector4d r = state.housingPointMotion(point_);
    fx = -stiffness_N_m_ * r[0] - damping_N_s_m_ * r[2];
    fy = -stiffness_N_m_ * r[1] - damping_N_s_m_ * r[3];
  }

  HousingPoint point_;
  double stiffness_N_m_, damping_N_s_m_;
};

}  // namespace

std::unique_ptr<DirectElement> makeMount(const ElementSetUp& setup, const MountDescription& mount) {
  return std::make_unique<MountElement>(setup, mount);
}

}  // namespace rotordrop::direct
