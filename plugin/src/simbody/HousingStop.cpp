#include "rotordrop/simbody/HousingStop.h"

#include <algorithm>

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

class HousingStopImplementation : public FailableForceImplementation {
 public:
  HousingStopImplementation(const GeneralForceSubsystem& forces, const MobilizedBody& race,
                            const MobilizedBody& housing, const Vec3& centre_in_housing,
                            const RaceSupportDescription& support)
      : FailableForceImplementation(forces), race_(race), housing_(housing),
        centre_in_housing_(centre_in_housing), support_(detail::validated(support)) {}

  Vec2 calcForce(const State& state) const {
    if (isFailed(state)) return Vec2(0);
    return workingForce(detail::BodyMotion(state, race_),
                        detail::axialFrame(detail::BodyMotion(state, housing_), centre_in_housing_));
  }

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const detail::BodyMotion race(state, race_), housing(state, housing_);
    const auto frame = detail::axialFrame(housing, centre_in_housing_);
    const Vec3 force = detail::toGround(frame, workingForce(race, frame));
    race.applyForceToBodyPoint(Vec3(0), force, bodyForces);
    if (!housing.isGround())
      housing.applyForceToBodyPoint(housing.stationAtGroundPoint(race.origin()), -force,
                                    bodyForces);
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    const auto frame = detail::axialFramePosition(state, housing_, centre_in_housing_);
    const double e = detail::frameLateralPosition(state, race_, Vec3(0), frame).norm() -
                     support_.stop_clearance_m;
    return e > 0 ? 0.5 * support_.stop_stiffness_N_m * e * e : 0;
  }

 private:
  Vec2 workingForce(const detail::BodyMotion& race, const detail::AxialFrame& frame) const {
    const auto motion = detail::frameLateralMotion(race, Vec3(0), frame);
    const double distance = motion.position.norm();
    const double e = distance - support_.stop_clearance_m;
    if (!(e > 0)) return Vec2(0);
    const Vec2 normal = motion.position / distance;
    const double rate = ~motion.velocity * normal;
    return -std::max(0.0, support_.stop_stiffness_N_m * e + support_.stop_damping_N_s_m * rate) *
           normal;
  }

  MobilizedBody race_;
  MobilizedBody housing_;
  Vec3 centre_in_housing_;
  RaceSupportDescription support_;  // the stop_* fields
};

}  // namespace

HousingStop::HousingStop(GeneralForceSubsystem& forces, const MobilizedBody& race,
                         const MobilizedBody& housing, const Vec3& centre_in_housing,
                         const RaceSupportDescription& support)
    : FailableForce(forces, new HousingStopImplementation(forces, race, housing,
                                                          centre_in_housing, support)) {}

Vec2 HousingStop::calcForce(const State& state) const {
  return static_cast<const HousingStopImplementation&>(getImplementation()).calcForce(state);
}

}  // namespace rotordrop
