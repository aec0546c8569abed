#include "rotordrop/simbody/HousingSpringDamper.h"

#include "AxialFrameKinematics.h"

namespace rotordrop {

using namespace SimTK;

HousingSpringDamperImplementation::HousingSpringDamperImplementation(
    const GeneralForceSubsystem& forces, const MobilizedBody& body,
    const Vec3& station_in_body, const MobilizedBody& stator, const Vec3& centre_in_stator,
    const Mat22& stiffness_N_m, const Mat22& damping_N_s_m)
    : FailableForceImplementation(forces),
      body_(body),
      station_in_body_(station_in_body),
      stator_(stator),
      centre_in_stator_(centre_in_stator),
      stiffness_N_m_(stiffness_N_m),
      damping_N_s_m_(damping_N_s_m) {}

Vec2 HousingSpringDamperImplementation::workingForce(const State& state) const {
  const auto frame = detail::axialFrame(detail::BodyMotion(state, stator_), centre_in_stator_);
  const auto motion =
      detail::frameLateralMotion(detail::BodyMotion(state, body_), station_in_body_, frame);
  return -(stiffness_N_m_ * motion.position) - damping_N_s_m_ * motion.velocity;
}

Vec2 HousingSpringDamperImplementation::calcLateralForce(const State& state) const {
  return isFailed(state) ? Vec2(0) : workingForce(state);
}

void HousingSpringDamperImplementation::calcWorkingForce(
    const State& state, Vector_<SpatialVec>& bodyForces) const {
  const detail::BodyMotion stator(state, stator_), body(state, body_);
  const auto frame = detail::axialFrame(stator, centre_in_stator_);
  const auto motion = detail::frameLateralMotion(body, station_in_body_, frame);
  const Vec3 force =
      detail::toGround(frame, -(stiffness_N_m_ * motion.position) - damping_N_s_m_ * motion.velocity);
  detail::applyWithReaction(body, station_in_body_, stator, force, bodyForces);
}

Real HousingSpringDamperImplementation::calcWorkingPotentialEnergy(const State& state) const {
  const auto frame = detail::axialFramePosition(state, stator_, centre_in_stator_);
  const Vec2 r = detail::frameLateralPosition(state, body_, station_in_body_, frame);
  return 0.5 * ~r * (stiffness_N_m_ * r);
}

}  // namespace rotordrop
