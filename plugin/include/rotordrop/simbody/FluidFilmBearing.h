#pragma once
// Linearized fluid-film journal bearing (the 8 dynamic coefficients).

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/HousingSpringDamper.h"

namespace rotordrop {

/// Journal bearing force on a shaft station, relative to the bearing centre:
///
///   [Fx]     [Kxx Kxy] [x]   [Cxx Cxy] [x_dot]
///   [Fy] = - [Kyx Kyy] [y] - [Cyx Cyy] [y_dot]
///
/// (x, y) is the station's offset from the bearing centre in the stator's
/// x-y coordinates (HousingSpringDamper.h; the housing is Ground unless
/// given). The element can fail (film lost): then it applies nothing.
/// The eight coefficients are the description's (FluidFilmBearingDescription,
/// held to the schema's declared ranges at construction: std::invalid_argument
/// otherwise); its station and housing names are resolved by the caller
/// into the bodies and points given here.
class FluidFilmBearing : public FailableForce {
 public:
  FluidFilmBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shaft,
                   const SimTK::Vec3& station_in_shaft,
                   const SimTK::Vec3& bearing_centre_in_ground,
                   const FluidFilmBearingDescription& description);
  FluidFilmBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shaft,
                   const SimTK::Vec3& station_in_shaft, const SimTK::MobilizedBody& stator,
                   const SimTK::Vec3& bearing_centre_in_stator,
                   const FluidFilmBearingDescription& description);
  FluidFilmBearing() = default;

  /// The film force now (zero when failed), stator x-y, N.
  SimTK::Vec2 calcForce(const SimTK::State& state) const;
};

}  // namespace rotordrop
