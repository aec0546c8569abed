#include "rotordrop/simbody/HousingSpringDamper.h"

#include "PlanarKinematics.h"

namespace rotordrop {

using namespace SimTK;

HousingSpringDamperImplementation::HousingSpringDamperImplementation(
    const GeneralForceSubsystem& forces, const MobilizedBody& body,
    const Vec3& station_in_body, const Vec3& housing_point_in_ground,
    const Mat22& stiffness_N_m, const Mat22& damping_N_s_m)
    : FailableForceImplementation(forces),
      body_(body),
      station_in_body_(station_in_body),
      housing_point_in_ground_(housing_point_in_ground),
      stiffness_N_m_(stiffness_N_m),
      damping_N_s_m_(damping_N_s_m) {}

Vec2 HousingSpringDamperImplementation::workingForce(const State& state) const {
  const auto motion = detail::planarMotion(state, body_, station_in_body_,
                                           housing_point_in_ground_);
  return -(stiffness_N_m_ * motion.position) - damping_N_s_m_ * motion.velocity;
}

Vec2 HousingSpringDamperImplementation::calcLateralForce(const State& state) const {
  return isFailed(state) ? Vec2(0) : workingForce(state);
}

void HousingSpringDamperImplementation::calcWorkingForce(
    const State& state, Vector_<SpatialVec>& bodyForces) const {
  body_.applyForceToBodyPoint(state, station_in_body_,
                              detail::spatial(workingForce(state)), bodyForces);
}

Real HousingSpringDamperImplementation::calcWorkingPotentialEnergy(const State& state) const {
  const Vec2 r = detail::lateral(body_.findStationLocationInGround(state, station_in_body_) -
                                 housing_point_in_ground_);
  return 0.5 * ~r * (stiffness_N_m_ * r);
}

}  // namespace rotordrop
