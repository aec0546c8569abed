#include "rotordrop/simbody/RaceSupport.h"

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"
#include "rotordrop/model/SpinSign.h"

namespace rotordrop {

using namespace SimTK;

namespace {

class RaceSupportImplementation : public FailableForceImplementation {
 public:
  RaceSupportImplementation(const GeneralForceSubsystem& forces, const MobilizedBody& race,
                            const MobilizedBody& housing, const Vec3& centre_in_housing,
                            const RaceSupportDescription& d)
      : FailableForceImplementation(forces), race_(race), housing_(housing),
        centre_in_housing_(centre_in_housing), d_(detail::validated(d)) {}

  RaceSupport::Load calcLoad(const State& state) const {
    if (isFailed(state)) return {};
    const detail::BodyMotion race(state, race_);
    const auto frame = detail::axialFrame(detail::BodyMotion(state, housing_), centre_in_housing_);
    const WorkingLoad load = workingLoad(race, frame);
    return {load.support, load.torque, load.spin};
  }

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const detail::BodyMotion race(state, race_), housing(state, housing_);
    const auto frame = detail::axialFrame(housing, centre_in_housing_);
    [[maybe_unused]] const auto [support, torque, spin] = workingLoad(race, frame);
    const Vec3 axis = frame.axis();
    const Vec3 force = detail::toGround(frame, support);
    race.applyForceToBodyPoint(Vec3(0), force, bodyForces);
    race.applyBodyTorque(torque * axis, bodyForces);
    if (!housing.isGround()) {
      housing.applyForceToBodyPoint(housing.stationAtGroundPoint(race.origin()), -force,
                                    bodyForces);
      housing.applyBodyTorque(-torque * axis, bodyForces);
    }
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    const auto frame = detail::axialFramePosition(state, housing_, centre_in_housing_);
    const Vec2 r = detail::frameLateralPosition(state, race_, Vec3(0), frame);
    return 0.5 * d_.stiffness_N_m * r.normSqr();
  }

 private:
  struct WorkingLoad {
    Vec2 support;   // housing x-y
    double torque;  // about the housing's z axis
    double spin;    // the race's, relative to the housing
  };
  // The law, shared by the force and the report.
  WorkingLoad workingLoad(const detail::BodyMotion& race, const detail::AxialFrame& frame) const {
    const auto motion = detail::frameLateralMotion(race, Vec3(0), frame);
    const Vec2 support = -d_.stiffness_N_m * motion.position -
                         d_.damping_N_s_m * motion.velocity;
    const Vec3 axis = frame.axis();
    const double spin = ~(race.angularVelocity() - frame.angular_velocity) * axis;
    const double regularized_sign =
        regularizedSpinSign(spin);
    const double torque = -d_.torsional_damping_N_m_s_rad * spin -
                          d_.drag_coefficient * support.norm() *
                              d_.drag_radius_m * regularized_sign;
    return {support, torque, spin};
  }

  MobilizedBody race_;
  MobilizedBody housing_;
  Vec3 centre_in_housing_;
  RaceSupportDescription d_;
};

}  // namespace

RaceSupport::RaceSupport(GeneralForceSubsystem& forces, const MobilizedBody& race,
                         const Vec3& housing_centre_in_ground,
                         const RaceSupportDescription& description)
    : RaceSupport(forces, race, race.getMatterSubsystem().getGround(), housing_centre_in_ground,
                  description) {}

RaceSupport::RaceSupport(GeneralForceSubsystem& forces, const MobilizedBody& race,
                         const MobilizedBody& housing, const Vec3& centre_in_housing,
                         const RaceSupportDescription& description)
    : FailableForce(forces, new RaceSupportImplementation(forces, race, housing,
                                                          centre_in_housing, description)) {}

RaceSupport::Load RaceSupport::calcLoad(const State& state) const {
  return static_cast<const RaceSupportImplementation&>(getImplementation()).calcLoad(state);
}

}  // namespace rotordrop
