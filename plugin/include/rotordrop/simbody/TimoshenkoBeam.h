#pragma once
// Timoshenko beam element between two flexible-rotor node bodies.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <Simbody.h>

#include "rotordrop/model/RotorMesh.h"

namespace rotordrop {

/// A uniform Timoshenko shaft element between node bodies a and b (whose
/// origins are on the shaft axis and whose z axes are the shaft's tangent,
/// RotorNodeBody.h), as a Force::Custom. Written from the closed form,
/// independently of the direct engine's matrices, so that the two engines
/// check each other.
///
/// Deformation, measured in the frame of a reference body R (the housing;
/// Ground unless given), in each bending plane as (w_a, s_a, w_b, s_b):
///   x-z plane: w = x of the node origin in R, s = dx/dz = asin(n_x)
///   y-z plane: w = y of the node origin in R, s = dy/dz = atan2(n_y, n_z)
/// with n the node body's z axis in R (independent of the spin angle; for a
/// node on a RotorNodeBody with R its housing, s_x = theta_y and
/// s_y = -theta_x exactly). Per plane
///   K = EI / ((1 + Phi) L^3) [ 12     6L          -12    6L
///                              6L     (4+Phi)L^2  -6L    (2-Phi)L^2
///                             -12    -6L           12   -6L
///                              6L     (2-Phi)L^2  -6L    (4+Phi)L^2 ],
///   Phi = 12 E I / (kappa G A L^2)
/// (shear deformation: a clamped element with a tip load P deflects
/// P L^3/(3EI) + P L/(kappa G A)). Torsion: the twist phi of b relative to a
/// about the axis, taken from the relative rotation R_a^T R_b as
/// atan2(M10 - M01, M00 + M11), so it is valid whatever the spin angles
/// accumulated (only |phi| < pi is assumed), with stiffness G J / L.
///
/// Generalized forces Q = -K (d + beta d_dot) with beta the material's
/// stiffness-proportional damping (torsion likewise). They are applied
/// through the exact gradient of the deformation measures: lateral forces at
/// the node origins along R's x, y, and on each node the moment
/// Q_s (n x ds/dn); the torsion pair +-Q_phi (dphi/dw). Without damping the
/// element is exactly conservative with potential energy
/// 1/2 d^T K d + 1/2 (G J / L) phi^2 (what calcPotentialEnergy reports). R only
/// defines where deformation is measured from and receives no force (the
/// forces on a and b balance to first order in the deformation).
///
/// Not a FailableForce: a shaft does not fail, and a failure naming a beam
/// would be a model error, so it carries no failure flag (one discrete
/// variable and a test per evaluation fewer); the rotor model keeps its beams
/// apart from the failable elements.
class TimoshenkoBeam : public SimTK::Force::Custom {
 public:
  struct Properties {
    double length_m = 0;
    double youngs_modulus_Pa = 0;
    double shear_modulus_Pa = 0;
    double area_m2 = 0;
    double second_moment_m4 = 0;  // I about a lateral axis
    double polar_moment_m4 = 0;   // J (torsion constant of a circular section)
    double shear_coefficient = 0;  // kappa
    double stiffness_damping_s = 0;  // beta
  };
  /// The properties of a mesh element.
  static Properties fromMesh(const BeamElementMesh& element);

  /// Deformation of the element in a state (Stage::Position).
  struct Deformation {
    SimTK::Vec4 xz;  // (x_a, dx/dz_a, x_b, dx/dz_b)
    SimTK::Vec4 yz;  // (y_a, dy/dz_a, y_b, dy/dz_b)
    double twist_rad = 0;  // of b relative to a about the axis
  };

  TimoshenkoBeam(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& node_a,
                 const SimTK::MobilizedBody& node_b, const Properties& properties);
  TimoshenkoBeam(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& node_a,
                 const SimTK::MobilizedBody& node_b, const SimTK::MobilizedBody& reference,
                 const Properties& properties);
  TimoshenkoBeam() = default;

  /// Magnitude of the elastic bending moment at each end [N m]: per plane the
  /// end moments of K d (rows 2 and 4 of the force that holds the element in
  /// its deformation d, material damping left out), the two planes combined
  /// as |M| = sqrt(M_xz^2 + M_yz^2). End a is at node a.
  struct EndMoments {
    double a_N_m = 0;
    double b_N_m = 0;
  };

  Deformation calcDeformation(const SimTK::State& state) const;
  /// The end moments at the state's deformation (Stage::Position), from the
  /// same deformation measures and stiffness as the force.
  EndMoments calcEndMoments(const SimTK::State& state) const;
  /// Elastic energy 1/2 d^T K d + 1/2 (G J / L) phi^2 (Stage::Position).
  double calcPotentialEnergy(const SimTK::State& state) const;
  /// The bending stiffness matrix of one plane (the closed form above).
  static SimTK::Mat44 bendingStiffness(const Properties& properties);
  static double torsionalStiffness(const Properties& properties) {
    return properties.shear_modulus_Pa * properties.polar_moment_m4 / properties.length_m;
  }
  static double shearParameter(const Properties& properties);
};

}  // namespace rotordrop
