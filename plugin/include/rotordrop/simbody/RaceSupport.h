#pragma once
// Mounting of an auxiliary-bearing inner race in the housing.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// The race's rolling-element support, acting on the race body:
///   F = -Kb r - Cb r_dot                       (r: race centre from housing centre)
///   T = -Cbt w - mu_brg |F| R_drag sgn_e(w)    (sgn_e(w) = w / sqrt(w^2 + w_e^2))
/// |F| is the load the rolling elements carry and R_drag the radius at which
/// their rolling resistance acts; the regularized sign (w_e = 0.01 rad/s)
/// keeps the drag continuous at rest. PE = 1/2 Kb |r|^2. r and its rate are
/// measured in the housing's x-y (the plane perpendicular to its z axis), w is
/// the race's angular velocity relative to the housing about that axis; the
/// housing is Ground unless given, and receives the reactions.
/// Kb, Cb, Cbt, mu_brg and R_drag are the description's
/// (RaceSupportDescription, held to the schema's declared ranges at
/// construction: std::invalid_argument otherwise); its race and housing
/// names are resolved by the caller into the bodies given here. Its stop_*
/// fields are the housing stop's (HousingStop.h), a separate element.
class RaceSupport : public FailableForce {
 public:
  RaceSupport(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& race,
              const SimTK::Vec3& housing_centre_in_ground,
              const RaceSupportDescription& description);
  RaceSupport(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& race,
              const SimTK::MobilizedBody& housing, const SimTK::Vec3& centre_in_housing,
              const RaceSupportDescription& description);
  RaceSupport() = default;

  /// What the support applies to the race now (zero when failed), the law
  /// above: force in the housing's x-y [N] and torque about the spin axis
  /// (viscous and rolling drag together) [N m]. Stage::Velocity.
  struct Load {
    SimTK::Vec2 force_N{0};
    double torque_N_m = 0;
    /// The race's spin relative to the housing that the torque acts on
    /// [rad/s], so that -torque_N_m * spin_rad_s is the drag power.
    double spin_rad_s = 0;
  };
  Load calcLoad(const SimTK::State& state) const;
};

}  // namespace rotordrop
