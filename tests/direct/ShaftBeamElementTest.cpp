// The shaft's beam element contract (ShaftBeamElement.h): its DOF map, its
// matrices scattered through it into the rotor's global ones, the free
// shaft's rigid-body null space, and its generalized force against the
// matrices it returns.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <stdexcept>

#include "direct/BeamTestModels.h"
#include "rotordrop/direct/RotorLinearModel.h"
#include "rotordrop/direct/ShaftBeamElement.h"
#include "rotordrop/direct/TimoshenkoBeamElement.h"

namespace rotordrop::direct {
namespace {

using test::friswellSteel;
using test::uniformShaft;

/// A free-free shaft of two elements of different length and section
/// (0.3 m of 60 mm, then 0.5 m of an 80 / 30 mm tube), so that the two
/// elements' matrices differ and a block put at the wrong node shows.
RotorDescription steppedShaft() {
  RotorDescription rotor = uniformShaft(0.3, 0.06, 1);
  ShaftSectionDescription tube = rotor.sections[0];
  tube.length_m = 0.5;
  tube.outer_diameter_m = 0.08;
  tube.inner_diameter_m = 0.03;
  rotor.sections.push_back(tube);
  return rotor;
}

MaterialDescription dampedSteel() {
  MaterialDescription steel = friswellSteel();
  steel.stiffness_damping_s = 3e-5;
  return steel;
}

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

TEST(ShaftBeamElementTest, DofMapNamesTheTwoNodesCoordinates) {
  const RotorDescription rotor = steppedShaft();
  const RotorMesh mesh = buildRotorMesh(rotor, {friswellSteel()}, {});
  ASSERT_EQ(mesh.elements.size(), 2u);
  const ShaftBeamElement second(mesh.elements[1], 1, 3, MassDiscretisation::Consistent);
  const BeamDofMap& dofs = second.dofMap();
  EXPECT_EQ(dofs.node_a, 1);
  EXPECT_EQ(dofs.node_b, 2);
  // Node 1's (x, y, theta_x, theta_y) are global 4 .. 7, node 2's 8 .. 11.
  const int expected_lateral[8] = {4, 5, 6, 7, 8, 9, 10, 11};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(dofs.lateral(i), expected_lateral[i]) << i;
  EXPECT_EQ(dofs.torsional(0), 1);
  EXPECT_EQ(dofs.torsional(1), 2);
  EXPECT_EQ(second.meshElement(), 1);
  EXPECT_DOUBLE_EQ(second.length_m(), 0.5);
}

TEST(ShaftBeamElementTest, RefusesAnElementThatDoesNotJoinConsecutiveNodes) {
  const RotorMesh mesh = buildRotorMesh(steppedShaft(), {friswellSteel()}, {});
  BeamElementMesh skipping = mesh.elements[0];
  skipping.node_b = 2;
  EXPECT_THROW(ShaftBeamElement(skipping, 0, 3, MassDiscretisation::Lumped), std::invalid_argument);
  // Node 2 of a two-node mesh does not exist.
  EXPECT_THROW(ShaftBeamElement(mesh.elements[1], 1, 2, MassDiscretisation::Lumped),
               std::invalid_argument);
}

// The rotor's global matrices are the elements' 8 x 8 blocks at rows and
// columns 4 node_a .. 4 node_a + 7, added where they overlap (node 1's
// 4 x 4 block holds both), and its torsion matrices k_t [[1, -1], [-1, 1]]
// at (node_a, node_b). The blocks here come from timoshenkoBeamMatrices
// directly and are placed by hand, not through the element.
TEST(ShaftBeamElementTest, AssembledMatricesAreTheBlocksAtTheNodesOffsets) {
  const RotorDescription rotor = steppedShaft();
  const MaterialDescription steel = dampedSteel();
  const RotorMesh mesh = buildRotorMesh(rotor, {steel}, {});
  for (const auto mass : {MassDiscretisation::Lumped, MassDiscretisation::Consistent}) {
    const RotorLinearModel model(rotor, mesh, mass);
    ASSERT_EQ(model.dofCount(), 12);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(12, 12), m = k, g = k, c = k;
    Eigen::MatrixXd kt = Eigen::MatrixXd::Zero(3, 3);
    for (int e = 0; e < 2; ++e) {
      const BeamElementMatrices blocks =
          timoshenkoBeamMatrices(mesh.elements[e].length_m, mesh.elements[e].properties);
      const int first = 4 * e;  // element e joins nodes e and e + 1
      k.block<8, 8>(first, first) += blocks.stiffness;
      c.block<8, 8>(first, first) += steel.stiffness_damping_s * blocks.stiffness;
      m.block<8, 8>(first, first) +=
          mass == MassDiscretisation::Lumped ? blocks.lumped_mass : blocks.mass;
      g.block<8, 8>(first, first) +=
          mass == MassDiscretisation::Lumped ? blocks.lumped_gyroscopic : blocks.gyroscopic;
      const double torsion = blocks.torsional_stiffness_N_m_rad;
      kt.block<2, 2>(e, e) += torsion * (Eigen::Matrix2d() << 1, -1, -1, 1).finished();
    }
    EXPECT_LT(relativeDifference(model.stiffness(), k), 1e-15);
    EXPECT_LT(relativeDifference(model.damping(), c), 1e-15);
    EXPECT_LT(relativeDifference(model.mass(), m), 1e-15);
    EXPECT_LT(relativeDifference(model.gyroscopic(), g), 1e-15);
    EXPECT_LT(relativeDifference(model.torsionalStiffness(), kt), 1e-15);
    // Nothing couples node 0 and node 2: no element joins them.
    EXPECT_EQ(model.stiffness().topRightCorner(4, 4).norm(), 0.0);
    EXPECT_EQ(model.torsionalStiffness()(0, 2), 0.0);
  }
}

// A free-free shaft has exactly four rigid-body lateral motions (translation
// in x and y, rotation about x and y) and one torsional one (a common spin
// angle), whatever its elements: the assembled K gives them no force, and
// every other motion strains it.
TEST(ShaftBeamElementTest, FreeFreeShaftHasTheRigidBodyNullSpace) {
  const RotorDescription rotor = steppedShaft();
  const RotorMesh mesh = buildRotorMesh(rotor, {friswellSteel()}, {});
  const RotorLinearModel model(rotor, mesh, MassDiscretisation::Consistent);
  const Eigen::MatrixXd& k = model.stiffness();
  const int n = model.nodeCount();
  Eigen::MatrixXd rigid = Eigen::MatrixXd::Zero(model.dofCount(), 4);
  for (int node = 0; node < n; ++node) {
    const double z = mesh.nodes[node].position_m;
    rigid(lateralDof(node, kDofX), 0) = 1;  // translation in x
    rigid(lateralDof(node, kDofY), 1) = 1;  // translation in y
    // Rotation about y by 1 rad: x = z, theta_y = 1 (dx/dz = theta_y).
    rigid(lateralDof(node, kDofX), 2) = z;
    rigid(lateralDof(node, kDofThetaY), 2) = 1;
    // Rotation about x by 1 rad: y = -z, theta_x = 1 (dy/dz = -theta_x).
    rigid(lateralDof(node, kDofY), 3) = -z;
    rigid(lateralDof(node, kDofThetaX), 3) = 1;
  }
  const double scale = k.cwiseAbs().maxCoeff();
  for (int r = 0; r < 4; ++r)
    EXPECT_LT((k * rigid.col(r)).norm(), 1e-12 * scale * rigid.col(r).norm()) << r;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> lateral(k);
  const Eigen::VectorXd& w2 = lateral.eigenvalues();  // ascending
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(w2[i]), 1e-9 * w2[w2.size() - 1]) << i;
  EXPECT_GT(w2[4], 1e-6 * w2[w2.size() - 1]);  // the fifth is a bending mode

