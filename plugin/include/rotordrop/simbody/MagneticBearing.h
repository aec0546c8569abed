#pragma once
// Active magnetic bearing as a linearized spring-damper that can fail.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/HousingSpringDamper.h"

namespace rotordrop {

/// Closed-loop AMB force on a rotor station, isotropic in the lateral plane:
///   F = -K_m r - C_m r_dot
/// with r the station's lateral offset from the bearing centre, in the plane
/// perpendicular to the stator's z axis (HousingSpringDamper.h); the force
/// acts at the station, so a station at an axial offset from the rotor body's
/// origin also exerts a moment. Failing it (power loss) removes the whole
/// force from that instant on. K_m and C_m are the description's
/// (MagneticBearingDescription, held to the schema's declared ranges at
/// construction: std::invalid_argument otherwise); its station and housing
/// names are resolved by the caller into the bodies and points given here.
class MagneticBearing : public FailableForce {
 public:
  MagneticBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& rotor,
                  const SimTK::Vec3& station_in_rotor,
                  const SimTK::Vec3& bearing_centre_in_ground,
                  const MagneticBearingDescription& description);
  /// The stator is any body (the housing); its z axis is the bearing's axis.
  MagneticBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& rotor,
                  const SimTK::Vec3& station_in_rotor, const SimTK::MobilizedBody& stator,
                  const SimTK::Vec3& bearing_centre_in_stator,
                  const MagneticBearingDescription& description);
  MagneticBearing() = default;

  /// The bearing force now (zero when failed), stator x-y, N.
  SimTK::Vec2 calcForce(const SimTK::State& state) const;
};

}  // namespace rotordrop
