#pragma once
// One Timoshenko shaft element of a flexible rotor, placed in the rotor: the
// direct engine's element contract for the shaft (issue 8; compare ROSS's
// element.py, where each element gives M, K, C, G and its DOF map and the
// rotor assembles). Built once from a mesh element, it holds its matrices
// (TimoshenkoBeamElement.h), its material damping and its DOF map, and gives
// (a) its generalized force at its coordinates, which DirectFormulation sums
// into the nodes' forces, and (b) its matrices scattered into the rotor's
// global ones, which RotorLinearModel assembles (and through it the modal
// reduction, the static equilibrium and the modal analysis).
//
// A file of its own rather than more of TimoshenkoBeamElement.h: that file is
// the closed-form matrices of an element in isolation (its tests are the
// beam's closed forms); this one is an element placed between two nodes of
// one rotor, with the damping and the DOF map that placement brings.

#include <Eigen/Core>

#include "rotordrop/direct/TimoshenkoBeamElement.h"
#include "rotordrop/model/RotorDescription.h"
#include "rotordrop/model/RotorMesh.h"

namespace rotordrop::direct {

/// Position of a lateral DOF within its node's four.
enum LateralDof : int { kDofX = 0, kDofY = 1, kDofThetaX = 2, kDofThetaY = 3 };
constexpr int kDofsPerNode = 4;

/// Global index of DOF `which` of node `node` in the rotor's lateral
/// matrices (RotorLinearModel.h): node k owns 4k .. 4k+3.
constexpr int lateralDof(int node, int which) { return kDofsPerNode * node + which; }

/// Which of the rotor's coordinates an element's DOFs are. Its 8 lateral
/// DOFs are node a's (x, y, theta_x, theta_y), then node b's: in the global
/// lateral matrices lateralDof(node, which), in the direct formulation's
/// state that node's x, y and tilts. Its 2 torsional DOFs are the two
/// nodes' spin angles: row and column `node` of the torsional matrices, the
/// node body's spin angle in the state.
struct BeamDofMap {
  int node_a = 0;
  int node_b = 1;

  /// The node of end 0 (a) or 1 (b).
  int node(int end) const { return end == 0 ? node_a : node_b; }
  /// Global lateral index of element DOF i (0 .. 7).
  int lateral(int i) const { return lateralDof(node(i / kDofsPerNode), i % kDofsPerNode); }
  /// Global torsional index of end 0 or 1.
  int torsional(int end) const { return node(end); }
};

using ElementVector = Eigen::Matrix<double, 8, 1>;

/// An element's coordinates at a state, in its DOF order.
struct BeamCoordinates {
  ElementVector lateral = ElementVector::Zero();       // d [m, rad]
  ElementVector lateral_rate = ElementVector::Zero();  // d' [m/s, rad/s]
  Eigen::Vector2d spin_angle = Eigen::Vector2d::Zero();  // (phi_a, phi_b) [rad]
  Eigen::Vector2d spin_rate = Eigen::Vector2d::Zero();   // (w_a, w_b) [rad/s]
};

/// An element's generalized force on its DOFs.
struct BeamForce {
  ElementVector lateral = ElementVector::Zero();   // forces on x, y [N], moments on the tilts [N m]
  Eigen::Vector2d torque = Eigen::Vector2d::Zero();  // on (phi_a, phi_b) [N m]; T_b = -T_a
};

/// Its elastic energy, in two parts (the formulation adds them one after the other).
struct BeamElasticEnergy {
  double bending_J = 0;  // 1/2 d^T K d
  double torsion_J = 0;  // 1/2 k_t (phi_a - phi_b)^2
};

/// Magnitude of an element's elastic bending moment at each end [N m].
struct BeamEndMoments {
  double a_N_m = 0;  // at node a
  double b_N_m = 0;  // at node b
};

/// A Timoshenko shaft element between two consecutive nodes of a rotor mesh,
/// with stiffness-proportional material damping C = beta K (beta the
/// section's stiffness_damping_s, in bending and in torsion), its mass and
/// gyroscopic matrices in the rotor's mass discretisation, and its DOF map.
class ShaftBeamElement {
 public:
  /// Element `mesh_element` of a mesh of node_count nodes. Throws
  /// std::invalid_argument when it does not join two consecutive nodes of
  /// that mesh, or (timoshenkoBeamMatrices) for a non-positive length or
  /// shear stiffness.
  ShaftBeamElement(const BeamElementMesh& element, int mesh_element, int node_count,
                   MassDiscretisation mass_discretisation);

