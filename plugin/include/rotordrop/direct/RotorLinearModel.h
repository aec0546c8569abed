#pragma once
// The assembled linear lateral model of a flexible rotor for the direct
// engine: global M, C, G, K of its shaft elements (ShaftBeamElement.h, each
// scattered through its DOF map) and rigid disks (TimoshenkoBeamElement.h),
// the torsion (spin-angle) matrices, gravity loads, and linear bearing
// coefficients for modal analysis (ModalAnalysis.h). The direct formulation
// holds one of these for its flexible rotor and sums the same elements'
// forces, so the shaft is built and assembled once.
//
// Global DOFs: node k owns 4k .. 4k+3 = (x, y, theta_x, theta_y) in the
// housing frame (dx/dz = theta_y, dy/dz = -theta_x), lateralDof() in
// ShaftBeamElement.h. Equations of motion:
//   M qdd + (C + Omega G) qd + K q = f.

#include <Eigen/Core>
#include <vector>

#include "rotordrop/direct/ShaftBeamElement.h"
#include "rotordrop/direct/TimoshenkoBeamElement.h"
#include "rotordrop/model/RotorDescription.h"
#include "rotordrop/model/RotorMesh.h"

namespace rotordrop::direct {

/// The global linear system M qdd + (C + Omega G) qd + K q = f.
struct RotorLinearSystem {
  Eigen::MatrixXd mass;        // [kg, kg m^2]
  Eigen::MatrixXd damping;     // [N s/m ...]
  Eigen::MatrixXd gyroscopic;  // multiply by the spin speed [rad/s]; skew-symmetric
  Eigen::MatrixXd stiffness;   // [N/m ...]

  int dofCount() const { return static_cast<int>(mass.rows()); }
  int nodeCount() const { return dofCount() / kDofsPerNode; }
};

/// Linear bearing (or seal, or housing support) coefficients on a node's x, y:
/// the force on the shaft is -[k] (x, y) - [c] (x', y').
struct LinearBearingCoefficients {
  double kxx_N_m = 0, kxy_N_m = 0, kyx_N_m = 0, kyy_N_m = 0;
  double cxx_N_s_m = 0, cxy_N_s_m = 0, cyx_N_s_m = 0, cyy_N_s_m = 0;

  /// Equal direct stiffness and damping in x and y, no cross-coupling.
  static LinearBearingCoefficients isotropic(double stiffness_N_m, double damping_N_s_m = 0);
};

/// Adds the bearing's coefficients to the system's K and C at node's x, y.
/// Throws std::out_of_range for a node outside the system.
void addLinearBearing(RotorLinearSystem& system, int node,
                      const LinearBearingCoefficients& bearing);

/// One rigid disk placed at a node.
struct AssembledDisk {
  int disk = 0;  // index into RotorDescription::disks
  int node = 0;
  DiskMatrices matrices;
};

/// The linear lateral and torsional model of one rotor.
class RotorLinearModel {
 public:
  /// Assembles the rotor's mesh. Lumped mass gives the node inertias of
  /// RotorMesh::lumpedInertia (diagonal M, node-wise G), the same equations as
  /// the Simbody plugin; Consistent uses the elements' consistent matrices.
  RotorLinearModel(const RotorDescription& rotor, const RotorMesh& mesh,
                   MassDiscretisation mass_discretisation);

  int nodeCount() const { return node_count_; }
  int dofCount() const { return kDofsPerNode * node_count_; }
  MassDiscretisation massDiscretisation() const { return mass_discretisation_; }

  /// M, C (each element's beta K), G, K of the free rotor (no bearings),
  /// every element scattered in mesh order, then the disks.
  const RotorLinearSystem& system() const { return system_; }
  const Eigen::MatrixXd& mass() const { return system_.mass; }
  const Eigen::MatrixXd& damping() const { return system_.damping; }
  const Eigen::MatrixXd& gyroscopic() const { return system_.gyroscopic; }
  const Eigen::MatrixXd& stiffness() const { return system_.stiffness; }

  /// The shaft elements, in mesh order.
  const std::vector<ShaftBeamElement>& elements() const { return elements_; }
  const std::vector<AssembledDisk>& disks() const { return disks_; }

  /// Polar inertia lumped at each node (shaft halves + disks) [kg m^2].
  const Eigen::VectorXd& torsionalInertia() const { return torsional_inertia_; }
  /// Polar inertia matrix of the node spin angles: diagonal of
  /// torsionalInertia() when lumped, the elements' consistent torsional
  /// mass plus the disks when consistent [kg m^2].
  const Eigen::MatrixXd& torsionalMass() const { return torsional_mass_; }
  /// Torsion stiffness between node spin angles, G J / L per element [N m/rad].
  const Eigen::MatrixXd& torsionalStiffness() const { return torsional_stiffness_; }

  /// Generalised weight of the rotor in gravity (g_x, g_y) [m/s^2]: lumped,
  /// each node's mass times g on x, y; consistent, each element's
  /// work-equivalent loads (forces and tilt moments) plus the disks' weights.
  Eigen::VectorXd gravityLoad(double gravity_x_m_s2, double gravity_y_m_s2) const;

  /// Adds -Omega_e G_e qd_e of every element and disk to `generalised_force`,
  /// each with its own spin speed: an element spins at the mean of its two
  /// nodes' speeds, a disk at its node's. node_spin_rad_s has one entry per
  /// node, velocity one per lateral DOF.
  void addGyroscopicForce(const Eigen::VectorXd& node_spin_rad_s, const Eigen::VectorXd& velocity,
                          Eigen::VectorXd& generalised_force) const;

 private:
  int node_count_ = 0;
  MassDiscretisation mass_discretisation_;
  RotorLinearSystem system_;
  std::vector<ShaftBeamElement> elements_;
  std::vector<AssembledDisk> disks_;
  Eigen::VectorXd torsional_inertia_;
  Eigen::MatrixXd torsional_mass_;
  Eigen::MatrixXd torsional_stiffness_;
};

}  // namespace rotordrop::direct
