#include "rotordrop/simbody/FluidFilmBearing.h"

#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

HousingSpringDamperImplementation* filmLaw(const GeneralForceSubsystem& forces,
                                           const MobilizedBody& shaft, const Vec3& station_in_shaft,
                                           const MobilizedBody& stator,
                                           const Vec3& bearing_centre_in_stator,
                                           const FluidFilmBearingDescription& description) {
  const FluidFilmBearingDescription& c = detail::validated(description);
  return new HousingSpringDamperImplementation(
      forces, shaft, station_in_shaft, stator, bearing_centre_in_stator,
      Mat22(c.kxx_N_m, c.kxy_N_m, c.kyx_N_m, c.kyy_N_m),
      Mat22(c.cxx_N_s_m, c.cxy_N_s_m, c.cyx_N_s_m, c.cyy_N_s_m));
}

}  // namespace

FluidFilmBearing::FluidFilmBearing(GeneralForceSubsystem& forces, const MobilizedBody& shaft,
                                   const Vec3& station_in_shaft,
                                   const Vec3& bearing_centre_in_ground,
                                   const FluidFilmBearingDescription& description)
    : FluidFilmBearing(forces, shaft, station_in_shaft, shaft.getMatterSubsystem().getGround(),
                       bearing_centre_in_ground, description) {}

FluidFilmBearing::FluidFilmBearing(GeneralForceSubsystem& forces, const MobilizedBody& shaft,
                                   const Vec3& station_in_shaft, const MobilizedBody& stator,
                                   const Vec3& bearing_centre_in_stator,
                                   const FluidFilmBearingDescription& description)
    : FailableForce(forces, filmLaw(forces, shaft, station_in_shaft, stator,
                                    bearing_centre_in_stator, description)) {}

Vec2 FluidFilmBearing::calcForce(const State& state) const {
  return static_cast<const HousingSpringDamperImplementation&>(getImplementation())
      .calcLateralForce(state);
}

}  // namespace rotordrop