  int meshElement() const { return mesh_element_; }
  const BeamDofMap& dofMap() const { return dof_map_; }
  double length_m() const { return length_m_; }
  double massPerLength_kg_m() const { return mass_per_length_kg_m_; }  // rho A
  double stiffnessDamping_s() const { return stiffness_damping_s_; }  // beta
  MassDiscretisation massDiscretisation() const { return mass_discretisation_; }

  /// Every matrix of the element, the consistent and the lumped ones.
  const BeamElementMatrices& matrices() const { return matrices_; }
  const ElementMatrix& stiffness() const { return matrices_.stiffness; }  // K
  const ElementMatrix& damping() const { return damping_; }               // beta K
  /// Mass and gyroscopic matrices in the element's mass discretisation: the
  /// consistent ones, or the lumped ones (half of rho A L, rho I L and
  /// rho J L on each node).
  const ElementMatrix& mass() const;
  const ElementMatrix& gyroscopic() const;
  /// Torsion between the two spin angles: k_t [[1, -1], [-1, 1]] with
  /// k_t = G J / L; its damping is beta k_t on the same pattern. The
  /// torsional mass pair is in matrices() (consistent and lumped).
  const Eigen::Matrix2d& torsionalStiffness() const { return torsional_stiffness_; }
  double torsionalStiffness_N_m_rad() const { return matrices_.torsional_stiffness_N_m_rad; }
  double torsionalDamping_N_m_s_rad() const { return torsional_damping_N_m_s_rad_; }

  /// Whether generalizedForce() applies the gyroscopic term. With consistent
  /// mass the shaft's gyroscopic coupling is distributed over the element
  /// and spins at the mean of its nodes' spins; lumped, it is node-wise
  /// (rho J L / 2 on each node, what gyroscopic() holds) and the direct
  /// formulation applies it through each node body's polar inertia at that
  /// node's own spin, so the element leaves it out.
  bool gyroscopicInForce() const { return mass_discretisation_ == MassDiscretisation::Consistent; }

  /// The generalized force at its coordinates:
  ///   f = -K d - C d' [- Omega G d' when gyroscopicInForce(), Omega = (w_a + w_b) / 2]
  ///   T_a = -k_t (phi_a - phi_b) - beta k_t (w_a - w_b),   T_b = -T_a.
  /// Does not allocate.
  BeamForce generalizedForce(const BeamCoordinates& q) const;
  /// Its elastic energy at its coordinates.
  BeamElasticEnergy elasticEnergy(const BeamCoordinates& q) const;
  /// Its bending moment at each end at lateral coordinates d: the moments
  /// on the tilts of K d (the load that holds the element in d; material
  /// damping left out), |(M_x, M_y)| per end. Does not allocate.
  BeamEndMoments endMoments(const ElementVector& d) const;

  /// Adds an 8 x 8 matrix on the element's lateral DOFs (one of its own, or
  /// any other in the same DOF order) into a rotor's lateral matrix through
  /// the DOF map: global(lateral(i), lateral(j)) += local(i, j).
  void scatterLateral(const ElementMatrix& local, Eigen::MatrixXd& global) const;
  /// The same for a vector of generalized loads on its lateral DOFs.
  void scatterLateral(const ElementVector& local, Eigen::VectorXd& global) const;
  /// The element's entries of a rotor's lateral vector, in its DOF order.
  ElementVector gatherLateral(const Eigen::VectorXd& global) const;
  /// Adds a 2 x 2 matrix on its spin angles into a rotor's torsional matrix.
  void scatterTorsional(const Eigen::Matrix2d& local, Eigen::MatrixXd& global) const;

 private:
  int mesh_element_ = 0;
  BeamDofMap dof_map_;
  double length_m_ = 0;
  double mass_per_length_kg_m_ = 0;
  double stiffness_damping_s_ = 0;
  MassDiscretisation mass_discretisation_ = MassDiscretisation::Lumped;
  BeamElementMatrices matrices_;
  ElementMatrix damping_;
  Eigen::Matrix2d torsional_stiffness_;
  double torsional_damping_N_m_s_rad_ = 0;
};

}  // namespace rotordrop::direct
