// The Simbody side of flexible 3-D rotors: node bodies, the Timoshenko beam
// element, 3-D force elements, static equilibrium and the linearisation,
// each checked against a closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "common/FlexibleTestModels.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RingContact.h"
#include "rotordrop/simbody/RotorNodeBody.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/simbody/SimbodyLinearization.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"
#include "rotordrop/simbody/TimoshenkoBeam.h"

namespace rotordrop {
namespace {

using namespace SimTK;

constexpr double kPi = 3.14159265358979323846;

// A system without gravity to put node bodies and elements in.
struct Bench {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
};

NodeMassProperties nodeMass(double mass_kg, double diametral_kg_m2, double polar_kg_m2) {
  NodeMassProperties p;
  p.mass_kg = mass_kg;
  p.diametral_inertia_kg_m2 = diametral_kg_m2;
  p.polar_inertia_kg_m2 = polar_kg_m2;
  return p;
}

TimoshenkoBeam::Properties beamProperties(double length_m, double outer_m, double inner_m,
                                          double damping_s = 0) {
  BeamElementMesh element;
  element.length_m = length_m;
  element.properties = beamSection(outer_m, inner_m, test::steel(damping_s));
  return TimoshenkoBeam::fromMesh(element);
}

TEST(RotorNodeBody, CoordinatesAreLateralPositionTiltsAndSpin) {
  Bench bench;
  NodeMassProperties mass = nodeMass(3, 0.02, 0.03);
  mass.unbalance_kg_m = 3e-4;
  mass.unbalance_phase_rad = 0.5;
  const RotorNodeBody node(bench.matter.updGround(), 0.4, mass, "n");
  State state = bench.system.realizeTopology();
  const double x = 1e-3, y = -2e-3, theta_x = 0.03, theta_y = -0.02, spin = 2.5;
  node.setQ(state, RotorNodeBody::X, x);
  node.setQ(state, RotorNodeBody::Y, y);
  node.setQ(state, RotorNodeBody::Tilt1, theta_x);
  node.setQ(state, RotorNodeBody::Tilt2, theta_y);
  node.setQ(state, RotorNodeBody::Spin, spin);
  node.setU(state, RotorNodeBody::Spin, 100);
  bench.system.realize(state, Stage::Velocity);
  EXPECT_EQ(bench.matter.getNumBodies(), 2);  // Ground and the node (one body)
  EXPECT_EQ(state.getNQ(), 5);
  const MobilizedBody& body = node.body();
  const Vec3 origin = body.getBodyOriginLocation(state);
  EXPECT_NEAR(origin[0], x, 1e-15);
  EXPECT_NEAR(origin[1], y, 1e-15);
  EXPECT_NEAR(origin[2], 0.4, 1e-15);
  const Vec3 axis(body.getBodyRotation(state).z());
  EXPECT_NEAR(axis[0], std::sin(theta_y), 1e-15);
  EXPECT_NEAR(axis[1], -std::sin(theta_x) * std::cos(theta_y), 1e-15);
  EXPECT_NEAR(axis[2], std::cos(theta_x) * std::cos(theta_y), 1e-15);
  EXPECT_NEAR(node.getSpinRate(state), 100, 1e-12);
  // Mass properties: m, unbalance offset at the phase, central inertia.
  const MassProperties& mp = body.getBodyMassProperties(state);
  EXPECT_DOUBLE_EQ(mp.getMass(), 3);
  EXPECT_NEAR(mp.getMassCenter()[0], 1e-4 * std::cos(0.5), 1e-18);
  EXPECT_NEAR(mp.getMassCenter()[1], 1e-4 * std::sin(0.5), 1e-18);
  const Inertia central = mp.calcCentralInertia();
  EXPECT_NEAR(central.getMoments()[0], 0.02, 1e-15);
  EXPECT_NEAR(central.getMoments()[2], 0.03, 1e-15);
  EXPECT_THROW(RotorNodeBody(bench.matter.updGround(), 0, nodeMass(1, 0.01, 0.03), "bad"),
               std::invalid_argument);
}

TEST(TimoshenkoBeam, DeformationIsTheNodeCoordinatesAndForcesAreItsEnergyGradient) {
  Bench bench;
  const RotorNodeBody a(bench.matter.updGround(), 0.1, nodeMass(2, 0.01, 0.015), "a");
  const RotorNodeBody b(bench.matter.updGround(), 0.35, nodeMass(2, 0.01, 0.015), "b");
  const TimoshenkoBeam beam(bench.forces, a.body(), b.body(), beamProperties(0.25, 0.04, 0.01));
  State state = bench.system.realizeTopology();
  // A deformed state with accumulated spin far beyond one turn.
  const double q[2][5] = {{2e-4, -1e-4, 3e-3, -2e-3, 1000.3}, {-1e-4, 3e-4, -1e-3, 4e-3, 1000.31}};
  for (int dof = 0; dof < 5; ++dof) {
    a.setQ(state, RotorNodeBody::Dof(dof), q[0][dof]);
    b.setQ(state, RotorNodeBody::Dof(dof), q[1][dof]);
  }
  bench.system.realize(state, Stage::Dynamics);
  const TimoshenkoBeam::Deformation d = beam.calcDeformation(state);
  EXPECT_NEAR(d.xz[0], q[0][0], 1e-17);
  EXPECT_NEAR(d.xz[1], q[0][3], 1e-15);   // dx/dz = theta_y
  EXPECT_NEAR(d.yz[1], -q[0][2], 1e-15);  // dy/dz = -theta_x
  EXPECT_NEAR(d.yz[2], q[1][1], 1e-17);
  EXPECT_NEAR(d.xz[3], q[1][3], 1e-15);
  EXPECT_NEAR(d.twist_rad, 0.01, 1e-5);  // relative spin, tilts change it only to 2nd order

  // Generalized forces J^T F against -dPE/dq by central differences, every q.
  Vector mobility_forces;
  bench.matter.multiplyBySystemJacobianTranspose(
      state, bench.system.getRigidBodyForces(state, Stage::Dynamics), mobility_forces);
  for (int i = 0; i < state.getNQ(); ++i) {
    State probe = state;
    const double h = 1e-7;
    probe.updQ()[i] += h;
    bench.system.realize(probe, Stage::Position);
    const double plus = beam.calcPotentialEnergy(probe);
    probe.updQ()[i] -= 2 * h;
    bench.system.realize(probe, Stage::Position);
    const double minus = beam.calcPotentialEnergy(probe);
    const double gradient = (plus - minus) / (2 * h);
    EXPECT_NEAR(mobility_forces[i], -gradient, 1e-6 * std::max(1.0, std::abs(gradient)))
        << "coordinate " << i;
  }
}

// A cantilever of N elements welded to the housing at z = 0, tip load P in x
// or y: tip deflection P L^3/(3EI) + P L/(kappa G A), cross-section rotation
// P L^2/(2EI) (theta_y for a load along x, -theta_x for a load along y).
TEST(TimoshenkoBeam, CantileverTipDeflectionIncludesShear) {
  const double L = 0.3, outer = 0.08, inner = 0.05, P = 2000;
  const int N = 4;
  for (int axis = 0; axis < 2; ++axis) {
    Bench bench;
    MobilizedBody::Weld root(bench.matter.updGround(), Transform(),
                             Body::Rigid(MassProperties(5, Vec3(0), Inertia(0.1))), Transform());
    std::vector<RotorNodeBody> nodes;
    std::vector<GeneralizedCoordinate> free;
    const TimoshenkoBeam::Properties p = beamProperties(L / N, outer, inner);
    for (int k = 1; k <= N; ++k) {
      nodes.emplace_back(bench.matter.updGround(), k * L / N, nodeMass(1, 0.01, 0.01),
                         "n" + std::to_string(k));
      for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1,
                             RotorNodeBody::Tilt2})
        free.push_back(nodes.back().coordinate(dof));
      TimoshenkoBeam(bench.forces, k == 1 ? static_cast<const MobilizedBody&>(root)
                                          : nodes[k - 2].body(),
                     nodes.back().body(), p);
    }
    Force::ConstantForce(bench.forces, nodes.back().updBody(), Vec3(0),
                         axis == 0 ? Vec3(P, 0, 0) : Vec3(0, P, 0));
    State state = bench.system.realizeTopology();
    const StaticEquilibriumResult result = solveStaticEquilibrium(bench.system, state, free);
    ASSERT_TRUE(result.converged);

