// The one-body rotor-node mobilizer (NodeMobilizer.h): its hand-written
// kinematics against a closed-form transform and numerical derivatives of
// it, and the node as one body against the same node as Simbody's chain of
// built-in mobilizers (Slider, Slider, Universal, Pin), which is the
// reference the single body replaces.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordrop/simbody/NodeMobilizer.h"
#include "rotordrop/simbody/RotorNodeBody.h"

namespace rotordrop {
namespace {

using namespace SimTK;

constexpr double kPosition_m = 0.4;

// A general (not small) configuration and motion, so that no term of H or
// HDot vanishes: tilts of 0.3 and -0.5 rad, a spin angle past 2 pi.
const double kQ[5] = {1.2e-3, -0.7e-3, 0.3, -0.5, 7.1};
const double kU[5] = {0.4, -0.25, 3.0, -2.0, 150.0};
const double kUDot[5] = {30.0, -12.0, 500.0, 800.0, -40.0};

NodeMassProperties unbalancedNode() {
  NodeMassProperties p;
  p.mass_kg = 3.5;
  p.diametral_inertia_kg_m2 = 0.021;
  p.polar_inertia_kg_m2 = 0.033;
  p.unbalance_kg_m = 4e-4;  // mass centre off the axis: couples all five DOF
  p.unbalance_phase_rad = 0.7;
  return p;
}

// One node on Ground with gravity and a constant force and torque on it.
struct NodeSystem {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  RotorNodeBody node;
  State state;

  explicit NodeSystem(RotorNodeBody::Realisation realisation)
      : node(matter.updGround(), kPosition_m, unbalancedNode(), "n", realisation) {
    Force::Gravity(forces, matter, Vec3(0, -9.81, 0));
    Force::ConstantForce(forces, node.body(), Vec3(0.01, 0.02, 0.03), Vec3(40, -25, 10));
    Force::ConstantTorque(forces, node.body(), Vec3(1.5, -2.0, 0.7));
    state = system.realizeTopology();
    set(kQ, kU);
    system.realize(state, Stage::Acceleration);
  }

  void set(const double* q, const double* u) {
    for (int d = 0; d < RotorNodeBody::kDofCount; ++d) {
      node.setQ(state, RotorNodeBody::Dof(d), q[d]);
      node.setU(state, RotorNodeBody::Dof(d), u[d]);
    }
  }
  double udot(int d) const {
    const auto dof = RotorNodeBody::Dof(d);
    return node.mobilizer(dof).getOneUDot(state, node.coordinateIndex(dof));
  }
};

Rotation aboutX(double a) {
  return Rotation(Mat33(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)), true);
}
Rotation aboutY(double a) {
  return Rotation(Mat33(std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)), true);
}
Rotation aboutZ(double a) {
  return Rotation(Mat33(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1), true);
}

// The angular velocity w of dR/dt = [w x] R from two rotations 2h apart.
Vec3 angularRate(const Rotation& before, const Rotation& after, const Rotation& now, double h) {
  const Mat33 W = (after.asMat33() - before.asMat33()) / (2 * h) * (~now).asMat33();
  return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

void expectNear(const Vec3& actual, const Vec3& expected, double tolerance, const char* what) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(actual[i], expected[i], tolerance) << what << "[" << i << "]";
}

TEST(NodeMobilizer, TransformIsLateralTranslationThenBodyFixedXYZRotation) {
  NodeSystem s(RotorNodeBody::Realisation::SingleBody);
  EXPECT_EQ(s.matter.getNumBodies(), 2);  // Ground and the node
  EXPECT_EQ(s.state.getNQ(), 5);
  const Transform& X = s.node.body().getBodyTransform(s.state);
  const Mat33 expected = (aboutX(kQ[2]) * aboutY(kQ[3]) * aboutZ(kQ[4])).asMat33();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(X.R().asMat33()(i, j), expected(i, j), 1e-15);
  expectNear(X.p(), Vec3(kQ[0], kQ[1], kPosition_m), 1e-16, "origin");
}

