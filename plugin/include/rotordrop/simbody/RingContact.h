#pragma once
// Compliant contact of a shaft inside a ring (auxiliary-bearing race or a
// fixed bore), with normal Hertz-type force and stick-slip friction.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// Ring-in-ring contact between a shaft body and a ring body (a race, or
/// Ground for a bore fixed in the housing). Lateral quantities are taken in
/// the plane perpendicular to the ring body's axis z_r (its z axis) through
/// the ring centre: with r the part of r_shaft - r_ring perpendicular to z_r,
/// d = |r|, n = r/d, t = z_r x n and radial clearance c:
///   penetration  delta = d - c,   rate delta_dot = n . (v_shaft - v_ring)
///   normal force N = 0 for delta <= 0, else (never negative)
///     linear:        max(0, Kc delta + Cc delta_dot)
///     hertz:         max(0, Kc delta^n + Cc delta_dot)
///     hunt-crossley: max(0, Kc delta^n (1 + 1.5 alpha delta_dot))
/// Forces act at P = r_shaft + (R - delta/2) n on both bodies: -N n + Ft t on
/// the shaft, the opposite on the ring (arms a_s = R - delta/2 and
/// a_r = R + c + delta/2). Slip velocity of the shaft surface over the ring's:
///   v = (v_shaft - v_ring) . t + w_shaft a_s - w_ring a_r,
/// with w the bodies' angular velocity components along z_r. P lies on the
/// shaft body at the axial position of the shaft centre point, so a shaft
/// centre at an axial offset from the shaft body's origin (or a tilted
/// shaft) makes the contact force exert a moment on the shaft body.
/// Friction (FrictionLaw):
///   stick-slip: elastic anchor with deflection state s and sliding state sigma,
///     L = (mu_s - (mu_s - mu_d) sigma) N,  f = k_t s + c_t v,
///     Ft = -sat_L(f),  s_dot = (sat_L(f) - k_t s)/c_t,
///     sigma_dot = ([|f| > L] - sigma)/tau;
///   stribeck: Ft = -N tanh(4 v/v_st) (mu_d + (mu_s - mu_d) exp(-(v/v_st)^2));
///   none: Ft = 0.
/// The element owns two Z states (s in units of the clearance, so that the
/// integrator's unit-scaled error control resolves it like a lateral position,
/// and sigma). See docs/theory.md.
///
/// The laws, c and their coefficients are the description's
/// (RingContactDescription, held to the schema's declared ranges at
/// construction: std::invalid_argument otherwise); the shaft radius R is not
/// a description field (the station's, or the flexible rotor's mesh node's)
/// and is given with the bodies and points the caller resolves the
/// description's names into.
class RingContact : public FailableForce {
 public:
  /// What the contact is doing in a state (all zero forces when failed).
  struct Report {
    double penetration_m = 0;
    double penetration_rate_m_s = 0;
    double normal_force_N = 0;
    double friction_force_N = 0;  // on the shaft, along t
    double slip_velocity_m_s = 0;
    SimTK::Vec3 normal{1, 0, 0};  // from ring centre towards shaft centre (Ground, lateral)
    double shaft_arm_m = 0, ring_arm_m = 0;
  };

  RingContact(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shaft,
              const SimTK::Vec3& shaft_centre_in_shaft, double shaft_radius_m,
              const SimTK::MobilizedBody& ring, const SimTK::Vec3& ring_centre_in_ring,
              const RingContactDescription& description);
  RingContact() = default;

  Report calcReport(const SimTK::State& state) const;
  /// Report::penetration_m alone, bit for bit, from a state realized to
  /// Stage::Position: the normal force is zero unless the penetration is
  /// positive, so this says whether the contact touches, at a fraction of
  /// the cost (the step history's onset and release search probes it).
  double calcPenetration(const SimTK::State& state) const;
  /// Elastic anchor deflection s (m) and sliding state sigma (0 stick .. 1 slide).
  double getAnchorDeflection(const SimTK::State& state) const;
  double getSlidingState(const SimTK::State& state) const;
};

}  // namespace rotordrop