    const double EI = p.youngs_modulus_Pa * p.second_moment_m4;
    const double kGA = p.shear_coefficient * p.shear_modulus_Pa * p.area_m2;
    const double bending = P * L * L * L / (3 * EI), shear = P * L / kGA;
    const double rotation = P * L * L / (2 * EI);
    const RotorNodeBody& tip = nodes.back();
    const double deflection = tip.getQ(state, axis == 0 ? RotorNodeBody::X : RotorNodeBody::Y);
    const double tip_rotation = axis == 0 ? tip.getQ(state, RotorNodeBody::Tilt2)
                                          : -tip.getQ(state, RotorNodeBody::Tilt1);
    std::printf("load along %c: tip %.9e m (closed form %.9e, shear share %.1f %%), rotation "
                "%.9e rad (%.9e); %d Newton iterations\n",
                axis == 0 ? 'x' : 'y', deflection, bending + shear,
                100 * shear / (bending + shear), tip_rotation, rotation, result.iterations);
    EXPECT_GT(shear, 0.05 * bending) << "the section must make shear visible";
    EXPECT_NEAR(deflection, bending + shear, 1e-7 * (bending + shear));
    EXPECT_NEAR(tip_rotation, rotation, 1e-7 * rotation);
    // The other plane stays undeformed.
    EXPECT_NEAR(tip.getQ(state, axis == 0 ? RotorNodeBody::Y : RotorNodeBody::X), 0, 1e-15);
  }
}

