#pragma once
// Linear lateral spring-damper from a body point to the housing: the common
// law of the fluid-film bearing and the magnetic bearing.

#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// F = -K r - C v applied at a body station, with r, v the station's lateral
/// (Ground x-y) position relative to a housing point and its velocity.
/// PE = 1/2 r^T K r (exact for symmetric K; cross-coupled stiffness does work
/// that no potential accounts for).
class HousingSpringDamperImplementation : public FailableForceImplementation {
 public:
  HousingSpringDamperImplementation(const SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& body,
                                    const SimTK::Vec3& station_in_body,
                                    const SimTK::Vec3& housing_point_in_ground,
                                    const SimTK::Mat22& stiffness_N_m,
                                    const SimTK::Mat22& damping_N_s_m);

  /// The force the element applies now (zero if failed).
  SimTK::Vec2 calcLateralForce(const SimTK::State& state) const;

 protected:
  void calcWorkingForce(const SimTK::State& state,
                        SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const override;
  SimTK::Real calcWorkingPotentialEnergy(const SimTK::State& state) const override;

 private:
  SimTK::Vec2 workingForce(const SimTK::State& state) const;
  SimTK::MobilizedBody body_;
  SimTK::Vec3 station_in_body_;
  SimTK::Vec3 housing_point_in_ground_;
  SimTK::Mat22 stiffness_N_m_;
  SimTK::Mat22 damping_N_s_m_;
};

}  // namespace rotordrop
