// The beams' bending-moment channels (simulation beam_moments="on",
// docs/results-format.md) against statics written out here: a cantilever
// under tip loads (the direct element alone), and a shaft on two bearings
// at its ends in static equilibrium under its weight and a disk's, in both
// engines. Such a shaft is statically determinate, so the bending moment at
// each node follows from the loads alone, whatever the beams' stiffness; and
// the reader refuses the setting on a model without beams.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "direct/BeamTestModels.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/RotorLinearModel.h"
#include "rotordrop/direct/ShaftBeamElement.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

using direct::kDofsPerNode;
using direct::kDofThetaX;
using direct::kDofThetaY;
using direct::kDofX;
using direct::kDofY;
using direct::lateralDof;

// Clamped at z = 0, a tip force P = (P_x, P_y) at z = L bends every section
// by |M(z)| = |P| (L - z); a tip moment M_0 bends every section by M_0.
// Exact at the nodes for any number of Timoshenko elements, so with a stubby
// shaft (shear matters) and a slender one.
TEST(BeamMoments, DirectCantileverUnderTipLoadsIsTheClosedForm) {
  const double L = 0.5;
  for (const double diameter : {0.02, 0.25}) {
    SCOPED_TRACE("diameter " + std::to_string(diameter));
    const RotorDescription rotor = test::uniformShaft(L, diameter, 5);
    const RotorMesh mesh = buildRotorMesh(rotor, {test::friswellSteel()}, {});
    const direct::RotorLinearModel model(rotor, mesh, MassDiscretisation::Lumped);
    const Eigen::MatrixXd k = test::withoutDofs(model.stiffness(), {0, 1, 2, 3});
    const Eigen::LDLT<Eigen::MatrixXd> solver(k);
    const int tip = model.nodeCount() - 1;
    auto clampedSolution = [&](const Eigen::VectorXd& f) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(model.dofCount());
      d.tail(k.rows()) = solver.solve(f.tail(k.rows()));
      return d;
    };

    const double Px = 600, Py = -800, P = 1000;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofCount());
    f(lateralDof(tip, kDofX)) = Px;
    f(lateralDof(tip, kDofY)) = Py;
    const Eigen::VectorXd d_force = clampedSolution(f);
    const double M0 = 300;
    f.setZero();
    // A moment about an axis between +x and +y, so that both planes bend.
    f(lateralDof(tip, kDofThetaX)) = M0 * 0.8;
    f(lateralDof(tip, kDofThetaY)) = M0 * 0.6;
    const Eigen::VectorXd d_moment = clampedSolution(f);

    for (const auto& element : model.elements()) {
      SCOPED_TRACE("element " + std::to_string(element.meshElement()));
      const double za = mesh.nodes[element.dofMap().node_a].position_m;
      const double zb = mesh.nodes[element.dofMap().node_b].position_m;
      const direct::BeamEndMoments tip_force = element.endMoments(element.gatherLateral(d_force));
      EXPECT_NEAR(tip_force.a_N_m, P * (L - za), 1e-9 * P * L);
      EXPECT_NEAR(tip_force.b_N_m, P * (L - zb), 1e-9 * P * L);
      const direct::BeamEndMoments tip_moment = element.endMoments(element.gatherLateral(d_moment));
      EXPECT_NEAR(tip_moment.a_N_m, M0, 1e-9 * M0);
      EXPECT_NEAR(tip_moment.b_N_m, M0, 1e-9 * M0);
    }
  }
}

// A 1 m solid shaft of 50 mm steel, a 20 kg disk at 0.3 m, on two stiff
// bearings at its ends (forces only: a simple support), gravity (6, 8) m/s^2
// so that both planes bend; it starts in static equilibrium and is sampled
// there.
constexpr double kLength_m = 1.0, kDiameter_m = 0.05, kDensity = 7810;
constexpr double kDisk_kg = 20, kDiskAt_m = 0.3, kGravity = 10;