  const Eigen::MatrixXd& kt = model.torsionalStiffness();
  EXPECT_LT((kt * Eigen::VectorXd::Ones(n)).norm(), 1e-12 * kt.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> torsion(kt);
  EXPECT_LT(std::abs(torsion.eigenvalues()[0]), 1e-9 * torsion.eigenvalues()[n - 1]);
  EXPECT_GT(torsion.eigenvalues()[1], 1e-6 * torsion.eigenvalues()[n - 1]);
}

// Its generalized force is -K d - C d' - Omega G d' (Omega the mean of the
// nodes' spins; lumped mass leaves G to the node bodies) and on the spin
// angles -k_t (phi_a - phi_b) - beta k_t (w_a - w_b), from the matrices it
// returns; C is beta K and k_t = G J / L of its section.
TEST(ShaftBeamElementTest, GeneralizedForceIsMinusKdMinusCdotMinusOmegaGdot) {
  const RotorDescription rotor = steppedShaft();
  const MaterialDescription steel = dampedSteel();
  const RotorMesh mesh = buildRotorMesh(rotor, {steel}, {});
  const BeamSectionProperties& section = mesh.elements[1].properties;
  BeamCoordinates q;
  q.lateral << 1e-4, -2e-4, 3e-3, -1e-3, -5e-5, 4e-4, -2e-3, 6e-4;
  q.lateral_rate << 0.02, -0.01, 0.3, 0.5, -0.04, 0.03, -0.2, 0.1;
  q.spin_angle << 0.7, 0.69;
  q.spin_rate << 1200, 1180;
  for (const auto mass : {MassDiscretisation::Lumped, MassDiscretisation::Consistent}) {
    const ShaftBeamElement beam(mesh.elements[1], 1, 3, mass);
    EXPECT_LT(relativeDifference(beam.damping(), steel.stiffness_damping_s * beam.stiffness()),
              1e-15);
    const double kt = section.shear_modulus_Pa * section.polar_moment_m4 / 0.5;
    EXPECT_NEAR(beam.torsionalStiffness_N_m_rad(), kt, 1e-12 * kt);
    EXPECT_NEAR(beam.torsionalDamping_N_m_s_rad(), steel.stiffness_damping_s * kt, 1e-12 * kt);

    ElementVector expected = -beam.stiffness() * q.lateral - beam.damping() * q.lateral_rate;
    if (mass == MassDiscretisation::Consistent) {
      EXPECT_TRUE(beam.gyroscopicInForce());
      expected -= 1190.0 * beam.gyroscopic() * q.lateral_rate;
    } else {
      EXPECT_FALSE(beam.gyroscopicInForce());
    }
    const BeamForce f = beam.generalizedForce(q);
    EXPECT_LT((f.lateral - expected).norm(), 1e-12 * expected.norm());
    const double torque_a = -kt * 0.01 - steel.stiffness_damping_s * kt * 20;
    EXPECT_NEAR(f.torque[0], torque_a, 1e-9 * std::abs(torque_a));
    EXPECT_EQ(f.torque[1], -f.torque[0]);

    const BeamElasticEnergy energy = beam.elasticEnergy(q);
    EXPECT_NEAR(energy.bending_J, 0.5 * q.lateral.dot(beam.stiffness() * q.lateral),
                1e-12 * energy.bending_J);
    EXPECT_NEAR(energy.torsion_J, 0.5 * kt * 0.01 * 0.01, 1e-9 * energy.torsion_J);
  }
  // The gyroscopic term is the consistent element's G: at rest in spin the
  // two discretisations' forces agree.
  q.spin_rate.setZero();
  const ShaftBeamElement lumped(mesh.elements[1], 1, 3, MassDiscretisation::Lumped);
  const ShaftBeamElement consistent(mesh.elements[1], 1, 3, MassDiscretisation::Consistent);
  EXPECT_EQ(lumped.generalizedForce(q).lateral, consistent.generalizedForce(q).lateral);
}

// Scattering and gathering through the DOF map are each other's transpose:
// v^T (scattered A) u = (gathered v)^T A (gathered u).
TEST(ShaftBeamElementTest, ScatterAndGatherAreTransposes) {
  const RotorMesh mesh = buildRotorMesh(steppedShaft(), {friswellSteel()}, {});
  const ShaftBeamElement beam(mesh.elements[1], 1, 3, MassDiscretisation::Consistent);
  Eigen::MatrixXd global = Eigen::MatrixXd::Zero(12, 12);
  beam.scatterLateral(beam.stiffness(), global);
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(12, -1, 2);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(12, 3, -0.5);
  const double direct_product = v.dot(global * u);
  const double through_map = beam.gatherLateral(v).dot(beam.stiffness() * beam.gatherLateral(u));
  EXPECT_NEAR(direct_product, through_map, 1e-12 * std::abs(through_map));
  // Node 0 is not the element's: its rows and columns stay empty.
  EXPECT_EQ(global.topRows(4).norm(), 0.0);
  EXPECT_EQ(global.leftCols(4).norm(), 0.0);
  Eigen::VectorXd load = Eigen::VectorXd::Zero(12);
  beam.scatterLateral(ElementVector::Ones().eval(), load);
  EXPECT_EQ(load.head(4).norm(), 0.0);
  EXPECT_EQ(load.tail(8), Eigen::VectorXd::Ones(8));
}

}  // namespace
}  // namespace rotordrop::direct
