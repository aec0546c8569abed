// The direct engine's output channels (OutputChannel.h): their list and
// order (docs/results-format.md), and their values at a hand-made state
// against each element's law written out here, independently of the element
// code: magnetic bearing, fluid-film bearing, race support (force and drag
// torque), mount, and the housing's coordinates. A failed element reports
// zeros, and the trajectory the engine returns carries the same channels.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop {
namespace {

// Two of each element kind that has channels, so that the order within a
// kind and between kinds both show; the bearings' stators are the casing
// (one) and the ground (the other).
const char* kMachine = R"(<rotordrop format="1" title="channels">
  <gravity x="9.81" y="0"/>
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810"/>
  <rotor name="rotor" spin="3000 rpm" max_element_length="100 mm"/>
  <section rotor="rotor" length="500 mm" outer_diameter="80 mm" material="steel"/>
  <housing name="casing" mass="60" diametral_inertia="2.5" position="0.3"/>
  <mount name="mount1" housing="casing" position="0.05" stiffness="4e7" damping="2e4"/>
  <mount name="mount2" housing="casing" position="0.45" stiffness="2e7" damping="1e4"/>
  <fluid_film_bearing name="jb" rotor="rotor" position="250 mm" kxx="2e8" kxy="3e6" kyx="-4e6" kyy="1.5e8"
                      cxx="8e3" cxy="20" cyx="-30" cyy="7e3"/>
  <magnetic_bearing name="amb1" rotor="rotor" position="100 mm" housing="casing" stiffness="1.5e7" damping="3000"/>
  <magnetic_bearing name="amb2" rotor="rotor" position="400 mm" stiffness="1.2e7" damping="2000"/>
  <race name="race1" mass="0.8" polar_inertia="5e-4"/>
  <race_support name="support1" race="race1" housing="casing" stiffness="3e7" damping="1500"
                torsional_damping="2e-3" drag_coefficient="0.004" drag_radius="45 mm"/>
  <ring_contact name="td1" rotor="rotor" position="0 mm" race="race1" clearance="0.2 mm" stiffness="5e8" damping="300" friction="none"/>
  <simulation end_time="1e-3" output_interval="1e-4" accuracy="1e-7"/>
</rotordrop>)";

struct Motion {
  double x, y, vx, vy;
};

/// A housing point at arm a from the casing's mass centre, small tilts:
/// (x + theta_y a, y - theta_x a).
Motion housingPoint(const Eigen::VectorXd& y, const direct::DirectFormulation& f, double arm_m) {
  const Eigen::Index q = f.housingOffset(0), u = f.housingRateOffset(0);
  return {y[q] + y[q + 3] * arm_m, y[q + 1] - y[q + 2] * arm_m, y[u] + y[u + 3] * arm_m,
          y[u + 1] - y[u + 2] * arm_m};
}

Motion body(const Eigen::VectorXd& y, const direct::DirectFormulation& f, int k) {
  const Eigen::Index q = f.positionOffset(k), u = f.velocityOffset(k);
  return {y[q], y[q + 1], y[u], y[u + 1]};
}

Motion relative(const Motion& a, const Motion& b) { return {a.x - b.x, a.y - b.y, a.vx - b.vx, a.vy - b.vy}; }

class ElementChannels : public ::testing::Test {
 protected:
  ElementChannels() : model_(readModelString(kMachine, "channels.xml")), f_(model_) {
    // Every coordinate and rate different and non-zero.
    y_ = Eigen::VectorXd::Zero(f_.stateSize());
    for (Eigen::Index i = 0; i < y_.size(); ++i) y_[i] = 1e-5 * std::sin(1.7 * i + 0.3);
    for (int k = 0; k < f_.bodyCount(); ++k) y_[f_.velocityOffset(k) + 2] = 40.0 + 7.0 * k;
  }
  int station(const std::string& name) const { return model_.stationIndex(name); }
  std::vector<double> values() const {
    std::vector<double> out(f_.channels().size(), -1.0);
    f_.writeChannels(y_, out.data());
    return out;
  }

  ModelDescription model_;
  direct::DirectFormulation f_;
  Eigen::VectorXd y_;
};

TEST_F(ElementChannels, ListInTheOrderBothEnginesReport) {
  const std::vector<std::string> expected = {
      "amb1.force_x",         "amb1.force_y",          "amb2.force_x",  "amb2.force_y",
      "jb.force_x",           "jb.force_y",            "support1.force_x", "support1.force_y",
      "support1.drag_torque", "mount1.force_x",        "mount1.force_y", "mount2.force_x",
      "mount2.force_y",       "casing.x",              "casing.y",      "casing.tilt_x",
      "casing.tilt_y"};
  const std::vector<std::string> units = {"N", "N", "N", "N", "N", "N", "N", "N", "N m",
                                          "N", "N", "N", "N", "m", "m", "rad", "rad"};
  ASSERT_EQ(f_.channels().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(f_.channels()[i].column(), expected[i]) << i;
    EXPECT_EQ(f_.channels()[i].unit, units[i]) << i;
  }
}