std::string simplySupportedShaft(const std::string& mass) {
  return R"(<rotordrop format="1" title="simply supported shaft">
  <gravity x="6" y="8"/>
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810"/>
  <rotor name="shaft" max_element_length="100 mm" mass=")" +
         mass + R"("/>
  <section rotor="shaft" length="1 m" outer_diameter="50 mm" material="steel"/>
  <disk name="wheel" rotor="shaft" position="300 mm" mass="20" polar_inertia="0.01" diametral_inertia="0.005"/>
  <magnetic_bearing name="left" rotor="shaft" position="0" stiffness="1e8" damping="1000"/>
  <magnetic_bearing name="right" rotor="shaft" position="1 m" stiffness="1e8" damping="1000"/>
  <simulation end_time="1e-4" output_interval="1e-4" beam_moments="on"/>
</rotordrop>)";
}

double weightPerLength() {
  constexpr double kPi = 3.14159265358979323846;
  return kDensity * kPi * kDiameter_m * kDiameter_m / 4 * kGravity;
}

/// The bending moment at z of the shaft on supports at 0 and L under point
/// loads W_k at z_k (the supports' own loads included: they act on a support).
double pointLoadMoment(double z, const std::vector<double>& at_m, const std::vector<double>& load_N) {
  double left_reaction = 0;
  for (std::size_t k = 0; k < at_m.size(); ++k) left_reaction += load_N[k] * (kLength_m - at_m[k]) / kLength_m;
  double moment = left_reaction * z;
  for (std::size_t k = 0; k < at_m.size(); ++k)
    if (at_m[k] < z) moment -= load_N[k] * (z - at_m[k]);
  return moment;
}

/// Element e's channel owner, written out: the rotor's name, "_e", e padded
/// with zeros to the digits of the node count (as the node stations' "_n").
std::string elementOwner(std::size_t e, std::size_t nodes) {
  std::string digits = std::to_string(e);
  digits.insert(0, std::to_string(nodes).size() - digits.size(), '0');
  return "shaft_e" + digits;
}

/// The value of channel owner.quantity in the first sample.
double firstValue(const Trajectory& t, const std::string& owner, const std::string& quantity) {
  for (std::size_t c = 0; c < t.channels.size(); ++c)
    if (t.channels[c].owner == owner && t.channels[c].quantity == quantity)
      return t.samples.front().channels.at(c);
  ADD_FAILURE() << "no channel " << owner << "." << quantity;
  return std::nan("");
}

/// Lumped mass (both engines): each node carries half of each adjacent
/// element's weight and its disk's, as point loads; the moment at a node is
/// the statics of those loads.
void expectLumpedStatics(const ModelDescription& model, const Trajectory& run) {
  const RotorMesh& mesh = model.rotor_meshes.at(0);
  const std::size_t nodes = mesh.nodes.size();
  std::vector<double> at_m(nodes), load_N(nodes, 0.0);
  for (std::size_t k = 0; k < nodes; ++k) at_m[k] = mesh.nodes[k].position_m;
  for (std::size_t k = 0; k + 1 < nodes; ++k) {
    const double half = weightPerLength() * (at_m[k + 1] - at_m[k]) / 2;
    load_N[k] += half;
    load_N[k + 1] += half;
  }
  for (std::size_t k = 0; k < nodes; ++k)
    if (std::abs(at_m[k] - kDiskAt_m) < 1e-9) load_N[k] += kDisk_kg * kGravity;
  double largest = 0;
  for (std::size_t e = 0; e + 1 < nodes; ++e) {
    const std::string owner = elementOwner(e, nodes);
    const double a = pointLoadMoment(at_m[e], at_m, load_N), b = pointLoadMoment(at_m[e + 1], at_m, load_N);
    largest = std::max(largest, a);
    EXPECT_NEAR(firstValue(run, owner, "bending_moment_a"), a, 1e-6 * 100) << owner;
    EXPECT_NEAR(firstValue(run, owner, "bending_moment_b"), b, 1e-6 * 100) << owner;
  }
  // Under the disk: (W_shaft / 2 + W_disk 0.7) 0.3 m - W_shaft 0.3 * 0.15 m
  // = 58 N m, W_shaft = 153 N, W_disk = 200 N.
  EXPECT_GT(largest, 55);
}

