#include "rotordrop/simbody/MagneticBearing.h"

#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

HousingSpringDamperImplementation* bearingLaw(const GeneralForceSubsystem& forces,
                                              const MobilizedBody& rotor,
                                              const Vec3& station_in_rotor,
                                              const MobilizedBody& stator,
                                              const Vec3& bearing_centre_in_stator,
                                              const MagneticBearingDescription& description) {
  const MagneticBearingDescription& d = detail::validated(description);
  return new HousingSpringDamperImplementation(
      forces, rotor, station_in_rotor, stator, bearing_centre_in_stator,
      Mat22(d.stiffness_N_m, 0, 0, d.stiffness_N_m), Mat22(d.damping_N_s_m, 0, 0, d.damping_N_s_m));
}

}  // namespace

MagneticBearing::MagneticBearing(GeneralForceSubsystem& forces, const MobilizedBody& rotor,
                                 const Vec3& station_in_rotor,
                                 const Vec3& bearing_centre_in_ground,
                                 const MagneticBearingDescription& description)
    : MagneticBearing(forces, rotor, station_in_rotor, rotor.getMatterSubsystem().getGround(),
                      bearing_centre_in_ground, description) {}

MagneticBearing::MagneticBearing(GeneralForceSubsystem& forces, const MobilizedBody& rotor,
                                 const Vec3& station_in_rotor, const MobilizedBody& stator,
                                 const Vec3& bearing_centre_in_stator,
                                 const MagneticBearingDescription& description)
    : FailableForce(forces, bearingLaw(forces, rotor, station_in_rotor, stator,
                                       bearing_centre_in_stator, description)) {}

Vec2 MagneticBearing::calcForce(const State& state) const {
  return static_cast<const HousingSpringDamperImplementation&>(getImplementation())
      .calcLateralForce(state);
}

}  // namespace rotordrop
