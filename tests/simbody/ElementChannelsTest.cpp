// The Simbody plugin's output channels (trajectory/ModelOutputChannels.h):
// their names in the documented order, and each value equal to its
// element's law written out here by hand at a state set by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/FlexibleTestModels.h"
#include "common/TestModels.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

using namespace SimTK;

std::vector<std::string> columns(const std::vector<OutputChannel>& channels) {
  std::vector<std::string> names;
  for (const auto& channel : channels) names.push_back(channel.column() + " [" + channel.unit + "]");
  return names;
}

TEST(SimbodyElementChannels, PaperRigChannelsAreNamedInTheDocumentedOrder) {
  SimbodyRotorModel rotor(test::paperRig());
  // docs/results-format.md: magnetic bearings, fluid-film bearings, race supports.
  const std::vector<std::string> expected = {
      "amb1.force_x [N]", "amb1.force_y [N]", "amb3.force_x [N]",  "amb3.force_y [N]",
      "jb.force_x [N]",   "jb.force_y [N]",   "aux1.force_x [N]",  "aux1.force_y [N]",
      "aux1.drag_torque [N m]", "aux3.force_x [N]", "aux3.force_y [N]", "aux3.drag_torque [N m]"};
  EXPECT_EQ(columns(rotor.channels()), expected);
  EXPECT_EQ(columns(rotor.emptyTrajectory().channels), expected);
}

// Lumped rig: station M1 (amb1), M2 (jb) and race1 (aux1) displaced and
// moving; the laws of MagneticBearing.h, FluidFilmBearing.h and RaceSupport.h.
TEST(SimbodyElementChannels, BearingAndSupportChannelsAreTheirLawsAtAHandMadeState) {
  const ModelDescription model = test::paperRig(1e7, 200);
  SimbodyRotorModel rotor(model);
  State state = rotor.makeInitialState();
  // Planar q = (theta, x, y), u = (w, vx, vy).
  const double x1 = 3e-5, y1 = -1e-5, vx1 = 0.02, vy1 = -0.05;
  const double x2 = -2e-6, y2 = 4e-6, vx2 = -0.001, vy2 = 0.003;
  const double xr = 1e-4, yr = 2e-4, vxr = -0.3, vyr = 0.1, wr = 40;
  rotor.stations()[0].setQ(state, Vec3(0.1, x1, y1));
  rotor.stations()[0].setU(state, Vec3(2000, vx1, vy1));
  rotor.stations()[1].setQ(state, Vec3(0.2, x2, y2));
  rotor.stations()[1].setU(state, Vec3(2000, vx2, vy2));
  rotor.races()[0].setQ(state, Vec3(0.5, xr, yr));
  rotor.races()[0].setU(state, Vec3(wr, vxr, vyr));
  rotor.system().realize(state, Stage::Velocity);
  std::vector<double> values;
  rotor.sampleChannels(state, values);
  ASSERT_EQ(values.size(), 12u);

  const auto& amb = model.magnetic_bearings[0];
  EXPECT_NEAR(values[0], -amb.stiffness_N_m * x1 - amb.damping_N_s_m * vx1, 1e-9);
  EXPECT_NEAR(values[1], -amb.stiffness_N_m * y1 - amb.damping_N_s_m * vy1, 1e-9);
  // amb3's station is at rest at the centre.
  EXPECT_EQ(values[2], 0.0);
  EXPECT_EQ(values[3], 0.0);

  const auto& jb = model.fluid_film_bearings[0];
  EXPECT_NEAR(values[4], -(jb.kxx_N_m * x2 + jb.kxy_N_m * y2) - (jb.cxx_N_s_m * vx2 + jb.cxy_N_s_m * vy2),
              1e-6);
  EXPECT_NEAR(values[5], -(jb.kyx_N_m * x2 + jb.kyy_N_m * y2) - (jb.cyx_N_s_m * vx2 + jb.cyy_N_s_m * vy2),
              1e-6);

  const auto& aux = model.race_supports[0];
  const double fx = -aux.stiffness_N_m * xr - aux.damping_N_s_m * vxr;
  const double fy = -aux.stiffness_N_m * yr - aux.damping_N_s_m * vyr;
  const double drag = -aux.torsional_damping_N_m_s_rad * wr -
                      aux.drag_coefficient * std::hypot(fx, fy) * aux.drag_radius_m * wr /
                          std::sqrt(wr * wr + 0.01 * 0.01);
  EXPECT_NEAR(values[6], fx, 1e-9);
  EXPECT_NEAR(values[7], fy, 1e-9);
  EXPECT_NEAR(values[8], drag, 1e-12);
  EXPECT_LT(drag, 0);  // opposes the race's positive spin
}

TEST(SimbodyElementChannels, AFailedElementReportsZeros) {
  SimbodyRotorModel rotor(test::paperRig(1e7, 200));
  State state = rotor.makeInitialState();
  rotor.stations()[0].setQ(state, Vec3(0, 3e-5, -1e-5));
  rotor.races()[0].setQ(state, Vec3(0, 1e-4, 2e-4));
  rotor.element("amb1").setFailed(state, true);
  rotor.element("aux1").setFailed(state, true);
  rotor.system().realize(state, Stage::Velocity);
  const TrajectorySample sample = rotor.sample(state);
  ASSERT_EQ(sample.channels.size(), 12u);
  for (const int i : {0, 1, 6, 7, 8}) EXPECT_EQ(sample.channels[i], 0.0) << i;
}