TEST(NodeMobilizer, VelocityIsTheDerivativeOfTheTransform) {
  // V = H u against X(q + h u) - X(q - h u): checks every column of H.
  NodeSystem s(RotorNodeBody::Realisation::SingleBody);
  const SpatialVec V = s.node.body().getBodyVelocity(s.state);
  const Transform X = s.node.body().getBodyTransform(s.state);
  const double h = 1e-6;
  Transform shifted[2];
  for (int side = 0; side < 2; ++side) {
    double q[5];
    for (int d = 0; d < 5; ++d) q[d] = kQ[d] + (side ? h : -h) * kU[d];
    s.set(q, kU);
    s.system.realize(s.state, Stage::Position);
    shifted[side] = s.node.body().getBodyTransform(s.state);
  }
  expectNear(V[0], angularRate(shifted[0].R(), shifted[1].R(), X.R(), h), 1e-6, "w");
  expectNear(V[1], (shifted[1].p() - shifted[0].p()) / (2 * h), 1e-9, "v");
}

TEST(NodeMobilizer, AccelerationIsTheDerivativeOfTheVelocity) {
  // A = H udot + HDot u against V along q(t) = q + t u + t^2/2 udot,
  // u(t) = u + t udot: checks HDot (the body hangs from Ground with F
  // parallel to it, so the body's spatial quantities are the mobilizer's).
  NodeSystem s(RotorNodeBody::Realisation::SingleBody);
  Vector udot(5);
  for (int d = 0; d < 5; ++d) udot[d] = kUDot[d];
  Vector_<SpatialVec> A;
  s.matter.calcBodyAccelerationFromUDot(s.state, udot, A);
  const SpatialVec& A_node = A[s.node.body().getMobilizedBodyIndex()];
  const double h = 1e-6;
  SpatialVec V[2];
  for (int side = 0; side < 2; ++side) {
    const double t = side ? h : -h;
    double q[5], u[5];
    for (int d = 0; d < 5; ++d) {
      q[d] = kQ[d] + t * kU[d] + t * t / 2 * kUDot[d];
      u[d] = kU[d] + t * kUDot[d];
    }
    s.set(q, u);
    s.system.realize(s.state, Stage::Velocity);
    V[side] = s.node.body().getBodyVelocity(s.state);
  }
  // The spin rate of 150 rad/s makes the centripetal terms large (~1e4):
  // the difference quotient is good to ~1e-5 of them.
  expectNear(A_node[0], (V[1][0] - V[0][0]) / (2 * h), 2e-3, "angular acceleration");
  expectNear(A_node[1], (V[1][1] - V[0][1]) / (2 * h), 1e-6, "origin acceleration");
}

TEST(NodeMobilizer, TransposedProductsAreTheTransposesOfHAndHDot) {
  // Simbody itself forms H and HDot column by column and never calls the
  // transposed products, so they are checked here: e_i . (H^T F) = (H e_i) . F.
  NodeSystem s(RotorNodeBody::Realisation::SingleBody);
  const NodeMobilizerImplementation& impl = NodeMobilizer::implementationOf(s.node.body());
  const SpatialVec F(Vec3(0.3, -1.7, 2.2), Vec3(-4.0, 0.9, 5.5));
  Real f[5], fdot[5];
  impl.multiplyByHTranspose(s.state, F, 5, f);
  impl.multiplyByHDotTranspose(s.state, F, 5, fdot);
  for (int i = 0; i < 5; ++i) {
    Real e[5] = {0, 0, 0, 0, 0};
    e[i] = 1;
    const SpatialVec column = impl.multiplyByHMatrix(s.state, 5, e);
    const SpatialVec column_dot = impl.multiplyByHDotMatrix(s.state, 5, e);
    EXPECT_NEAR(f[i], ~column[0] * F[0] + ~column[1] * F[1], 1e-14) << i;
    EXPECT_NEAR(fdot[i], ~column_dot[0] * F[0] + ~column_dot[1] * F[1], 1e-11) << i;
  }
}

