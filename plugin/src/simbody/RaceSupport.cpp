#include "rotordrop/simbody/RaceSupport.h"

#include "PlanarKinematics.h"

namespace rotordrop {

using namespace SimTK;

namespace {

class RaceSupportImplementation : public FailableForceImplementation {
 public:
  RaceSupportImplementation(const GeneralForceSubsystem& forces, const MobilizedBody& race,
                            const Vec3& housing_centre, const RaceSupport::Properties& p)
      : FailableForceImplementation(forces), race_(race), housing_centre_(housing_centre),
        properties_(p) {}

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const auto motion = detail::planarMotion(state, race_, Vec3(0), housing_centre_);
    const Vec2 support = -properties_.stiffness_N_m * motion.position -
                         properties_.damping_N_s_m * motion.velocity;
    const double spin = detail::spinRate(state, race_);
    const double regularized_sign =
        spin / std::sqrt(spin * spin + square(RaceSupport::kDragRegularization_rad_s));
    const double torque = -properties_.torsional_damping_N_m_s_rad * spin -
                          properties_.drag_coefficient * support.norm() *
                              properties_.drag_radius_m * regularized_sign;
    race_.applyForceToBodyPoint(state, Vec3(0), detail::spatial(support), bodyForces);
    race_.applyBodyTorque(state, Vec3(0, 0, torque), bodyForces);
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    const Vec2 r = detail::lateral(race_.getBodyOriginLocation(state) - housing_centre_);
    return 0.5 * properties_.stiffness_N_m * r.normSqr();
  }

 private:
  MobilizedBody race_;
  Vec3 housing_centre_;
  RaceSupport::Properties properties_;
};

}  // namespace

RaceSupport::RaceSupport(GeneralForceSubsystem& forces, const MobilizedBody& race,
                         const Vec3& housing_centre_in_ground, const Properties& properties)
    : FailableForce(forces, new RaceSupportImplementation(forces, race, housing_centre_in_ground,
                                                          properties)) {}

}  // namespace rotordrop