// One rigid disk node on isotropic springs k at z = +-a (MagneticBearings at
// axial offsets: translational stiffness 2k, tilt stiffness 2 k a^2). The
// tilt whirl frequencies solve w^2 - (Ip/Id) Omega w - k_theta/Id = 0:
// forward w_f > 0 and backward w_b < 0.
TEST(FlexibleRotorLinearization, RigidDiskWhirlFrequenciesFollowTheGyroscopicQuadratic) {
  const double m = 20, Ip = 0.4, Id = 0.25, k = 1e6, a = 0.15;
  const double k_theta = 2 * k * a * a;
  for (const double omega : {0.0, 300.0, 1000.0, 3000.0}) {
    Bench bench;
    RotorNodeBody node(bench.matter.updGround(), 0.5, nodeMass(m, Id, Ip), "disk");
    MagneticBearingDescription spring;
    spring.name = "spring";
    spring.stiffness_N_m = k;
    for (const double offset : {-a, a})
      MagneticBearing(bench.forces, node.body(), Vec3(0, 0, offset), bench.matter.getGround(),
                      Vec3(0, 0, 0.5 + offset), spring);
    State state = bench.system.realizeTopology();
    node.setU(state, RotorNodeBody::Spin, omega);
    std::vector<GeneralizedCoordinate> coordinates;
    for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1,
                           RotorNodeBody::Tilt2})
      coordinates.push_back(node.coordinate(dof));
    const LinearizedSystem linear = linearize(bench.system, state, coordinates);
    ASSERT_EQ(linear.A.rows(), 8);
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(linear.A);

    const double b = Ip / Id * omega;
    const double forward = (b + std::sqrt(b * b + 4 * k_theta / Id)) / 2;
    const double backward = (b - std::sqrt(b * b + 4 * k_theta / Id)) / 2;
    const double lateral = std::sqrt(2 * k / m);
    // For each eigenvalue i w (w > 0) the tilt mode's slopes (dx/dz, dy/dz) =
    // (theta_y, -theta_x) go round as (1, -i) e^{iwt} when the whirl is
    // forward (in the sense of spin) and as (1, i) when backward.
    double found_forward = NAN, found_backward = NAN;
    int lateral_count = 0;
    for (int i = 0; i < 8; ++i) {
      const std::complex<double> lambda = eigen.eigenvalues()[i];
      if (lambda.imag() <= 0) continue;
      EXPECT_NEAR(lambda.real(), 0, 1e-6 * std::abs(lambda));
      // A copy: eigenvectors() returns a temporary, a Block of it would dangle.
      const Eigen::VectorXcd v = eigen.eigenvectors().col(i);
      const std::complex<double> slope_x = v[3], slope_y = -v[2];
      const double tilt_share = std::abs(slope_x) + std::abs(slope_y);
      const double lateral_share = std::abs(v[0]) + std::abs(v[1]);
      if (lateral_share > tilt_share) {
        EXPECT_NEAR(lambda.imag(), lateral, 1e-6 * lateral);
        ++lateral_count;
        continue;
      }
      // Equal-frequency forward/backward pairs at Omega = 0 mix; classify only when spinning.
      const double direction = (slope_y / slope_x).imag();  // -1 forward, +1 backward
      if (omega == 0) {
        EXPECT_NEAR(lambda.imag(), forward, 1e-6 * forward);
        continue;
      }
      if (direction < 0) found_forward = lambda.imag();
      else found_backward = -lambda.imag();
      EXPECT_NEAR(std::abs(direction), 1, 1e-6);
    }
    EXPECT_EQ(lateral_count, 2);
    if (omega > 0) {
      std::printf("Omega %6.0f rad/s: forward %.9f (%.9f), backward %.9f (%.9f) rad/s\n", omega,
                  found_forward, forward, found_backward, backward);
      EXPECT_NEAR(found_forward, forward, 1e-6 * forward);
      EXPECT_NEAR(found_backward, backward, 1e-6 * std::abs(backward));
    }
  }
}

