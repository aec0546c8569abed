#include "rotordrop/direct/RotorLinearModel.h"

#include <stdexcept>
#include <string>

namespace rotordrop::direct {

LinearBearingCoefficients LinearBearingCoefficients::isotropic(double stiffness_N_m,
                                                               double damping_N_s_m) {
  LinearBearingCoefficients b;
  b.kxx_N_m = b.kyy_N_m = stiffness_N_m;
  b.cxx_N_s_m = b.cyy_N_s_m = damping_N_s_m;
  return b;
}

void addLinearBearing(RotorLinearSystem& system, int node,
                      const LinearBearingCoefficients& bearing) {
  if (node < 0 || node >= system.nodeCount())
    throw std::out_of_range("bearing at node " + std::to_string(node) + " of a " +
                            std::to_string(system.nodeCount()) + "-node rotor");
  const int x = lateralDof(node, kDofX), y = lateralDof(node, kDofY);
  system.stiffness(x, x) += bearing.kxx_N_m;
  system.stiffness(x, y) += bearing.kxy_N_m;
  system.stiffness(y, x) += bearing.kyx_N_m;
  system.stiffness(y, y) += bearing.kyy_N_m;
  system.damping(x, x) += bearing.cxx_N_s_m;
  system.damping(x, y) += bearing.cxy_N_s_m;
  system.damping(y, x) += bearing.cyx_N_s_m;
  system.damping(y, y) += bearing.cyy_N_s_m;
}

RotorLinearModel::RotorLinearModel(const RotorDescription& rotor, const RotorMesh& mesh,
                                   MassDiscretisation mass_discretisation)
    : node_count_(static_cast<int>(mesh.nodes.size())),
      mass_discretisation_(mass_discretisation) {
  const int n = dofCount();
  system_.mass = Eigen::MatrixXd::Zero(n, n);
  system_.damping = Eigen::MatrixXd::Zero(n, n);
  system_.gyroscopic = Eigen::MatrixXd::Zero(n, n);
  system_.stiffness = Eigen::MatrixXd::Zero(n, n);
  torsional_inertia_ = Eigen::VectorXd::Zero(node_count_);
  torsional_mass_ = Eigen::MatrixXd::Zero(node_count_, node_count_);
  torsional_stiffness_ = Eigen::MatrixXd::Zero(node_count_, node_count_);
  const bool lumped = mass_discretisation == MassDiscretisation::Lumped;

  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const ShaftBeamElement beam(mesh.elements[e], static_cast<int>(e), node_count_,
                                mass_discretisation);
    beam.scatterLateral(beam.mass(), system_.mass);
    beam.scatterLateral(beam.gyroscopic(), system_.gyroscopic);
    beam.scatterLateral(beam.stiffness(), system_.stiffness);
    beam.scatterLateral(beam.damping(), system_.damping);
    beam.scatterTorsional(beam.torsionalStiffness(), torsional_stiffness_);
    for (int end = 0; end < 2; ++end)
      torsional_inertia_(beam.dofMap().torsional(end)) +=
          beam.matrices().lumped_torsional_inertia_kg_m2;
    if (!lumped) beam.scatterTorsional(beam.matrices().torsional_mass, torsional_mass_);
    elements_.push_back(beam);
  }

  for (int node = 0; node < node_count_; ++node)
    for (const int disk_index : mesh.nodes[node].disks) {
      const auto& disk = rotor.disks.at(disk_index);
      AssembledDisk placed{disk_index, node,
                           rigidDiskMatrices(disk.mass_kg, disk.diametral_inertia_kg_m2,
                                             disk.polar_inertia_kg_m2)};
      const int d = lateralDof(node, 0);
      system_.mass.block<4, 4>(d, d) += placed.matrices.mass;
      system_.gyroscopic.block<4, 4>(d, d) += placed.matrices.gyroscopic;
      torsional_inertia_(node) += disk.polar_inertia_kg_m2;
      if (!lumped) torsional_mass_(node, node) += disk.polar_inertia_kg_m2;
      disks_.push_back(placed);
    }
  if (lumped) torsional_mass_ = torsional_inertia_.asDiagonal();
}

Eigen::VectorXd RotorLinearModel::gravityLoad(double gravity_x_m_s2, double gravity_y_m_s2) const {
  Eigen::VectorXd load = Eigen::VectorXd::Zero(dofCount());
  for (const auto& element : elements_) {
    // The lumped model's weight is its diagonal mass times g, node by node.
    if (mass_discretisation_ == MassDiscretisation::Lumped) {
      for (const int first : {0, kDofsPerNode}) {
        const int node = element.dofMap().node(first / kDofsPerNode);
        load(lateralDof(node, kDofX)) += element.mass()(first, first) * gravity_x_m_s2;
        load(lateralDof(node, kDofY)) += element.mass()(first, first) * gravity_y_m_s2;
      }
    } else {
      const double mass_per_length = element.massPerLength_kg_m();
      element.scatterLateral(uniformLoadVector(element.length_m(), mass_per_length * gravity_x_m_s2,
                                               mass_per_length * gravity_y_m_s2),
                             load);
    }
  }
  for (const auto& disk : disks_) {
    load(lateralDof(disk.node, kDofX)) += disk.matrices.mass(0, 0) * gravity_x_m_s2;
    load(lateralDof(disk.node, kDofY)) += disk.matrices.mass(1, 1) * gravity_y_m_s2;
  }
  return load;
}

void RotorLinearModel::addGyroscopicForce(const Eigen::VectorXd& node_spin_rad_s,
                                          const Eigen::VectorXd& velocity,
                                          Eigen::VectorXd& generalised_force) const {
  if (node_spin_rad_s.size() != node_count_ || velocity.size() != dofCount() ||
      generalised_force.size() != dofCount())
    throw std::invalid_argument("addGyroscopicForce: vector sizes do not match the rotor");
  for (const auto& element : elements_) {
    const BeamDofMap& dofs = element.dofMap();
    const double spin = (node_spin_rad_s(dofs.node_a) + node_spin_rad_s(dofs.node_b)) / 2;
    const ElementVector force = -(spin * element.gyroscopic() * element.gatherLateral(velocity));
    element.scatterLateral(force, generalised_force);
  }
  for (const auto& disk : disks_) {
    const int d = lateralDof(disk.node, 0);
    generalised_force.segment<4>(d).noalias() -=
        node_spin_rad_s(disk.node) * disk.matrices.gyroscopic * velocity.segment<4>(d);
  }
}

}  // namespace rotordrop::direct