TEST_F(ElementChannels, ForcesAreTheLawsAtAHandMadeState) {
  const std::vector<double> v = values();
  const double housing_position = 0.3;
  const double rel = 1e-12;
  auto near = [&](double actual, double expected, const char* what) {
    EXPECT_NEAR(actual, expected, rel * std::abs(expected) + 1e-15) << what;
  };

  // amb1 in the casing: -k (r - r_stator) - c (v - v_stator).
  const int amb1 = station(model_.magnetic_bearings[0].station);
  const Motion r1 = relative(body(y_, f_, amb1),
                             housingPoint(y_, f_, model_.stations[amb1].position_m - housing_position));
  near(v[0], -1.5e7 * r1.x - 3000 * r1.vx, "amb1 x");
  near(v[1], -1.5e7 * r1.y - 3000 * r1.vy, "amb1 y");
  // amb2 on the ground.
  const Motion r2 = body(y_, f_, station(model_.magnetic_bearings[1].station));
  near(v[2], -1.2e7 * r2.x - 2000 * r2.vx, "amb2 x");
  near(v[3], -1.2e7 * r2.y - 2000 * r2.vy, "amb2 y");
  // jb: -[K] r - [C] r'.
  const Motion j = body(y_, f_, station(model_.fluid_film_bearings[0].station));
  near(v[4], -(2e8 * j.x + 3e6 * j.y) - (8e3 * j.vx + 20 * j.vy), "jb x");
  near(v[5], -(-4e6 * j.x + 1.5e8 * j.y) - (-30 * j.vx + 7e3 * j.vy), "jb y");
  // support1 on race1 in the casing; torque -ct w - mu |F| R sign(w) with
  // docs/theory.md's regularised sign w / sqrt(w^2 + (0.01 rad/s)^2).
  const int race = f_.bodyIndex("race1");
  const Motion s = relative(body(y_, f_, race), housingPoint(y_, f_, model_.races[0].position_m - housing_position));
  const double fx = -3e7 * s.x - 1500 * s.vx, fy = -3e7 * s.y - 1500 * s.vy;
  const double w = y_[f_.velocityOffset(race) + 2];
  near(v[6], fx, "support x");
  near(v[7], fy, "support y");
  near(v[8], -2e-3 * w - 0.004 * std::hypot(fx, fy) * 0.045 * w / std::sqrt(w * w + 1e-4), "drag");
  // Mounts: the force on the casing, -k r - c r' of the casing point.
  const Motion m1 = housingPoint(y_, f_, 0.05 - housing_position);
  const Motion m2 = housingPoint(y_, f_, 0.45 - housing_position);
  near(v[9], -4e7 * m1.x - 2e4 * m1.vx, "mount1 x");
  near(v[10], -4e7 * m1.y - 2e4 * m1.vy, "mount1 y");
  near(v[11], -2e7 * m2.x - 1e4 * m2.vx, "mount2 x");
  near(v[12], -2e7 * m2.y - 1e4 * m2.vy, "mount2 y");
  // The casing's mass centre and tilts are its coordinates.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[13 + i], y_[f_.housingOffset(0) + i]);
}

TEST_F(ElementChannels, AFailedElementReportsZeros) {
  const std::vector<double> before = values();
  ASSERT_TRUE(f_.failElement("amb1"));
  ASSERT_TRUE(f_.failElement("support1"));
  const std::vector<double> after = values();
  for (const int i : {0, 1, 6, 7, 8}) EXPECT_EQ(after[i], 0.0) << i;
  for (const int i : {2, 3, 4, 5, 9, 10, 11, 12, 13}) {
    EXPECT_NE(before[i], 0.0) << i;
    EXPECT_EQ(after[i], before[i]) << i;
  }
}

TEST_F(ElementChannels, TheEngineTrajectoryCarriesThem) {
  // Each sample's casing channels are the casing's coordinates in the state
  // the engine sampled (seen by the state observer), and every sample has
  // one value per channel.
  std::vector<Eigen::Vector4d> casing;
  const Trajectory t = direct::simulateDirectObserved(
      model_, [&](double, const Eigen::VectorXd& y, const direct::DirectFormulation& f) {
        casing.push_back(y.segment<4>(f.housingOffset(0)));
      });
  ASSERT_EQ(t.channels, f_.channels());
  ASSERT_EQ(t.samples.size(), casing.size());
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    ASSERT_EQ(t.samples[k].channels.size(), t.channels.size());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(t.samples[k].channels[13 + i], casing[k][i]) << k;
  }
  // The casing moves (gravity along +x on a machine on mounts).
  EXPECT_NE(t.samples.back().channels[13], t.samples.front().channels[13]);
}

}  // namespace
}  // namespace rotordrop