// Pinned-pinned slender shaft (stiff lateral springs at both ends): the
// linearisation's bending frequencies converge from below (lumped masses) to
// the closed form of a simply supported Timoshenko beam with rotary inertia,
// for k = n pi / L the lower root of
//   (rho I rho / (kappa G)) w^4 - (rho A + rho I k^2 (1 + E / (kappa G))) w^2 + E I k^4 = 0,
// which for this slender shaft lies within 0.2 % below Euler-Bernoulli
// (n pi / L)^2 sqrt(EI / rho A).
TEST(FlexibleRotorLinearization, PinnedPinnedFrequenciesConvergeToTheBeamTheory) {
  const double L = 1.0, d = 0.02;
  const MaterialDescription material = test::steel();
  const BeamSectionProperties section = beamSection(d, 0, material);
  const double E = material.youngs_modulus_Pa, G = material.shear_modulus_Pa;
  const double rho = material.density_kg_m3, kappa = section.shear_coefficient;
  const double A = section.area_m2, I = section.second_moment_m4;
  auto timoshenko = [&](int n) {
    const double k = n * kPi / L;
    const double a = rho * I * rho / (kappa * G);
    const double b = rho * A + rho * I * k * k * (1 + E / (kappa * G));
    const double c = E * I * k * k * k * k;
    return std::sqrt((b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  };
  double previous_error[2] = {-1, -1};
  double error[2] = {0, 0};
  for (const int elements : {4, 8, 16, 32}) {
    ModelDescription model;
    model.gravity_m_s2[0] = 0;
    model.materials = {material};
    RotorDescription rotor;
    rotor.name = "beam";
    rotor.sections = {test::section("beam", L, d, 0, elements)};
    rotor.start_at_equilibrium = false;
    model.rotors = {rotor};
    test::meshRotor(model, {});
    for (const double end : {0.0, L})
      model.magnetic_bearings.push_back(
          test::magnet("pin" + std::to_string(int(end)), test::nodeStation(model, end), 1e11, 0));
    SimbodyRotorModel simbody(model);
    const State state = simbody.makeInitialState();
    const LinearizedSystem linear =
        linearize(simbody.system(), state, simbody.equilibriumCoordinates());
    const int n_q = 4 * (elements + 1);
    ASSERT_EQ(linear.A.rows(), 2 * n_q);
    EXPECT_NEAR((linear.A.topRightCorner(n_q, n_q) - Eigen::MatrixXd::Identity(n_q, n_q))
                    .lpNorm<Eigen::Infinity>(), 0, 1e-6) << "qdot = u";
    // Undamped and not spinning: x = [q; u] with udot = -(M^-1 K) q, so the
    // squared frequencies are the eigenvalues of -A21, a far better
    // conditioned problem than A itself (whose spread is the square root of
    // the pins' stiffness ratio, enough to cost the first-order eigensolver
    // four digits).
    const Eigen::MatrixXd stiffness_over_mass = -linear.A.bottomLeftCorner(n_q, n_q);
    const Eigen::VectorXcd squared =
        Eigen::EigenSolver<Eigen::MatrixXd>(stiffness_over_mass, false).eigenvalues();
    std::vector<double> frequencies;
    for (int i = 0; i < squared.size(); ++i) {
      // (x-z and y-z modes are a double eigenvalue, which round-off in the
      // differences may split into a complex pair of this size.)
      EXPECT_NEAR(squared[i].imag(), 0, 1e-7 * std::abs(squared[i]));
      frequencies.push_back(std::sqrt(std::max(0.0, squared[i].real())));
    }
    std::sort(frequencies.begin(), frequencies.end());
    // Each bending mode twice (x-z and y-z planes).
    for (int n = 1; n <= 2; ++n) {
      const double euler_bernoulli = std::pow(n * kPi / L, 2) * std::sqrt(E * I / (rho * A));
      const double exact = timoshenko(n);
      const double in_x = frequencies[2 * (n - 1)], in_y = frequencies[2 * (n - 1) + 1];
      EXPECT_NEAR(in_x, in_y, 1e-7 * exact) << "isotropic shaft";
      error[n - 1] = (in_x - exact) / exact;
      std::printf("%2d elements: mode %d %.6f rad/s: %+.5f %% from Timoshenko %.6f, %+.5f %% from "
                  "Euler-Bernoulli %.6f\n",
                  elements, n, in_x, 100 * error[n - 1], exact,
                  100 * (in_x - euler_bernoulli) / euler_bernoulli, euler_bernoulli);
      EXPECT_LT(error[n - 1], 0) << "lumped masses converge from below";
      EXPECT_LT(exact, euler_bernoulli);
      EXPECT_GT(exact, (1 - 2e-3) * euler_bernoulli);
      if (previous_error[n - 1] != -1)
        EXPECT_GT(error[n - 1], previous_error[n - 1]) << "refinement must approach the exact value";
      previous_error[n - 1] = error[n - 1];
    }
  }
  EXPECT_LT(std::abs(error[0]), 1e-5);
  EXPECT_LT(std::abs(error[1]), 2e-5);
}

// Offset points: a contact and a magnetic bearing whose shaft point is at an
// axial offset from the node's origin apply a moment (P - o) x F; the lateral
// position they see is that of the point, including the tilt's share.
TEST(FlexibleRotorElements, ForceAtAnAxialOffsetFromTheNodeAppliesAMoment) {
  const double a = 0.12, clearance = 2e-4, kc = 1e8;
  Bench bench;
  RotorNodeBody node(bench.matter.updGround(), 0.3, nodeMass(5, 0.05, 0.08), "n");
  RingContactDescription p;
  p.name = "contact";
  p.radial_clearance_m = clearance;
  p.contact_stiffness = kc;
  p.friction_law = FrictionLaw::None;
  const RingContact contact(bench.forces, node.body(), Vec3(0, 0, a), 0.02,
                            bench.matter.getGround(), Vec3(0, 0, 0.3 + a), p);
  State state = bench.system.realizeTopology();
  // Lateral x plus a tilt that moves the offset point further along +x, and
  // y tilt so that the contact normal is oblique.
  const double x = 1e-4, theta_y = 1.5e-3, theta_x = -0.4e-3;
  node.setQ(state, RotorNodeBody::X, x);
  node.setQ(state, RotorNodeBody::Tilt2, theta_y);
  node.setQ(state, RotorNodeBody::Tilt1, theta_x);
  bench.system.realize(state, Stage::Dynamics);
  const Vec3 point = node.body().findStationLocationInGround(state, Vec3(0, 0, a));
  const double lateral_x = point[0], lateral_y = point[1];
  const double distance = std::hypot(lateral_x, lateral_y);
  EXPECT_NEAR(lateral_x, x + a * std::sin(theta_y), 1e-15);
  const RingContact::Report report = contact.calcReport(state);
  EXPECT_NEAR(report.penetration_m, distance - clearance, 1e-15);
  ASSERT_GT(report.normal_force_N, 0);
  EXPECT_NEAR(report.normal_force_N, kc * (distance - clearance), 1e-9 * report.normal_force_N);
  const Vec3 n(lateral_x / distance, lateral_y / distance, 0);
  const Vec3 force = -report.normal_force_N * n;
  const Vec3 contact_point = point + report.shaft_arm_m * n;
  const Vec3 moment = (contact_point - node.body().getBodyOriginLocation(state)) % force;
  const SpatialVec& applied =
      bench.system.getRigidBodyForces(state, Stage::Dynamics)[node.body().getMobilizedBodyIndex()];
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(applied[1][i], force[i], 1e-9 * report.normal_force_N) << i;
    EXPECT_NEAR(applied[0][i], moment[i], 1e-9 * report.normal_force_N * a) << i;
  }
  EXPECT_NEAR(applied[0][1], -a * report.normal_force_N * n[0], 1e-3 * a * report.normal_force_N)
      << "mostly the axial arm times the force";

  // The same for an AMB at the offset point (no contact this time).
  Bench amb_bench;
  RotorNodeBody amb_node(amb_bench.matter.updGround(), 0.3, nodeMass(5, 0.05, 0.08), "n");
  const double k = 2e6;
  MagneticBearingDescription amb_description;
  amb_description.name = "amb";
  amb_description.stiffness_N_m = k;
  const MagneticBearing amb(amb_bench.forces, amb_node.body(), Vec3(0, 0, -a),
                            amb_bench.matter.getGround(), Vec3(0, 0, 0.3 - a), amb_description);
  State amb_state = amb_bench.system.realizeTopology();
  amb_node.setQ(amb_state, RotorNodeBody::X, x);
  amb_node.setQ(amb_state, RotorNodeBody::Tilt2, theta_y);
  amb_bench.system.realize(amb_state, Stage::Dynamics);
  const Vec3 amb_point = amb_node.body().findStationLocationInGround(amb_state, Vec3(0, 0, -a));
  const Vec3 amb_force(-k * amb_point[0], -k * amb_point[1], 0);
  const Vec3 amb_moment = (amb_point - amb_node.body().getBodyOriginLocation(amb_state)) % amb_force;
  const SpatialVec& amb_applied = amb_bench.system.getRigidBodyForces(
      amb_state, Stage::Dynamics)[amb_node.body().getMobilizedBodyIndex()];
  EXPECT_NEAR(amb.calcForce(amb_state)[0], amb_force[0], 1e-12 * std::abs(amb_force[0]));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(amb_applied[1][i], amb_force[i], 1e-9 * std::abs(amb_force[0])) << i;
    EXPECT_NEAR(amb_applied[0][i], amb_moment[i], 1e-9 * std::abs(amb_force[0]) * a) << i;
  }
  EXPECT_GT(std::abs(amb_moment[1]), 0.5 * a * std::abs(amb_force[0]));
}

