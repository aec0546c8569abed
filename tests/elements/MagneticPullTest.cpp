// <magnetic_pull> (rotordrop/model/elements/MagneticPull.h): its law in both
// engines against the Maxwell stress of the air gap integrated here, its
// energy against its work, a rotor ringing on a bearing and the pull against
// the closed form, the engines against each other on the nonlinear pull and
// its failure, the modes of a rigid rotor, and the model file both ways.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/direct/LevitatedLinearSystem.h"
#include "rotordrop/direct/ModalAnalysis.h"
#include "rotordrop/model/ModelComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelWriter.h"
#include "rotordrop/simbody/MagneticPull.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/simbody/SimbodyModes.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One lumped station of mass m on an AMB of stiffness K with the pull k
// (air gap g, 0: linear), gravity along x.
std::string oneStation(double g_m, const std::string& extra = "", double gravity = 9.81) {
  return R"(<rotordrop format="1">
  <gravity x=")" + std::to_string(gravity) + R"("/>
  <station name="core" mass="10" polar_inertia="0.1" shaft_radius="0.05"/>
  <magnetic_bearing name="amb" station="core" stiffness="4e6"/>
  <magnetic_pull name="motor" station="core" stiffness="1e6" air_gap=")" +
         std::to_string(g_m) + R"("/>
  )" + extra + R"(
  <simulation end_time="0.02" output_interval="1e-4" integrator="rk-merson" accuracy="1e-10"/>
</rotordrop>)";
}

// The radial pull of a constant magnetomotive force across the air gap
// g (1 - eps cos phi) of a rotor at eccentricity e = eps g: the Maxwell
// stress B^2 / (2 mu0) with B inversely proportional to the local gap,
// resolved along the eccentricity and integrated round the bore, scaled so
// that its slope at e = 0 is k. The integrand is smooth and periodic, so the
// trapezoidal rule converges geometrically.
double maxwellPull(double k, double g, double e) {
  const double eps = e / g;
  const int n = 4096;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * kPi * i / n;
    const double local = 1 - eps * std::cos(phi);
    sum += std::cos(phi) / (local * local);
  }
  // (k g / 2 pi) * integral: the slope of the integral at eps = 0 is 2 pi.
  return k * g / (2 * kPi) * (2 * kPi * sum / n);
}

TEST(MagneticPull, BothEnginesPullAsTheMaxwellStressOfTheAirGap) {
  const double g = 1e-3, k = 1e6;
  const ModelDescription model = readModelString(oneStation(g), "pull.xml");
  SimbodyRotorModel simbody(model);
  SimTK::State state = simbody.makeInitialState();
  const direct::DirectFormulation direct(model);
  Eigen::VectorXd y = direct.initialState();
  const std::size_t fx = 2, fy = 3;  // after the AMB's force_x, force_y
  ASSERT_EQ(simbody.channels()[fx].column(), "motor.force_x");
  ASSERT_EQ(direct.channels()[fy].column(), "motor.force_y");
  for (const double e : {1e-5, 2e-4, 5e-4, 8e-4}) {
    const double x = 0.6 * e, yy = -0.8 * e;
    simbody.stations()[0].setQ(state, SimTK::Vec3(0, x, yy));
    simbody.system().realize(state, SimTK::Stage::Velocity);
    std::vector<double> values;
    simbody.sampleChannels(state, values);
    y[direct.positionOffset(0)] = x;
    y[direct.positionOffset(0) + 1] = yy;
    std::vector<double> direct_values(direct.channels().size());
    direct.writeChannels(y, direct_values.data());
    const double expected = maxwellPull(k, g, e);
    for (const auto& v : {values, direct_values}) {
      EXPECT_NEAR(v[fx], 0.6 * expected, 1e-10 * expected) << e;
      EXPECT_NEAR(v[fy], -0.8 * expected, 1e-10 * expected) << e;
    }
  }
}

