#pragma once
// The unbalanced magnetic pull of an electric machine as a Simbody force
// element that can fail (rotordrop/model/elements/MagneticPull.h).

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/elements/MagneticPull.h"
#include "rotordrop/simbody/FailableForce.h"
#include "rotordrop/simbody/SimbodyElementContext.h"

namespace rotordrop {

/// The pull of a stator on a rotor station, along the station's lateral
/// offset r from the stator centre (in the plane perpendicular to the
/// stator's z axis):
///   F = k r / (1 - (|r|/g)^2)^(3/2)   (g > 0),   F = k r   (g = 0),
///   PE = -k g^2 (1 / sqrt(1 - (|r|/g)^2) - 1)   (g > 0),   PE = -k |r|^2 / 2,
/// applied at the station (a station off its body's origin also feels a
/// moment), the reaction on the stator. k and g are the description's
/// (held to the schema's declared ranges at construction:
/// std::invalid_argument otherwise). The force is unbounded at |r| = g: an
/// evaluation there throws std::runtime_error (the rotor met the stator,
/// which the model's auxiliary bearings should prevent).
class MagneticPull : public FailableForce {
 public:
  MagneticPull(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& rotor,
               const SimTK::Vec3& station_in_rotor, const SimTK::MobilizedBody& stator,
               const SimTK::Vec3& centre_in_stator, const MagneticPullDescription& description);
  MagneticPull() = default;

  /// The pull on the rotor now (zero when failed), stator x-y [N].
  SimTK::Vec2 calcForce(const SimTK::State& state) const;
};

/// The element of a <magnetic_pull> in a model's system (SimbodyElementContext.h).
SimbodyElement buildMagneticPull(const SimbodyElementContext& context,
                                 const MagneticPullDescription& description);

}  // namespace rotordrop
