#pragma once
// A foundation mount: the lateral spring-damper that carries a housing.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/HousingSpringDamper.h"

namespace rotordrop {

/// An isotropic spring-damper between a point of a housing body and the
/// ground point on the axis at the mount's axial position:
///   F = -k r - c r_dot
/// on the housing at that point, with r the point's lateral offset in
/// Ground's x-y (the magnetic bearing's law, HousingSpringDamper.h, with
/// Ground as the stator). k, c and the axial position are the description's
/// (MountDescription, held to the schema's declared ranges at construction:
/// std::invalid_argument otherwise); the caller resolves its housing name
/// into the body and the point in it. A failure removes the whole force.
class HousingMount : public FailableForce {
 public:
  HousingMount(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& housing,
               const SimTK::Vec3& point_in_housing, const MountDescription& description);
  HousingMount() = default;

  /// The mount's force on the housing now (zero when failed), Ground x-y, N.
  SimTK::Vec2 calcForce(const SimTK::State& state) const;
};

}  // namespace rotordrop
