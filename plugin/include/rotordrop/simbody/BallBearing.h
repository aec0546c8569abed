#pragma once
// A ball-bearing touchdown bearing carrying an inner race in the housing.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// The race (inner race) on Z Hertzian ball contacts to an outer race fixed
/// in the housing (docs/theory.md, "Ball-bearing touchdown bearing"):
///   psi_j = r_cage theta + 2 pi j / Z     (theta: the race's spin angle)
///   delta_j = x cos psi_j + y sin psi_j - P_d / 2
///   Q_j = max(0, K delta_j^1.5 + c_ball delta_j_dot) for delta_j > 0, else 0
///   F = -sum_j Q_j (cos psi_j, sin psi_j)
///   T = -c_v w - mu |F| (d_bore / 2) sgn_e(w)   (sgn_e(w) = w / sqrt(w^2 + w_e^2))
/// (x, y) is the race centre from the housing centre in the housing's x-y,
/// w the race's spin relative to the housing; the housing (Ground unless
/// given) receives the reactions. PE = sum_j 2/5 K delta_j^2.5. The race's
/// spin angle is its Planar mobilizer's rotation coordinate.
///
/// With an outer race body (a second race on its own support, the
/// tolerance ring), (x, y) and w are the inner race's motion relative to
/// the outer race in Ground's x-y, the cage angle is r_cage theta_i +
/// (1 - r_cage) theta_o, and the outer race receives -F and -T.
///
/// The parameters are the description's (BallBearingDescription, held to the
/// schema's declared ranges at construction: std::invalid_argument
/// otherwise): Z, P_d, c_ball, mu, d_bore and c_v as given, K from its
/// geometry and materials (ballContactConstant_N_m1_5, HertzPointContact.h)
/// and r_cage = (1 - D / d_m) / 2 (cageSpinRatio). Its race, outer race and
/// housing names are resolved by the caller into the bodies given here.
class BallBearing : public FailableForce {
 public:
  BallBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody::Planar& race,
              const SimTK::MobilizedBody& housing, const SimTK::Vec3& centre_in_housing,
              const BallBearingDescription& description);
  /// Between an inner and an outer race body (both Planar from Ground).
  BallBearing(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody::Planar& race,
              const SimTK::MobilizedBody::Planar& outer_race,
              const BallBearingDescription& description);
  BallBearing() = default;

  /// What the bearing applies to the race now (zero when failed): force in
  /// the housing's x-y [N], friction torque about the spin axis [N m], the
  /// largest ball load [N] and how many balls carry load. Stage::Velocity.
  struct Load {
    SimTK::Vec2 force_N{0};
    double friction_torque_N_m = 0;
    double max_ball_load_N = 0;
    int loaded_balls = 0;
    /// The inner race's spin relative to the outer race (or the housing)
    /// that the friction torque acts on [rad/s], so that
    /// -friction_torque_N_m * spin_rad_s is the friction power.
    double spin_rad_s = 0;
  };
  Load calcLoad(const SimTK::State& state) const;
};

}  // namespace rotordrop