TEST(NodeMobilizer, FittingTheTransformAndVelocityRecoversTheCoordinates) {
  NodeSystem s(RotorNodeBody::Realisation::SingleBody);
  const MobilizedBody& body = s.node.body();
  const Transform X_FM = body.getMobilizerTransform(s.state);
  const SpatialVec V_FM = body.getMobilizerVelocity(s.state);
  const double zero[5] = {0, 0, 0, 0, 0};
  s.set(zero, zero);
  body.setQToFitTransform(s.state, X_FM);
  s.system.realize(s.state, Stage::Position);
  body.setUToFitVelocity(s.state, V_FM);
  // The spin angle comes back modulo 2 pi (-pi, pi].
  const double spin = kQ[4] - 2 * Pi * std::round(kQ[4] / (2 * Pi));
  const double expected_q[5] = {kQ[0], kQ[1], kQ[2], kQ[3], spin};
  for (int d = 0; d < 5; ++d) {
    EXPECT_NEAR(body.getOneQ(s.state, d), expected_q[d], 1e-12) << d;
    EXPECT_NEAR(body.getOneU(s.state, d), kU[d], 1e-11 * (1 + std::abs(kU[d]))) << d;
  }
}

TEST(NodeMobilizer, SingleBodyMovesAndAcceleratesAsTheChainOfBuiltIns) {
  // The same state and loads through both realisations: the same body
  // transform, velocity, accelerations, udot and mass matrix, to rounding.
  NodeSystem single(RotorNodeBody::Realisation::SingleBody);
  NodeSystem chain(RotorNodeBody::Realisation::Chain);
  EXPECT_EQ(chain.matter.getNumBodies(), 5);  // Ground, 3 massless, the node
  const MobilizedBody& a = single.node.body();
  const MobilizedBody& b = chain.node.body();
  const Transform& Xa = a.getBodyTransform(single.state);
  const Transform& Xb = b.getBodyTransform(chain.state);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(Xa.R().asMat33()(i, j), Xb.R().asMat33()(i, j), 1e-15);
  expectNear(Xa.p(), Xb.p(), 1e-16, "origin");
  expectNear(a.getBodyVelocity(single.state)[0], b.getBodyVelocity(chain.state)[0], 1e-12, "w");
  expectNear(a.getBodyVelocity(single.state)[1], b.getBodyVelocity(chain.state)[1], 1e-14, "v");
  // Accelerations are ~1e4 (the spin's centripetal terms): rounding ~1e-11.
  expectNear(a.getBodyAcceleration(single.state)[0], b.getBodyAcceleration(chain.state)[0], 1e-9,
             "angular acceleration");
  expectNear(a.getBodyAcceleration(single.state)[1], b.getBodyAcceleration(chain.state)[1], 1e-11,
             "origin acceleration");
  for (int d = 0; d < 5; ++d)
    EXPECT_NEAR(single.udot(d), chain.udot(d), 1e-9 * (1 + std::abs(chain.udot(d)))) << d;
  // The chain's u are in the same order (x, y, theta_x, theta_y, spin).
  Matrix Ma, Mb;
  single.matter.calcM(single.state, Ma);
  chain.matter.calcM(chain.state, Mb);
  ASSERT_EQ(Ma.nrow(), 5);
  ASSERT_EQ(Mb.nrow(), 5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(Ma(i, j), Mb(i, j), 1e-15) << i << "," << j;
  EXPECT_NEAR(single.matter.calcKineticEnergy(single.state),
              chain.matter.calcKineticEnergy(chain.state),
              1e-14 * chain.matter.calcKineticEnergy(chain.state));
}

}  // namespace
}  // namespace rotordrop