TEST(BeamMoments, SimplySupportedShaftInEquilibriumIsTheStaticsOfItsNodeLoads) {
  const ModelDescription model = readModelString(simplySupportedShaft("lumped"), "supported.xml");
  ASSERT_GE(model.rotor_meshes.at(0).elements.size(), 10u);
  {
    SCOPED_TRACE("simbody");
    expectLumpedStatics(model, simulateWithSimbody(model));
  }
  {
    SCOPED_TRACE("direct");
    expectLumpedStatics(model, simulateDirect(model));
  }
}

// Consistent mass (direct engine): the shaft's weight q per length is the
// elements' work-equivalent loads f_e (q L_e / 2 and +-q L_e^2 / 12), which
// make the nodal displacements exact for the distributed load, so K d - f_e
// is the element's true end actions. With w along the load and s = w', the
// end actions conjugate to s_a, s_b are -EI w''(z_a) = M(z_a) and
// EI w''(z_b) = -M(z_b), M the sagging moment of the shaft under its
// distributed weight and the disk; f_e's are +q L_e^2 / 12 at a and
// -q L_e^2 / 12 at b. The channel, K d, is so M(z) + q L_e^2 / 12 at both
// ends (q L_e^2 / 12 at the supports, where M is 0).
TEST(BeamMoments, ConsistentMassReportsTheElasticEndMoment) {
  const ModelDescription model = readModelString(simplySupportedShaft("consistent"), "supported.xml");
  const Trajectory run = simulateDirect(model);
  const double q = weightPerLength(), W = kDisk_kg * kGravity;
  const double left_reaction = q * kLength_m / 2 + W * (kLength_m - kDiskAt_m) / kLength_m;
  auto moment = [&](double z) {
    return left_reaction * z - q * z * z / 2 - (z > kDiskAt_m ? W * (z - kDiskAt_m) : 0.0);
  };
  const RotorMesh& mesh = model.rotor_meshes.at(0);
  const std::size_t nodes = mesh.nodes.size();
  for (std::size_t e = 0; e + 1 < nodes; ++e) {
    const std::string owner = elementOwner(e, nodes);
    const double za = mesh.nodes[e].position_m, zb = mesh.nodes[e + 1].position_m;
    const double fixed_end = q * (zb - za) * (zb - za) / 12;
    EXPECT_NEAR(firstValue(run, owner, "bending_moment_a"), moment(za) + fixed_end, 1e-4) << owner;
    EXPECT_NEAR(firstValue(run, owner, "bending_moment_b"), moment(zb) + fixed_end, 1e-4) << owner;
  }
  // The offset is what tells the two readings apart: larger than the tolerance.
  EXPECT_GT(q * 0.1 * 0.1 / 12, 0.1);
}

TEST(BeamMoments, ChannelsAreNamedAlongTheShaftBeforeTheHousings) {
  const ModelDescription model = readModelString(simplySupportedShaft("lumped"), "supported.xml");
  const std::size_t elements = model.rotor_meshes.at(0).elements.size();
  for (const Trajectory& run : {simulateWithSimbody(model), simulateDirect(model)}) {
    // The two bearings' force_x, force_y, then the beams in mesh order.
    ASSERT_EQ(run.channels.size(), 4 + 2 * elements);
    EXPECT_EQ(run.channels[4].column(), "shaft_e00.bending_moment_a");
    EXPECT_EQ(run.channels[5].column(), "shaft_e00.bending_moment_b");
    EXPECT_EQ(run.channels[5].unit, "N m");
    EXPECT_EQ(run.channels.back().column(), elementOwner(elements - 1, elements + 1) + ".bending_moment_b");
  }
  // Off (the default), nothing is added.
  ModelDescription off = model;
  off.simulation.beam_moments = false;
  EXPECT_EQ(simulateDirect(off).channels.size(), 4u);
  EXPECT_EQ(simulateWithSimbody(off).channels.size(), 4u);
}

// summary.json's channel_peaks take the moments as any scalar channel: one
// entry per element end, its peak the largest |value|.
TEST(BeamMoments, SummaryReportsEachMomentsPeak) {
  const ModelDescription model = readModelString(simplySupportedShaft("lumped"), "supported.xml");
  const Trajectory run = simulateDirect(model);
  std::ostringstream json;
  writeRunSummaryJson(json, model, run, computeDropMetrics(model, run));
  const nlohmann::json summary = nlohmann::json::parse(json.str());
  const RotorMesh& mesh = model.rotor_meshes.at(0);
  const std::string owner = elementOwner(2, mesh.nodes.size());
  int found = 0;
  for (const auto& peak : summary.at("channel_peaks"))
    if (peak.at("owner") == owner && peak.at("quantity") == "bending_moment_b") {
      EXPECT_EQ(peak.at("unit"), "N m");
      // At rest in equilibrium: the value of every sample.
      EXPECT_NEAR(peak.at("peak_magnitude").get<double>(), firstValue(run, owner, "bending_moment_b"), 1e-9);
      ++found;
    }
  EXPECT_EQ(found, 1);
}

TEST(BeamMoments, ReaderRefusesThemOnALumpedRotor) {
  const std::string lumped = R"(<rotordrop format="1" title="lumped">
  <station name="S1" mass="10" polar_inertia="0.05" shaft_radius="40 mm"/>
  <magnetic_bearing name="amb" station="S1" stiffness="1e7" damping="1000"/>
  <simulation end_time="0.01"
              beam_moments="on"/>
</rotordrop>)";
  try {
    readModelString(lumped, "lumped.xml");
    FAIL() << "expected a ModelError";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), "lumped.xml");
    EXPECT_EQ(error.line(), 5);
    EXPECT_NE(error.message().find("attribute 'beam_moments' is \"on\", but the model has no beam elements"),
              std::string::npos)
        << error.message();
  }
  // The same through a <set> and through --set: at the <set>, and without a line.
  const std::string by_set = R"(<rotordrop format="1" title="lumped">
  <station name="S1" mass="10" polar_inertia="0.05" shaft_radius="40 mm"/>
  <magnetic_bearing name="amb" station="S1" stiffness="1e7" damping="1000"/>
  <set path="simulation.beam_moments" value="on"/>
</rotordrop>)";
  try {
    readModelString(by_set, "set.xml");
    FAIL() << "expected a ModelError";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), "set.xml");
    EXPECT_EQ(error.line(), 4);
  }
  EXPECT_THROW(readModelString(R"(<rotordrop format="1" title="lumped">
  <station name="S1" mass="10" polar_inertia="0.05" shaft_radius="40 mm"/>
</rotordrop>)",
                               "override.xml", {{"simulation.beam_moments", "on"}}),
               ModelError);
}

// Built in code, past the reader: both engines refuse it as well, rather than
// run without the channels the description asks for.
TEST(BeamMoments, EnginesRefuseThemOnALumpedRotorBuiltInCode) {
  ModelDescription lumped = readModelString(R"(<rotordrop format="1" title="lumped">
  <station name="S1" mass="10" polar_inertia="0.05" shaft_radius="40 mm"/>
  <magnetic_bearing name="amb" station="S1" stiffness="1e7" damping="1000"/>
  <simulation end_time="0.001"/>
</rotordrop>)",
                                            "lumped.xml");
  lumped.simulation.beam_moments = true;
  for (const bool simbody : {false, true}) {
    try {
      if (simbody)
        simulateWithSimbody(lumped);
      else
        simulateDirect(lumped);
      FAIL() << (simbody ? "Simbody" : "direct") << " engine ran a lumped rotor with beam_moments";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("beam_moments is \"on\", but the model has no beam elements"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace rotordrop