// A flexible rotor in a casing on two mounts; amb1 and aux1 are carried by
// the casing. The casing is moved and tilted by hand.
TEST(SimbodyElementChannels, HousingAndMountChannelsAreItsMotionAndTheMountLaw) {
  ModelDescription model = test::flexibleRig();
  HousingDescription casing;
  casing.name = "casing";
  casing.mass_kg = 40;
  casing.diametral_inertia_kg_m2 = 1.5;
  casing.position_m = 0.3;
  model.housings = {casing};
  MountDescription front, rear;
  front.name = "front";
  front.housing = rear.housing = "casing";
  front.position_m = 0.0;
  rear.name = "rear";
  rear.position_m = 0.6;
  front.stiffness_N_m = rear.stiffness_N_m = 2e6;
  front.damping_N_s_m = rear.damping_N_s_m = 300;
  model.mounts = {front, rear};
  model.magnetic_bearings[0].housing = "casing";
  model.race_supports[0].housing = "casing";
  model.rotors[0].start_at_equilibrium = false;
  SimbodyRotorModel rotor(model);

  const std::vector<std::string> expected = {
      "amb1.force_x [N]", "amb1.force_y [N]", "amb2.force_x [N]", "amb2.force_y [N]",
      "aux1.force_x [N]", "aux1.force_y [N]", "aux1.drag_torque [N m]",
      "aux2.force_x [N]", "aux2.force_y [N]", "aux2.drag_torque [N m]",
      "front.force_x [N]", "front.force_y [N]", "rear.force_x [N]", "rear.force_y [N]",
      "casing.x [m]", "casing.y [m]", "casing.tilt_x [rad]", "casing.tilt_y [rad]"};
  ASSERT_EQ(columns(rotor.channels()), expected);

  // Translated casing, no tilt: amb1 measures the node relative to it.
  State state = rotor.makeInitialState();
  const RotorNodeBody& housing = rotor.housings()[0];
  const double hx = 2e-5, hy = -3e-5, hvx = 0.01, hvy = 0.004;
  housing.setQ(state, RotorNodeBody::X, hx);
  housing.setQ(state, RotorNodeBody::Y, hy);
  housing.setU(state, RotorNodeBody::X, hvx);
  housing.setU(state, RotorNodeBody::Y, hvy);
  const auto& node = static_cast<const MobilizedBody&>(rotor.stationBody(model.magnetic_bearings[0].station));
  const double x = 5e-5, y = 1e-5, vx = -0.02, vy = 0.03;
  for (const RotorNodeBody& candidate : rotor.nodes()) {
    if (candidate.body().getMobilizedBodyIndex() != node.getMobilizedBodyIndex()) continue;
    candidate.setQ(state, RotorNodeBody::X, x);
    candidate.setQ(state, RotorNodeBody::Y, y);
    candidate.setU(state, RotorNodeBody::X, vx);
    candidate.setU(state, RotorNodeBody::Y, vy);
  }
  rotor.system().realize(state, Stage::Velocity);
  std::vector<double> values;
  rotor.sampleChannels(state, values);
  ASSERT_EQ(values.size(), expected.size());
  const double k = 1e7, c = 500;  // test::flexibleRig's AMBs
  EXPECT_NEAR(values[0], -k * (x - hx) - c * (vx - hvx), 1e-9);
  EXPECT_NEAR(values[1], -k * (y - hy) - c * (vy - hvy), 1e-9);
  for (const int m : {10, 12}) {
    EXPECT_NEAR(values[m], -2e6 * hx - 300 * hvx, 1e-9) << expected[m];
    EXPECT_NEAR(values[m + 1], -2e6 * hy - 300 * hvy, 1e-9) << expected[m + 1];
  }
  EXPECT_DOUBLE_EQ(values[14], hx);
  EXPECT_DOUBLE_EQ(values[15], hy);
  EXPECT_EQ(values[16], 0.0);
  EXPECT_EQ(values[17], 0.0);

  // Tilted casing at rest: each mount point moves by its axial offset d from
  // the mass centre along the casing's axis (sin ty, -sin tx cos ty, ...).
  state = rotor.makeInitialState();
  const double tilt_x = 2e-4, tilt_y = -3e-4;
  housing.setQ(state, RotorNodeBody::X, hx);
  housing.setQ(state, RotorNodeBody::Y, hy);
  housing.setQ(state, RotorNodeBody::Tilt1, tilt_x);
  housing.setQ(state, RotorNodeBody::Tilt2, tilt_y);
  rotor.system().realize(state, Stage::Velocity);
  rotor.sampleChannels(state, values);
  EXPECT_DOUBLE_EQ(values[16], tilt_x);
  EXPECT_DOUBLE_EQ(values[17], tilt_y);
  for (const auto& [m, d] : {std::pair{10, 0.0 - 0.3}, std::pair{12, 0.6 - 0.3}}) {
    EXPECT_NEAR(values[m], -2e6 * (hx + d * std::sin(tilt_y)), 1e-9) << expected[m];
    EXPECT_NEAR(values[m + 1], -2e6 * (hy - d * std::sin(tilt_x) * std::cos(tilt_y)), 1e-9)
        << expected[m + 1];
  }
}

}  // namespace
}  // namespace rotordrop