// Static equilibrium of the flexible rig on its AMBs under gravity: the
// bearing forces carry the weight (force and moment balance), the races sit
// at m g / Kb on their supports, and every acceleration vanishes.
TEST(FlexibleRotorModel, StaticEquilibriumBearingReactionsCarryTheWeight) {
  ModelDescription model = test::flexibleRig(6);
  model.rotors[0].initial_spin_rad_s = 200;
  for (auto& s : model.stations) s.initial_spin_rad_s = 200;
  SimbodyRotorModel simbody(model);
  State state = simbody.makeInitialState();  // start_at_equilibrium
  simbody.system().realize(state, Stage::Acceleration);
  const double g = model.gravity_m_s2[0];
  const RotorMesh& mesh = model.rotor_meshes[0];
  double mass = 0, moment = 0;
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k) {
    const double m = mesh.lumpedInertia(static_cast<int>(k), model.rotors[0]).mass_kg;
    mass += m;
    moment += m * mesh.nodes[k].position_m;
  }
  Vec2 reaction(0);
  double reaction_moment = 0;
  for (const auto& b : model.magnetic_bearings) {
    const Vec2 force = static_cast<const MagneticBearing&>(simbody.element(b.name)).calcForce(state);
    reaction += force;
    reaction_moment += force[0] * model.stations[model.stationIndex(b.station)].position_m;
  }
  std::printf("weight %.9f N, bearing reactions %.9f N, %.3g N across; moments %.9f / %.9f N m\n",
              mass * g, -reaction[0], reaction[1], moment * g, -reaction_moment);
  EXPECT_NEAR(-reaction[0], mass * g, 1e-9 * mass * g);
  EXPECT_NEAR(reaction[1], 0, 1e-9 * mass * g);
  EXPECT_NEAR(-reaction_moment, moment * g, 1e-9 * moment * g);
  for (std::size_t r = 0; r < simbody.races().size(); ++r)
    EXPECT_NEAR(simbody.races()[r].getQ(state)[1],
                model.races[r].mass_kg * g / model.race_supports[r].stiffness_N_m, 1e-15);
  const Vector& udot = state.getUDot();
  for (const auto& c : simbody.equilibriumCoordinates())
    EXPECT_NEAR(udot[c.body.getFirstUIndex(state) + c.u], 0, 1e-6) << c.label;
  // The node sags towards +x (gravity) and the spin speeds are as given.
  EXPECT_GT(simbody.nodes()[3].getQ(state, RotorNodeBody::X), 0);
  EXPECT_NEAR(simbody.sample(state).stations[3].spin_rad_s, 200, 1e-12);
}

