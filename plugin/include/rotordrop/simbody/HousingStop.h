#pragma once
// The housing stop of a race support: how far the race can move in the housing.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// A one-sided radial contact between the race and the housing:
///   e = |r| - c_stop,  F = -max(0, k_s e + c_s e_dot) r / |r|  for e > 0, else 0
/// r is the race centre from the housing centre in the housing's x-y; the
/// housing (Ground unless given) receives the reaction. PE = 1/2 k_s e^2
/// (e > 0). It belongs to the housing, not the rolling elements: the model
/// builds it outside the failing elements, so a failure of its race support
/// leaves it in place. c_stop, k_s and c_s are the stop_* fields of the race
/// support's description (RaceSupportDescription, held to the schema's
/// declared ranges at construction: std::invalid_argument otherwise); its
/// race and housing names are resolved by the caller into the bodies given
/// here.
class HousingStop : public FailableForce {
 public:
  HousingStop(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& race,
              const SimTK::MobilizedBody& housing, const SimTK::Vec3& centre_in_housing,
              const RaceSupportDescription& support);
  HousingStop() = default;

  /// The stop's force on the race now, in the housing's x-y [N]. Stage::Velocity.
  SimTK::Vec2 calcForce(const SimTK::State& state) const;
};

}  // namespace rotordrop
