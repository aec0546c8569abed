#include "rotordrop/simbody/BallBearing.h"

#include <algorithm>

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"
#include "rotordrop/model/HertzPointContact.h"
#include "rotordrop/model/SpinSign.h"

namespace rotordrop {

using namespace SimTK;

namespace {

class BallBearingImplementation : public FailableForceImplementation {
 public:
  BallBearingImplementation(const GeneralForceSubsystem& forces, const MobilizedBody::Planar& race,
                            const MobilizedBody& housing, const Vec3& centre_in_housing,
                            const BallBearingDescription& d)
      : FailableForceImplementation(forces), race_(race), housing_(housing),
        centre_in_housing_(centre_in_housing), d_(detail::validated(d)),
        contact_constant_N_m1_5_(ballContactConstant_N_m1_5(d_)), cage_ratio_(cageSpinRatio(d_)) {}
  BallBearingImplementation(const GeneralForceSubsystem& forces, const MobilizedBody::Planar& race,
                            const MobilizedBody::Planar& outer_race,
                            const BallBearingDescription& d)
      : FailableForceImplementation(forces), race_(race), housing_(race.getMatterSubsystem().getGround()),
        outer_race_(outer_race), has_outer_race_(true), d_(detail::validated(d)),
        contact_constant_N_m1_5_(ballContactConstant_N_m1_5(d_)), cage_ratio_(cageSpinRatio(d_)) {}

  BallBearing::Load calcLoad(const State& state) const {
    if (isFailed(state)) return {};
    return workingLoad(state, detail::BodyMotion(state, race_), frame(state));
  }

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const detail::BodyMotion race(state, race_);
    const auto frame = this->frame(state);
    const BallBearing::Load load = workingLoad(state, race, frame);
    const Vec3 axis = frame.axis();
    const Vec3 force = detail::toGround(frame, load.force_N);
    race.applyForceToBodyPoint(Vec3(0), force, bodyForces);
    race.applyBodyTorque(load.friction_torque_N_m * axis, bodyForces);
    if (has_outer_race_) {
      // Equal and opposite on the outer race, at its centre (as the direct
      // engine's generalized forces on its x, y and spin).
      outer_race_.applyForceToBodyPoint(state, Vec3(0), -force, bodyForces);
      outer_race_.applyBodyTorque(state, -load.friction_torque_N_m * axis, bodyForces);
    } else if (const detail::BodyPose housing(state, housing_); !housing.isGround()) {
      housing.applyForceToBodyPoint(housing.stationAtGroundPoint(race.origin()), -force, bodyForces);
      housing.applyBodyTorque(-load.friction_torque_N_m * axis, bodyForces);
    }
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    const auto frame = framePosition(state);
    const Vec2 r = detail::frameLateralPosition(state, race_, Vec3(0), frame);
    const double cage = cageAngle(state);
    Real energy = 0;
    for (int j = 0; j < d_.ball_count; ++j) {
      const double delta = ballDeflection(r, cage, j);
      if (delta > 0) energy += 0.4 * contact_constant_N_m1_5_ * std::pow(delta, 2.5);
    }
    return energy;
  }

 private:
  // The reference the balls' approach is measured in: the housing's axial
  // frame, or a frame that moves with the outer race's centre without
  // turning (the races turn about Ground z; the balls' angles are Ground's).
  detail::AxialFrame frame(const State& state) const {
    if (!has_outer_race_) return detail::axialFrame(state, housing_, centre_in_housing_);
    return {Rotation(), outer_race_.getBodyOriginLocation(state),
            outer_race_.getBodyOriginVelocity(state), Vec3(0)};
  }
  detail::AxialFrame framePosition(const State& state) const {
    if (!has_outer_race_) return detail::axialFramePosition(state, housing_, centre_in_housing_);
    return {Rotation(), outer_race_.getBodyOriginLocation(state), Vec3(0), Vec3(0)};
  }
  // Rolling without slip on both races, the cage turns at r_cage of the
  // inner race's angle and 1 - r_cage of the outer race's.
  double cageAngle(const State& state) const {
    const double inner = race_.getOneQ(state, MobilizerQIndex(0));
    if (!has_outer_race_) return cage_ratio_ * inner;
    return cage_ratio_ * inner +
           (1 - cage_ratio_) * outer_race_.getOneQ(state, MobilizerQIndex(0));
  }
  double ballAngle(double cage, int j) const {
    return cage + 2 * Pi * j / d_.ball_count;
  }
  double ballDeflection(const Vec2& r, double cage, int j) const {
    const double psi = ballAngle(cage, j);
    return r[0] * std::cos(psi) + r[1] * std::sin(psi) - 0.5 * d_.radial_clearance_m;
  }

  // The law, shared by the force and the report.
  BallBearing::Load workingLoad(const State& state, const detail::BodyMotion& race,
                                const detail::AxialFrame& frame) const {
    const auto motion = detail::frameLateralMotion(race, Vec3(0), frame);
    const double cage = cageAngle(state);
    BallBearing::Load load;
    for (int j = 0; j < d_.ball_count; ++j) {
      const double delta = ballDeflection(motion.position, cage, j);
      if (!(delta > 0)) continue;
      const double psi = ballAngle(cage, j);
      const Vec2 direction(std::cos(psi), std::sin(psi));
      const double rate = ~motion.velocity * direction;
      const double q = std::max(0.0, contact_constant_N_m1_5_ * std::pow(delta, 1.5) +
                                         d_.ball_damping_N_s_m * rate);
      if (q > 0) ++load.loaded_balls;
      load.max_ball_load_N = std::max(load.max_ball_load_N, q);
      load.force_N -= q * direction;
    }
    const Vec3 axis = frame.axis();
    const Vec3 reference_angular_velocity =
        has_outer_race_ ? outer_race_.getBodyAngularVelocity(state) : frame.angular_velocity;
    const double spin = ~(race.angularVelocity() - reference_angular_velocity) * axis;
    load.spin_rad_s = spin;
    const double regularized_sign =
        regularizedSpinSign(spin);
    load.friction_torque_N_m = -d_.viscous_friction_N_m_s_rad * spin -
                               d_.friction_coefficient * load.force_N.norm() *
                                   0.5 * d_.bore_diameter_m * regularized_sign;
    return load;
  }

  MobilizedBody::Planar race_;
  MobilizedBody housing_;
  Vec3 centre_in_housing_{0};
  MobilizedBody::Planar outer_race_;
  bool has_outer_race_ = false;
  BallBearingDescription d_;
  // Derived from d_ once: K of one ball between the races, and r_cage.
  double contact_constant_N_m1_5_;
  double cage_ratio_;
};

}  // namespace

BallBearing::BallBearing(GeneralForceSubsystem& forces, const MobilizedBody::Planar& race,
                         const MobilizedBody& housing, const Vec3& centre_in_housing,
                         const BallBearingDescription& description)
    : FailableForce(forces, new BallBearingImplementation(forces, race, housing,
                                                          centre_in_housing, description)) {}

BallBearing::BallBearing(GeneralForceSubsystem& forces, const MobilizedBody::Planar& race,
                         const MobilizedBody::Planar& outer_race,
                         const BallBearingDescription& description)
    : FailableForce(forces,
                    new BallBearingImplementation(forces, race, outer_race, description)) {}

BallBearing::Load BallBearing::calcLoad(const State& state) const {
  return static_cast<const BallBearingImplementation&>(getImplementation()).calcLoad(state);
}

}  // namespace rotordrop