// Undamped, frictionless flexible rotor with no bearing but its rings,
// dropped under gravity: it bounces in the races and the total energy
// (kinetic + gravity + elastic beams, supports and contacts) is constant.
TEST(FlexibleRotorModel, UndampedBouncingFlexibleRotorConservesEnergy) {
  ModelDescription model = test::flexibleRig(6);
  model.magnetic_bearings.clear();
  model.rotors[0].start_at_equilibrium = false;
  SimbodyRotorModel simbody(model);
  RungeKuttaMersonIntegrator integrator(simbody.system());
  integrator.setAccuracy(1e-10);
  TimeStepper stepper(simbody.system(), integrator);
  stepper.initialize(simbody.makeInitialState());
  double total_mass_kg = 0;
  for (std::size_t k = 0; k < model.rotor_meshes[0].nodes.size(); ++k)
    total_mass_kg += model.rotor_meshes[0].lumpedInertia(static_cast<int>(k), model.rotors[0]).mass_kg;
  for (const auto& r : model.races) total_mass_kg += r.mass_kg;
  const double energy_scale_J = 9.81 * 0.25e-3 * total_mass_kg;
  const double initial_energy_J = simbody.system().calcEnergy(stepper.getState());
  double worst_drift_J = 0, peak_beam_energy_J = 0;
  int contact_episodes = 0;
  bool in_contact = false;
  for (double t = 1e-4; t <= 0.02 + 1e-12; t += 1e-4) {
    stepper.stepTo(t);
    const State& state = stepper.getState();
    worst_drift_J = std::max(worst_drift_J,
                             std::abs(simbody.system().calcEnergy(state) - initial_energy_J));
    double beam_energy = 0;
    for (const auto& beam : simbody.beams()) beam_energy += beam.calcPotentialEnergy(state);
    peak_beam_energy_J = std::max(peak_beam_energy_J, beam_energy);
    const bool touching = simbody.contacts()[0].calcReport(state).normal_force_N > 0;
    if (touching && !in_contact) ++contact_episodes;
    in_contact = touching;
  }
  std::printf("episodes %d, drift %.3g J of scale %.3g J, peak beam energy %.3g J, %d steps\n",
              contact_episodes, worst_drift_J, energy_scale_J, peak_beam_energy_J,
              integrator.getNumStepsTaken());
  EXPECT_GE(contact_episodes, 2) << "the test must cover repeated bouncing";
  EXPECT_GT(peak_beam_energy_J, 1e-3 * energy_scale_J) << "the shaft must bend";
  EXPECT_LT(worst_drift_J, 1e-6 * energy_scale_J);
}

// The engine runs a flexible model end to end: samples report every node
// station's lateral position and spin, the AMBs fail on schedule and the
// rotor lands in its races, and a perturbation moves a node's x by dx.
TEST(FlexibleRotorModel, EngineRunsAFlexibleDropWithFailureAndPerturbation) {
  ModelDescription model = test::flexibleRig(4);
  model.rotors[0].initial_spin_rad_s = 300;
  for (auto& s : model.stations) s.initial_spin_rad_s = 300;
  model.simulation = test::settings(IntegratorKind::RungeKuttaMersonAdaptive, 0.012, 1e-4, 1e-7);
  FailureEvent drop;
  drop.time_s = 0.002;
  drop.elements = {"amb1", "amb2"};
  model.failures = {drop};
  const Trajectory unperturbed = simulateWithSimbody(model);
  StatePerturbation kick;
  kick.time_s = 0.001;
  kick.body = test::nodeStation(model, 0.3);
  kick.dx_m = 1e-6;
  model.perturbations = {kick};
  const Trajectory perturbed = simulateWithSimbody(model);

  ASSERT_EQ(unperturbed.station_names.size(), model.rotor_meshes[0].nodes.size());
  const int mid = model.stationIndex(kick.body);
  const auto& start = unperturbed.samples.front();
  EXPECT_GT(start.stations[mid].x_m, 0) << "starts at the sag of its static equilibrium";
  EXPECT_NEAR(start.stations[mid].spin_rad_s, 300, 1e-9);
  // Before the kick the runs agree; 0.1 ms after it the node is about dx away.
  const std::size_t before = 9, after = 11;
  ASSERT_NEAR(perturbed.samples[before].time_s, 0.0009, 1e-12);
  EXPECT_EQ(perturbed.samples[before].stations[mid].x_m, unperturbed.samples[before].stations[mid].x_m);
  const double moved =
      perturbed.samples[after].stations[mid].x_m - unperturbed.samples[after].stations[mid].x_m;
  EXPECT_GT(moved, 0.3e-6);
  EXPECT_LT(moved, 1.5e-6);
  // After the failure the rotor falls and the contacts close.
  double peak_force = 0;
  for (const auto& sample : unperturbed.samples)
    for (const auto& c : sample.contacts) peak_force = std::max(peak_force, c.normal_force_N);
  EXPECT_GT(peak_force, 100);
  EXPECT_GT(unperturbed.samples.back().stations[mid].x_m, 0.2e-3);
}

}  // namespace
}  // namespace rotordrop
