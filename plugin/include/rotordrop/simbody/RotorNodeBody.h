#pragma once
// A node of a flexible rotor as a Simbody body with five degrees of freedom.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <string>
#include <vector>

#include <Simbody.h>

namespace rotordrop {

/// One generalized coordinate of the system, for the static solver and the
/// linearisation: q[q] of body, whose generalized speed is u[u] of the same
/// body with qdot = u (true of every coordinate listed by rotordrop).
struct GeneralizedCoordinate {
  SimTK::MobilizedBody body;
  int q = 0;
  int u = 0;
  /// What it is, e.g. "rotor_n3.x" (for messages and row labels).
  std::string label;
};

/// Mass properties of a node body: the node's lumped inertia
/// (RotorMesh::lumpedInertia) and the resultant unbalance of its disks.
struct NodeMassProperties {
  double mass_kg = 0;
  /// About the mass centre: diametral (body x and y) and polar (body z).
  double diametral_inertia_kg_m2 = 0;
  double polar_inertia_kg_m2 = 0;
  /// Resultant unbalance m e [kg m] and the angle of its mass centre from the
  /// body x axis [rad].
  double unbalance_kg_m = 0;
  double unbalance_phase_rad = 0;
};

/// A flexible-rotor node: a rigid body whose frame origin is on the shaft axis
/// at the node's axial position and whose z axis is the rotor axis, with five
/// degrees of freedom relative to the housing (a parent body, Ground by
/// default), in this order and with qdot = u for each:
///   x     lateral translation along the housing x axis     [m]
///   y     lateral translation along the housing y axis     [m]
///   tilt1 rotation about the housing x axis (theta_x)       [rad]
///   tilt2 rotation about the once-rotated y axis (theta_y)  [rad]
///   spin  rotation about the node body's own z axis         [rad]
/// so that for small tilts dx/dz = theta_y and dy/dz = -theta_x
/// (RotorDescription.h), and the body's z axis in the housing is
/// (sin theta_y, -sin theta_x cos theta_y, cos theta_x cos theta_y).
///
/// Realisation (Realisation::SingleBody, the default): one mobilized body, a
/// MobilizedBody::Custom with these exact kinematics (NodeMobilizer.h), its
/// mobilizer frame F at z = position on the housing axis. Why one body:
/// Simbody's cost per evaluation is realising mobilized bodies (their
/// kinematics and articulated-body inertias), and the obvious composition of
/// built-ins, Slider (x) -> Slider (y) -> Universal (theta_x, theta_y) ->
/// Pin (spin) with three massless intermediate bodies, takes four bodies per
/// node. The single body keeps what made the composition attractive:
///  - the q are exactly the node coordinates the beam theory and the direct
///    engine use (no Euler-angle or quaternion conversion, qdot = u
///    throughout), so the static solver and the linearisation work on them
///    directly, and spin is a cyclic coordinate of its own that can be
///    dropped from a linearisation;
///  - no built-in has them: a Bushing or Free mobilizer has six DOF (axial
///    translation would need a constraint or a stiff spring) and Euler or
///    quaternion rotation coordinates whose spin is mixed with the tilts; a
///    Gimbal gives the same angles but u = angular velocity, so the spin rate
///    is not a u of its own.
/// Its cost is H and HDot written out by hand; they are tested against
/// differentiated transforms and against the chain, which stays available
/// (Realisation::Chain) as the reference, and for a housing, whose spin is
/// locked by prescribing the chain's Pin (a Motion on the single body would
/// prescribe all five mobilities). Measured (docs/performance.md, "one
/// mobilized body per node"): 1.1-1.4x faster per evaluation, not the 4x of
/// the body count, as the 5-DOF body factorises a 5x5 articulated-inertia
/// block and Simbody forms its H one virtual call per column. Either way the
/// kinematics are singular only at theta_y = 90 degrees, far beyond any
/// shaft slope.
///
/// Mass properties: mass m, mass centre at e (cos phase, sin phase, 0) with
/// e = unbalance / m in the body x-y plane, central inertia
/// diag(Id, Id, Ip) shifted to the body origin; Simbody then produces the
/// unbalance forces and the gyroscopic moments itself.
class RotorNodeBody {
 public:
  enum Dof { X = 0, Y = 1, Tilt1 = 2, Tilt2 = 3, Spin = 4 };
  static constexpr int kDofCount = 5;
  /// How the five DOF are built (see the class comment).
  enum class Realisation { SingleBody, Chain };

  RotorNodeBody() = default;
  /// Adds the node's body (or bodies) to the housing's matter subsystem. name
  /// labels the coordinates. Throws std::invalid_argument for a non-positive
  /// mass or diametral inertia, or a polar inertia above twice the diametral
  /// one (not a rigid body).
  RotorNodeBody(SimTK::MobilizedBody& housing, double position_m,
                const NodeMassProperties& mass_properties, const std::string& name,
                Realisation realisation = Realisation::SingleBody);

  /// The node body (the chain's: the spin pin's outboard body).
  const SimTK::MobilizedBody& body() const { return body_; }
  /// For a prescribed Motion: with the chain it prescribes the spin only,
  /// with the single body all five mobilities.
  SimTK::MobilizedBody& updBody() { return body_; }
  double position_m() const { return position_m_; }
  const std::string& name() const { return name_; }
  Realisation realisation() const { return realisation_; }

  /// The mobilized body and its q index carrying a DOF.
  const SimTK::MobilizedBody& mobilizer(Dof dof) const;
  int coordinateIndex(Dof dof) const;
  GeneralizedCoordinate coordinate(Dof dof) const;

  double getQ(const SimTK::State& state, Dof dof) const;
  void setQ(SimTK::State& state, Dof dof, double value) const;
  double getU(const SimTK::State& state, Dof dof) const;
  void setU(SimTK::State& state, Dof dof, double value) const;

  /// Lateral position of the node origin in the housing x-y (= q of X, Y).
  SimTK::Vec2 getLateralPosition(const SimTK::State& state) const;
  /// Angular velocity of the node body about its own z axis relative to the
  /// housing (Stage::Velocity): the spin rate including the tilts' share.
  double getSpinRate(const SimTK::State& state) const;

 private:
  std::string name_;
  double position_m_ = 0;
  Realisation realisation_ = Realisation::SingleBody;
  SimTK::MobilizedBody body_;
  // The chain's intermediate (massless) bodies; empty for the single body.
  SimTK::MobilizedBody::Slider x_, y_;
  SimTK::MobilizedBody::Universal tilt_;
};

}  // namespace rotordrop
