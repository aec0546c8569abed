#include "rotordrop/simbody/MagneticPull.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

class MagneticPullImplementation : public FailableForceImplementation {
 public:
  MagneticPullImplementation(const GeneralForceSubsystem& forces, const MobilizedBody& rotor,
                             const Vec3& station_in_rotor, const MobilizedBody& stator,
                             const Vec3& centre_in_stator, const MagneticPullDescription& d)
      : FailableForceImplementation(forces),
        rotor_(rotor),
        station_in_rotor_(station_in_rotor),
        stator_(stator),
        centre_in_stator_(centre_in_stator),
        name_(d.name),
        stiffness_N_m_(d.stiffness_N_m),
        air_gap_m_(d.air_gap_m) {}

  Vec2 calcPull(const State& state) const {
    return isFailed(state) ? Vec2(0) : pull(offset(state, detail::BodyPose(state, stator_)));
  }

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const detail::BodyPose stator(state, stator_), rotor(state, rotor_);
    const detail::AxialFrame frame = detail::axialFramePosition(stator, centre_in_stator_);
    const Vec3 force =
        detail::toGround(frame, pull(detail::frameLateralPosition(rotor, station_in_rotor_, frame)));
    detail::applyWithReaction(rotor, station_in_rotor_, stator, force, bodyForces);
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    const Vec2 r = offset(state, detail::BodyPose(state, stator_));
    const double e2 = r.normSqr();
    if (air_gap_m_ > 0) {
      const double g2 = air_gap_m_ * air_gap_m_;
      return -stiffness_N_m_ * g2 * (1 / std::sqrt(1 - closeToStator(e2 / g2)) - 1);
    }
    return -0.5 * stiffness_N_m_ * e2;
  }

 private:
  Vec2 offset(const State& state, const detail::BodyPose& stator) const {
    return detail::frameLateralPosition(detail::BodyPose(state, rotor_), station_in_rotor_,
                                        detail::axialFramePosition(stator, centre_in_stator_));
  }
  /// e^2 / g^2, refused at the stator.
  double closeToStator(double ratio_squared) const {
    if (!(ratio_squared < 1))
      throw std::runtime_error("magnetic pull '" + name_ +
                               "': the rotor reached the air gap (the pull is unbounded there)");
    return ratio_squared;
  }
  Vec2 pull(const Vec2& r) const {
    if (!(air_gap_m_ > 0)) return stiffness_N_m_ * r;
    const double q = 1 - closeToStator(r.normSqr() / (air_gap_m_ * air_gap_m_));
    return (stiffness_N_m_ / (q * std::sqrt(q))) * r;
  }

  MobilizedBody rotor_;
  Vec3 station_in_rotor_;
  MobilizedBody stator_;
  Vec3 centre_in_stator_;
  std::string name_;
  double stiffness_N_m_;
  double air_gap_m_;
};

MagneticPullImplementation* pullLaw(const GeneralForceSubsystem& forces, const MobilizedBody& rotor,
                                    const Vec3& station_in_rotor, const MobilizedBody& stator,
                                    const Vec3& centre_in_stator,
                                    const MagneticPullDescription& description) {
  const MagneticPullDescription& d = detail::validated(description);
  return new MagneticPullImplementation(forces, rotor, station_in_rotor, stator, centre_in_stator, d);
}

}  // namespace

MagneticPull::MagneticPull(GeneralForceSubsystem& forces, const MobilizedBody& rotor,
                           const Vec3& station_in_rotor, const MobilizedBody& stator,
                           const Vec3& centre_in_stator, const MagneticPullDescription& description)
    : FailableForce(forces, pullLaw(forces, rotor, station_in_rotor, stator, centre_in_stator,
                                    description)) {}

Vec2 MagneticPull::calcForce(const State& state) const {
  return static_cast<const MagneticPullImplementation&>(getImplementation()).calcPull(state);
}

SimbodyElement buildMagneticPull(const SimbodyElementContext& context,
                                 const MagneticPullDescription& description) {
  const auto [stator, centre] =
      context.stator(description.housing, context.stationPosition_m(description.station));
  const MagneticPull pull(context.forces(), context.stationBody(description.station), Vec3(0),
                          *stator, centre, description);
  return {pull, [pull](const State& state, double* out) {
            const Vec2 force = pull.calcForce(state);
            out[0] = force[0];
            out[1] = force[1];
          }};
}

}  // namespace rotordrop