TEST(MagneticPull, ItsEnergyIsMinusItsWorkInBothEngines) {
  for (const double g : {0.0, 1e-3}) {
    const ModelDescription model = readModelString(oneStation(g, "", 0.0), "pull.xml");
    SimbodyRotorModel simbody(model);
    SimTK::State state = simbody.makeInitialState();
    const direct::DirectFormulation direct(model);
    Eigen::VectorXd y = direct.initialState();
    const double e = 4e-4, h = 1e-8;
    auto simbodyEnergy = [&](double x) {
      simbody.stations()[0].setQ(state, SimTK::Vec3(0, x, 0));
      simbody.system().realize(state, SimTK::Stage::Dynamics);
      return simbody.system().calcPotentialEnergy(state);
    };
    auto directEnergy = [&](double x) {
      y[direct.positionOffset(0)] = x;
      return direct.energy(y).elastic_J;
    };
    // The AMB's 1/2 K x^2 is part of both; its slope K x is taken off.
    const double amb = 4e6 * e;
    const double pull = g > 0 ? maxwellPull(1e6, g, e) : 1e6 * e;
    const double simbody_slope = (simbodyEnergy(e + h) - simbodyEnergy(e - h)) / (2 * h);
    const double direct_slope = (directEnergy(e + h) - directEnergy(e - h)) / (2 * h);
    EXPECT_NEAR(simbody_slope - amb, -pull, 1e-6 * pull) << g;
    EXPECT_NEAR(direct_slope - amb, -pull, 1e-6 * pull) << g;
  }
}

// Released at the centre under its weight, the station oscillates about the
// sag m g / (K - k) at sqrt((K - k) / m): x(t) = s (1 - cos(w t)).
TEST(MagneticPull, ALinearPullLowersTheBearingsStiffnessByItsOwn) {
  const ModelDescription model = readModelString(oneStation(0.0), "pull.xml");
  const double m = 10, stiffness = 4e6 - 1e6, sag = m * 9.81 / stiffness;
  const double w = std::sqrt(stiffness / m);
  for (const char* engine : {"simbody", "direct"}) {
    const Trajectory run = std::string(engine) == "simbody" ? simulateWithSimbody(model)
                                                            : simulateDirect(model);
    ASSERT_GT(run.samples.size(), 100u);
    double worst = 0;
    for (const auto& s : run.samples)
      worst = std::max(worst, std::abs(s.stations[0].x_m - sag * (1 - std::cos(w * s.time_s))));
    // Without contacts Simbody's error control measures lengths on its 1 mm
    // default scale, so its 1e-10 is 1e-13 m a step (2e-6 of the sag in
    // 0.02 s); the pull alone moves the frequency by 13 %.
    EXPECT_LT(worst, 1e-5 * sag) << engine;
  }
}

// The nonlinear pull near its gap, failed half way: the two engines, whose
// laws are written independently, give the same motion and channels.
TEST(MagneticPull, TheEnginesAgreeOnTheNonlinearPullAndItsFailure) {
  // The sag is 34 um, and the swing twice that: near the peak the 150 um gap
  // makes the pull 1.4 k e.
  const ModelDescription model = readModelString(
      oneStation(150e-6, R"(<failure elements="motor" time="0.01"/>)"), "pull.xml");
  const Trajectory simbody = simulateWithSimbody(model);
  const Trajectory direct = simulateDirect(model);
  ASSERT_EQ(simbody.samples.size(), direct.samples.size());
  ASSERT_EQ(simbody.channels.size(), direct.channels.size());
  for (std::size_t c = 0; c < simbody.channels.size(); ++c)
    EXPECT_EQ(simbody.channels[c].column(), direct.channels[c].column());
  const int fx = simbody.channelIndex("motor.force_x");
  ASSERT_GE(fx, 0);
  double peak_x = 0, peak_force = 0;
  for (const auto& s : simbody.samples) {
    peak_x = std::max(peak_x, std::abs(s.stations[0].x_m));
    peak_force = std::max(peak_force, std::abs(s.channels[fx]));
  }
  ASSERT_GT(peak_force, 1.3e6 * peak_x);
  for (std::size_t i = 0; i < simbody.samples.size(); ++i) {
    const auto &a = simbody.samples[i], &b = direct.samples[i];
    EXPECT_NEAR(a.stations[0].x_m, b.stations[0].x_m, 1e-6 * peak_x) << a.time_s;
    EXPECT_NEAR(a.channels[fx], b.channels[fx], 1e-5 * peak_force) << a.time_s;
    if (a.time_s > 0.01 + 1e-9) EXPECT_EQ(a.channels[fx], 0.0) << a.time_s;
  }
}

