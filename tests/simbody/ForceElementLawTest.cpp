// Each force element's law checked against its equation by hand, in a state
// chosen so every term is visible (cross-coupling, damping, signs).
#include <gtest/gtest.h>

#include <cmath>

#include "common/PlanarBench.h"
#include "rotordrop/simbody/FluidFilmBearing.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/RingContact.h"
#include "rotordrop/simbody/ShaftCoupling.h"

namespace rotordrop {
namespace {

using namespace SimTK;

using Bench = test::PlanarBench;

TEST(ForceElementLaw, FluidFilmBearingAppliesAllEightCoefficients) {
  Bench bench(1);
  FluidFilmBearingDescription c;
  c.name = "film";
  c.kxx_N_m = 1e6, c.kxy_N_m = 2e5, c.kyx_N_m = -3e5, c.kyy_N_m = 4e6;
  c.cxx_N_s_m = 10, c.cxy_N_s_m = 20, c.cyx_N_s_m = -30, c.cyy_N_s_m = 40;
  FluidFilmBearing bearing(bench.forces, bench.bodies[0], Vec3(0), Vec3(0), c);
  const State state = bench.at({Vec3(0.3, 1e-5, -2e-5)}, {Vec3(50, 0.01, 0.02)});
  const double x = 1e-5, y = -2e-5, vx = 0.01, vy = 0.02;
  const Vec3 load = bench.load(bearing, state, 0);
  EXPECT_NEAR(load[1], -(c.kxx_N_m * x + c.kxy_N_m * y) - (c.cxx_N_s_m * vx + c.cxy_N_s_m * vy), 1e-9);
  EXPECT_NEAR(load[2], -(c.kyx_N_m * x + c.kyy_N_m * y) - (c.cyx_N_s_m * vx + c.cyy_N_s_m * vy), 1e-9);
  EXPECT_NEAR(load[0], 0, 1e-12);
  EXPECT_NEAR(bearing.calcForce(state)[0], load[1], 1e-12);
}

TEST(ForceElementLaw, MagneticBearingAppliesNothingOnceFailed) {
  Bench bench(1);
  MagneticBearingDescription d;
  d.name = "amb";
  d.stiffness_N_m = 1.75e7;
  d.damping_N_s_m = 1000;
  MagneticBearing amb(bench.forces, bench.bodies[0], Vec3(0), Vec3(0), d);
  State state = bench.at({Vec3(0, 2e-6, 1e-6)}, {Vec3(0, -0.001, 0)});
  EXPECT_NEAR(bench.load(amb, state, 0)[1], -1.75e7 * 2e-6 + 1000 * 0.001, 1e-9);
  EXPECT_NEAR(amb.calcPotentialEnergyContribution(state), 0.5 * 1.75e7 * 5e-12, 1e-15);
  amb.setFailed(state, true);
  bench.system.realize(state, Stage::Velocity);
  EXPECT_EQ(bench.load(amb, state, 0), Vec3(0));
  EXPECT_EQ(amb.calcPotentialEnergyContribution(state), 0.0);
}

TEST(ForceElementLaw, ShaftCouplingIsTheCurvatureSpringOfThePaperAndTorsionBetweenNeighbours) {
  Bench bench(3);
  ShaftCouplingDescription p;
  p.name = "shaft";
  p.bending_stiffness_N_m = 114e6;
  p.bending_damping_N_s_m = 1646.9;
  p.torsional_stiffness_N_m_rad = 1e6;
  p.torsional_damping_N_m_s_rad = 15.56;
  ShaftCoupling shaft(bench.forces, {bench.bodies[0], bench.bodies[1], bench.bodies[2]}, p);
  const State state = bench.at({Vec3(0.001, 1e-6, 0), Vec3(0.0, 3e-6, 1e-6), Vec3(-0.002, 2e-6, 0)},
                               {Vec3(2300, 0.01, 0), Vec3(2301, 0, 0), Vec3(2299, 0, -0.01)});
  // Curvature k = r1 - 2 r2 + r3 and its rate.
  const double kx = 1e-6 - 6e-6 + 2e-6, ky = 0 - 2e-6 + 0;
  const double kx_rate = 0.01, ky_rate = -0.01;
  const double fx = p.bending_stiffness_N_m * kx + p.bending_damping_N_s_m * kx_rate;
  const double fy = p.bending_stiffness_N_m * ky + p.bending_damping_N_s_m * ky_rate;
  const double weights[3] = {1, -2, 1};
  for (int i = 0; i < 3; ++i) {
    const Vec3 load = bench.load(shaft, state, i);
    EXPECT_NEAR(load[1], -weights[i] * fx, 1e-6) << "station " << i;
    EXPECT_NEAR(load[2], -weights[i] * fy, 1e-6) << "station " << i;
  }
  const double t01 = -p.torsional_stiffness_N_m_rad * 0.001 - p.torsional_damping_N_m_s_rad * (2300 - 2301);
  const double t12 = -p.torsional_stiffness_N_m_rad * 0.002 - p.torsional_damping_N_m_s_rad * (2301 - 2299);
  EXPECT_NEAR(bench.load(shaft, state, 0)[0], t01, 1e-9);
  EXPECT_NEAR(bench.load(shaft, state, 1)[0], -t01 + t12, 1e-9);
  EXPECT_NEAR(bench.load(shaft, state, 2)[0], -t12, 1e-9);
}

TEST(ForceElementLaw, ShaftTwistDoesNotWrapAfterManyRevolutions) {
  Bench bench(2);
  ShaftCouplingDescription p;
  p.name = "shaft";
  p.torsional_stiffness_N_m_rad = 1e6;
  ShaftCoupling shaft(bench.forces, {bench.bodies[0], bench.bodies[1]}, p);
  const double turns = 2 * M_PI * 1000;
  const State state = bench.at({Vec3(turns + 0.001, 0, 0), Vec3(turns, 0, 0)}, {Vec3(0), Vec3(0)});
  EXPECT_NEAR(bench.load(shaft, state, 0)[0], -1e6 * 0.001, 1e-3);
}

TEST(ForceElementLaw, RaceSupportDragOpposesSpinWithTheSupportLoad) {
  Bench bench(1);
  RaceSupportDescription p;
  p.name = "support";
  p.stiffness_N_m = 1e7;
  p.damping_N_s_m = 200;
  p.torsional_damping_N_m_s_rad = 1e-4;
  p.drag_coefficient = 0.0015;
  p.drag_radius_m = 0.06375;
  RaceSupport support(bench.forces, bench.bodies[0], Vec3(0), p);
  const State state = bench.at({Vec3(0, 3e-6, -4e-6)}, {Vec3(100, 0, 0)});
  const Vec3 load = bench.load(support, state, 0);
  EXPECT_NEAR(load[1], -30, 1e-9);
  EXPECT_NEAR(load[2], 40, 1e-9);
  const double regularized_sign = 100 / std::sqrt(100.0 * 100 + 1e-4);
  EXPECT_NEAR(load[0], -1e-4 * 100 - 0.0015 * 50 * 0.06375 * regularized_sign, 1e-12);
}

class RingContactLaw : public ::testing::Test {
 protected:
  static constexpr double kRadius_m = 0.0635, kClearance_m = 0.25e-3;
  RingContactDescription properties(NormalForceLaw law) const {
    RingContactDescription p;
    p.name = "contact";
    p.radial_clearance_m = kClearance_m;
    p.normal_law = law;
    p.contact_stiffness = law == NormalForceLaw::LinearSpringDamper ? 5e8 : 1e11;
    p.hertz_exponent = law == NormalForceLaw::LinearSpringDamper ? 1 : 1.5;
    p.contact_damping_N_s_m = law == NormalForceLaw::HertzHuntCrossley ? 0 : 200;
    p.hunt_crossley_damping_s_m = law == NormalForceLaw::HertzHuntCrossley ? 0.2 : 0;
    p.friction_law = FrictionLaw::None;
    return p;
  }
  // Shaft displaced along the direction at angle psi by clearance + delta,
  // moving outward at rate; ring at rest in the housing.
  RingContact::Report report(NormalForceLaw law, double delta_m, double rate_m_s,
                             double psi = 0.7) {
    Bench bench(1);
    RingContact contact(bench.forces, bench.bodies[0], Vec3(0), kRadius_m,
                        bench.matter.getGround(), Vec3(0), properties(law));
    const double d = kClearance_m + delta_m;
    const State state =
        bench.at({Vec3(0, d * std::cos(psi), d * std::sin(psi))},
                 {Vec3(0, rate_m_s * std::cos(psi), rate_m_s * std::sin(psi))});
    return contact.calcReport(state);
  }
};

TEST_F(RingContactLaw, LinearLawIsStiffnessPlusDampingOfThePenetration) {
  const auto r = report(NormalForceLaw::LinearSpringDamper, 2e-6, 0.05);
  EXPECT_NEAR(r.penetration_m, 2e-6, 1e-15);
  EXPECT_NEAR(r.penetration_rate_m_s, 0.05, 1e-12);
  EXPECT_NEAR(r.normal_force_N, 5e8 * 2e-6 + 200 * 0.05, 1e-6);
  EXPECT_NEAR(r.normal[0], std::cos(0.7), 1e-12);
}

TEST_F(RingContactLaw, HertzLawsUseThePowerOfThePenetration) {
  const double delta = 3e-6, rate = 0.02;
  EXPECT_NEAR(report(NormalForceLaw::HertzViscous, delta, rate).normal_force_N,
              1e11 * std::pow(delta, 1.5) + 200 * rate, 1e-6);
  EXPECT_NEAR(report(NormalForceLaw::HertzHuntCrossley, delta, rate).normal_force_N,
              1e11 * std::pow(delta, 1.5) * (1 + 1.5 * 0.2 * rate), 1e-6);
}

TEST_F(RingContactLaw, NoForceInTheGapAndNeverAPull) {
  EXPECT_EQ(report(NormalForceLaw::LinearSpringDamper, -1e-9, -1.0).normal_force_N, 0.0);
  EXPECT_EQ(report(NormalForceLaw::LinearSpringDamper, -1e-9, +1.0).normal_force_N, 0.0);
  // Separating fast while still overlapping: damping would pull; it must not.
  EXPECT_EQ(report(NormalForceLaw::LinearSpringDamper, 1e-7, -10.0).normal_force_N, 0.0);
}

TEST(ForceElementLaw, ContactEnergyNeedsOnlyPositions) {
  Bench bench(1);
  RingContactDescription p;
  p.name = "contact";
  p.radial_clearance_m = 1e-4;
  p.contact_stiffness = 5e8;
  RingContact contact(bench.forces, bench.bodies[0], Vec3(0), 0.05, bench.matter.getGround(),
                      Vec3(0), p);
  State state = bench.system.realizeTopology();
  bench.bodies[0].setQ(state, Vec3(0, 0, 1e-4 + 2e-6));
  bench.system.realize(state, Stage::Position);
  EXPECT_NEAR(contact.calcPotentialEnergyContribution(state), 0.5 * 5e8 * 4e-12, 1e-12);
}

}  // namespace
}  // namespace rotordrop
