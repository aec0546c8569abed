#pragma once
// The five-DOF mobilizer of a flexible-rotor node as one Simbody body.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <Simbody.h>

namespace rotordrop {

/// The across-mobilizer kinematics of a rotor node (RotorNodeBody.h) written
/// out for MobilizedBody::Custom, so that a node is one mobilized body instead
/// of a chain of four. Coordinates q = u (qdot = u), in this order:
///   q0 = x, q1 = y        translation of M's origin in F (z stays 0)
///   q2 = theta_x          rotation about F's x axis
///   q3 = theta_y          rotation about the once-rotated y axis
///   q4 = spin             rotation about M's z axis
/// X_FM = (R_FM, p_FM) with R_FM = Rx(theta_x) Ry(theta_y) Rz(spin) (body-fixed
/// XYZ) and p_FM = (x, y, 0): the transform of the chain
/// Slider x -> Slider y -> Universal -> Pin.
///
/// With z = R_FM e_z = (sin ty, -sin tx cos ty, cos tx cos ty) (the shaft
/// axis) and n = Rx(tx) e_y = (z x e_x) / cos ty (the second tilt's axis),
/// the velocity Jacobian H (V_FM = H u, angular over linear, both in F) has
/// the columns
///   x: (0, e_x)   y: (0, e_y)   theta_x: (e_x, 0)   theta_y: (n, 0)
///   spin: (z, 0)
/// and its time derivative in F, with w the angular velocity of M in F,
///   HDot columns: 0, 0, 0, (thetadot_x e_x x n, 0), (w x z, 0).
/// H and HDot are computed from X_FM and V_FM only (what Simbody asks of a
/// custom mobilizer): cos ty = |z x e_x|, and thetadot_x =
/// (w . e_x - sin ty (w . z)) / cos^2 ty solves w = thetadot_x e_x +
/// thetadot_y n + spindot z (n is orthogonal to e_x and z). Singular only at
/// theta_y = +-90 degrees, like the Universal joint of the chain.
///
/// The angles are not declared to Simbody as angles (nAngles = 0): they are
/// not the first q, and the mobilizer takes its own sines and cosines.
class NodeMobilizerImplementation : public SimTK::MobilizedBody::Custom::Implementation {
 public:
  static constexpr int kMobilityCount = 5;

  explicit NodeMobilizerImplementation(SimTK::SimbodyMatterSubsystem& matter);

  Implementation* clone() const override { return new NodeMobilizerImplementation(*this); }

  SimTK::Transform calcMobilizerTransformFromQ(const SimTK::State& state, int nq,
                                               const SimTK::Real* q) const override;
  SimTK::SpatialVec multiplyByHMatrix(const SimTK::State& state, int nu,
                                      const SimTK::Real* u) const override;
  void multiplyByHTranspose(const SimTK::State& state, const SimTK::SpatialVec& F, int nu,
                            SimTK::Real* f) const override;
  SimTK::SpatialVec multiplyByHDotMatrix(const SimTK::State& state, int nu,
                                         const SimTK::Real* u) const override;
  void multiplyByHDotTranspose(const SimTK::State& state, const SimTK::SpatialVec& F, int nu,
                               SimTK::Real* f) const override;
  /// Exact inverses of the kinematics (instead of Simbody's default, an
  /// optimizer): x, y from p_FM (its z is ignored), the angles as the
  /// body-fixed XYZ angles of R_FM, u by solving V_FM = H u.
  void setQToFitTransform(const SimTK::State& state, const SimTK::Transform& X_FM, int nq,
                          SimTK::Real* q) const override;
  void setUToFitVelocity(const SimTK::State& state, const SimTK::SpatialVec& V_FM, int nu,
                         SimTK::Real* u) const override;

  /// The columns of H and of HDot that are not constant, for a rotation R_FM
  /// and an angular velocity w_FM (both in F): the theta_y axis n, the spin
  /// axis z, and their rates. Public so that a test can check them against
  /// differentiated transforms.
  struct RotatingAxes {
    SimTK::Vec3 tilt2_axis, spin_axis;
    SimTK::Vec3 tilt2_axis_rate, spin_axis_rate;
  };
  static RotatingAxes rotatingAxes(const SimTK::Rotation& R_FM, const SimTK::Vec3& w_FM);
};

/// A rotor node's mobilized body: MobilizedBody::Custom with a
/// NodeMobilizerImplementation (no data of its own, as a Custom handle must).
class NodeMobilizer : public SimTK::MobilizedBody::Custom {
 public:
  NodeMobilizer() = default;
  NodeMobilizer(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                const SimTK::Body& body, const SimTK::Transform& X_BM);
  /// The kinematics object of a node body (for tests of the parts Simbody
  /// itself does not call: H^T and HDot^T). Throws std::invalid_argument if
  /// body is not a NodeMobilizer.
  static const NodeMobilizerImplementation& implementationOf(const SimTK::MobilizedBody& body);
};

}  // namespace rotordrop