// A short, thick steel rotor (rigid next to its bearings) on two AMBs with
// the pull at its middle: its cylindrical mode is at sqrt((2 K - k) / m),
// its conical mode (the pull acts at the node of it) as without the pull.
TEST(MagneticPull, TheModesOfARigidRotorSeeItsNegativeStiffness) {
  const std::string xml = R"(<rotordrop format="1">
  <gravity x="0"/>
  <material name="steel" youngs_modulus="210 GPa" shear_modulus="81 GPa" density="7850"/>
  <rotor name="shaft" max_element_length="25 mm"/>
  <section rotor="shaft" length="200 mm" outer_diameter="200 mm" material="steel"/>
  <magnetic_bearing name="amb_a" rotor="shaft" position="0" stiffness="1e6"/>
  <magnetic_bearing name="amb_b" rotor="shaft" position="200 mm" stiffness="1e6"/>
  <magnetic_pull name="motor" rotor="shaft" position="100 mm" stiffness="5e5" air_gap="2 mm"/>
</rotordrop>)";
  const ModelDescription model = readModelString(xml, "rigid.xml");
  const double m = 7850 * kPi * 0.01 * 0.2;
  const double expected = std::sqrt((2e6 - 5e5) / m);
  const double without_pull = std::sqrt(2e6 / m);
  auto lowest = [](const std::vector<direct::Mode>& modes) {
    for (const auto& mode : modes)
      if (!mode.rigid_body) return mode.natural_frequency_rad_s;
    return 0.0;
  };
  const direct::LevitatedMachine machine = direct::levitatedMachine(model);
  ASSERT_EQ(machine.bearings.size(), 3u);
  const double direct_w = lowest(direct::modalAnalysis(machine.system, 0));
  EXPECT_NEAR(direct_w, expected, 1e-4 * expected);
  EXPECT_GT(std::abs(direct_w - without_pull), 0.1 * expected);
  const SimbodyModalModel simbody(model);
  EXPECT_NEAR(lowest(simbody.modes(0)), expected, 1e-4 * expected);
}

TEST(MagneticPull, TheModelFileReadsWritesAndRefusesItsRange) {
  const std::string xml = R"(<rotordrop format="1">
  <material name="steel" youngs_modulus="210 GPa" shear_modulus="81 GPa" density="7850"/>
  <rotor name="shaft" max_element_length="50 mm"/>
  <section rotor="shaft" length="400 mm" outer_diameter="100 mm" material="steel"/>
  <housing name="casing" mass="200" diametral_inertia="5" position="200 mm"/>
  <mount name="feet" housing="casing" position="200 mm" stiffness="1e8"/>
  <magnetic_bearing name="amb_a" rotor="shaft" position="0" stiffness="1e7"/>
  <magnetic_bearing name="amb_b" rotor="shaft" position="400 mm" stiffness="1e7"/>
  <magnetic_pull name="motor" rotor="shaft" position="170 mm" stiffness="2e6" air_gap="1.5 mm"
                 housing="casing"/>
</rotordrop>)";
  const ModelDescription model = readModelString(xml, "machine.xml");
  const auto& pulls = model.registered_elements.of<MagneticPullDescription>();
  ASSERT_EQ(pulls.size(), 1u);
  EXPECT_EQ(pulls[0].stiffness_N_m, 2e6);
  EXPECT_EQ(pulls[0].air_gap_m, 1.5e-3);
  EXPECT_EQ(pulls[0].housing, "casing");
  EXPECT_EQ(pulls[0].source_line, 9);
  // The reader put a node at the core: the pull names its station.
  EXPECT_EQ(model.stations.at(model.stationIndex(pulls[0].station)).position_m, 0.17);
  const std::string written = modelXml(model);
  for (const char* attribute : {"name=\"motor\"", "rotor=\"shaft\"", "position=", "stiffness=",
                                "air_gap=", "housing=\"casing\""})
    EXPECT_NE(written.find(attribute), std::string::npos) << attribute << "\n" << written;
  EXPECT_EQ(modelDifference(model, readModelString(written, "written.xml")), "");
  // The lumped form writes station=.
  const ModelDescription lumped = readModelString(oneStation(1e-3), "pull.xml");
  EXPECT_NE(modelXml(lumped).find("station=\"core\""), std::string::npos);
  EXPECT_EQ(modelDifference(lumped, readModelString(modelXml(lumped), "again.xml")), "");
  try {
    std::string bad = oneStation(1e-3);
    bad.replace(bad.find("stiffness=\"1e6\""), 15, "stiffness=\"-1e6\"");
    readModelString(bad, "bad.xml");
    FAIL() << "a negative pull stiffness was accepted";
  } catch (const ModelError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("bad.xml:5"), std::string::npos) << message;
    EXPECT_NE(message.find("stiffness"), std::string::npos) << message;
    EXPECT_NE(message.find(">= 0"), std::string::npos) << message;
  }
  // A description built in code is held to the same range by the element.
  MagneticPullDescription code = pulls[0];
  code.air_gap_m = -1;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  EXPECT_THROW(MagneticPull(forces, matter.getGround(), SimTK::Vec3(0), matter.getGround(),
                            SimTK::Vec3(0), code),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotordrop
