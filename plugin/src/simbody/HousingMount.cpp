#include "rotordrop/simbody/HousingMount.h"

#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

HousingSpringDamperImplementation* mountLaw(const GeneralForceSubsystem& forces,
                                            const MobilizedBody& housing,
                                            const Vec3& point_in_housing,
                                            const MountDescription& description) {
  const MountDescription& d = detail::validated(description);
  return new HousingSpringDamperImplementation(
      forces, housing, point_in_housing, housing.getMatterSubsystem().getGround(),
      Vec3(0, 0, d.position_m), Mat22(d.stiffness_N_m, 0, 0, d.stiffness_N_m),
      Mat22(d.damping_N_s_m, 0, 0, d.damping_N_s_m));
}

}  // namespace

HousingMount::HousingMount(GeneralForceSubsystem& forces, const MobilizedBody& housing,
                           const Vec3& point_in_housing, const MountDescription& description)
    : FailableForce(forces, mountLaw(forces, housing, point_in_housing, description)) {}

Vec2 HousingMount::calcForce(const State& state) const {
  return static_cast<const HousingSpringDamperImplementation&>(getImplementation())
      .calcLateralForce(state);
}

}  // namespace rotordrop
