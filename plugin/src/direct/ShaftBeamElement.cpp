#include "rotordrop/direct/ShaftBeamElement.h"

#include <stdexcept>
#include <string>

namespace rotordrop::direct {

ShaftBeamElement::ShaftBeamElement(const BeamElementMesh& element, int mesh_element, int node_count,
                                   MassDiscretisation mass_discretisation)
    : mesh_element_(mesh_element),
      dof_map_{element.node_a, element.node_b},
      length_m_(element.length_m),
      mass_per_length_kg_m_(element.properties.density_kg_m3 * element.properties.area_m2),
      stiffness_damping_s_(element.properties.stiffness_damping_s),
      mass_discretisation_(mass_discretisation) {
  if (element.node_b != element.node_a + 1 || element.node_a < 0 || element.node_b >= node_count)
    throw std::invalid_argument("rotor mesh element " + std::to_string(mesh_element) +
                                " does not join two consecutive nodes");
  matrices_ = timoshenkoBeamMatrices(element.length_m, element.properties);
  damping_ = stiffness_damping_s_ * matrices_.stiffness;
  const double kt = matrices_.torsional_stiffness_N_m_rad;
  torsional_stiffness_ << kt, -kt, -kt, kt;
  torsional_damping_N_m_s_rad_ = stiffness_damping_s_ * kt;
}

const ElementMatrix& ShaftBeamElement::mass() const {
  return mass_discretisation_ == MassDiscretisation::Lumped ? matrices_.lumped_mass : matrices_.mass;
}

const ElementMatrix& ShaftBeamElement::gyroscopic() const {
  return mass_discretisation_ == MassDiscretisation::Lumped ? matrices_.lumped_gyroscopic
                                                            : matrices_.gyroscopic;
}

BeamForce ShaftBeamElement::generalizedForce(const BeamCoordinates& q) const {
  // The terms in this order and grouping: the paper cases and the shipped
  // flexible models are held bit for bit to the results of before.
  BeamForce out;
  out.lateral = -(matrices_.stiffness * q.lateral) - damping_ * q.lateral_rate;
  if (gyroscopicInForce()) {
    const double spin = 0.5 * (q.spin_rate[0] + q.spin_rate[1]);
    out.lateral -= spin * (matrices_.gyroscopic * q.lateral_rate);
  }
  const double torque_a =
      -matrices_.torsional_stiffness_N_m_rad * (q.spin_angle[0] - q.spin_angle[1]) -
      torsional_damping_N_m_s_rad_ * (q.spin_rate[0] - q.spin_rate[1]);
  out.torque << torque_a, -torque_a;
  return out;
}

BeamElasticEnergy ShaftBeamElement::elasticEnergy(const BeamCoordinates& q) const {
  BeamElasticEnergy out;
  out.bending_J = 0.5 * q.lateral.dot(matrices_.stiffness * q.lateral);
  const double twist = q.spin_angle[0] - q.spin_angle[1];
  out.torsion_J = 0.5 * matrices_.torsional_stiffness_N_m_rad * twist * twist;
  return out;
}

BeamEndMoments ShaftBeamElement::endMoments(const ElementVector& d) const {
  const ElementVector load = matrices_.stiffness * d;
  return {load.segment<2>(kDofThetaX).norm(), load.segment<2>(kDofsPerNode + kDofThetaX).norm()};
}

void ShaftBeamElement::scatterLateral(const ElementMatrix& local, Eigen::MatrixXd& global) const {
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) global(dof_map_.lateral(i), dof_map_.lateral(j)) += local(i, j);
}

void ShaftBeamElement::scatterLateral(const ElementVector& local, Eigen::VectorXd& global) const {
  for (int i = 0; i < 8; ++i) global(dof_map_.lateral(i)) += local(i);
}

ElementVector ShaftBeamElement::gatherLateral(const Eigen::VectorXd& global) const {
  ElementVector local;
  for (int i = 0; i < 8; ++i) local(i) = global(dof_map_.lateral(i));
  return local;
}

void ShaftBeamElement::scatterTorsional(const Eigen::Matrix2d& local, Eigen::MatrixXd& global) const {
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      global(dof_map_.torsional(i), dof_map_.torsional(j)) += local(i, j);
}

}  // namespace rotordrop::direct
