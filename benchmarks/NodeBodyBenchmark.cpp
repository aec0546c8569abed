// The cost of one Simbody right-hand side of a flexible rotor with its nodes
// as one mobilized body each (RotorNodeBody::Realisation::SingleBody, the
// NodeMobilizer) against the chain of four built-ins (Realisation::Chain), in
// the same process and interleaved round by round (the machine is shared, so
// only a comparison made this way means much). The system is what the
// plugin builds for a flexible rotor without its bearings: N nodes 0.1 m
// apart joined by Timoshenko beams (an 80 mm steel shaft), under gravity,
// spinning at 12 000 rpm with small lateral deflections. One evaluation is
// realize(Acceleration) after a change of q (so every stage is recomputed).
// Not a test: no speed is asserted (docs/performance.md, "Flexible rotors").
//
//   rotordrop_node_body_benchmark [--nodes 13,21] [--evaluations 2000] [--rounds 5]
//       [--only chain|single]   (one realisation alone, e.g. under perf)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "rotordrop/simbody/RotorNodeBody.h"
#include "rotordrop/simbody/TimoshenkoBeam.h"

namespace {

using namespace SimTK;
using rotordrop::RotorNodeBody;

constexpr double kPi = 3.14159265358979323846;

struct RotorSystem {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  std::vector<RotorNodeBody> nodes;
  State state;

  RotorSystem(int node_count, RotorNodeBody::Realisation realisation) {
    Force::Gravity(forces, matter, Vec3(0, -9.81, 0));
    const double spacing_m = 0.1, radius_m = 0.04, density_kg_m3 = 7800;
    const double area_m2 = kPi * radius_m * radius_m;
    const double second_moment_m4 = kPi * std::pow(radius_m, 4) / 4;
    rotordrop::NodeMassProperties p;
    p.mass_kg = density_kg_m3 * area_m2 * spacing_m;
    p.diametral_inertia_kg_m2 = density_kg_m3 * second_moment_m4 * spacing_m;
    p.polar_inertia_kg_m2 = 2 * p.diametral_inertia_kg_m2;
    p.unbalance_kg_m = 1e-5;
    nodes.reserve(node_count);
    for (int k = 0; k < node_count; ++k)
      nodes.emplace_back(matter.updGround(), spacing_m * k, p, "n" + std::to_string(k),
                         realisation);
    rotordrop::TimoshenkoBeam::Properties beam;
    beam.length_m = spacing_m;
    beam.youngs_modulus_Pa = 2.1e11;
    beam.shear_modulus_Pa = 8.1e10;
    beam.area_m2 = area_m2;
    beam.second_moment_m4 = second_moment_m4;
    beam.polar_moment_m4 = 2 * second_moment_m4;
    beam.shear_coefficient = 0.9;
    beam.stiffness_damping_s = 2e-5;
    for (int k = 0; k + 1 < node_count; ++k)
      rotordrop::TimoshenkoBeam(forces, nodes[k].body(), nodes[k + 1].body(), beam);
    state = system.realizeTopology();
    for (int k = 0; k < node_count; ++k) {
      const double s = std::sin(kPi * k / (node_count - 1));
      nodes[k].setQ(state, RotorNodeBody::X, 1e-4 * s);
      nodes[k].setQ(state, RotorNodeBody::Y, -2e-4 * s);
      nodes[k].setQ(state, RotorNodeBody::Tilt1, 1e-3 * s);
      nodes[k].setQ(state, RotorNodeBody::Tilt2, -1e-3 * s);
      nodes[k].setU(state, RotorNodeBody::X, 1e-2 * s);
      nodes[k].setU(state, RotorNodeBody::Spin, 1256.6);
    }
  }

  // Microseconds per evaluation over count evaluations.
  double timeEvaluations(int count) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
      state.updQ()[0] += (i % 2 ? -1e-9 : 1e-9);  // invalidates Position and later
      system.realize(state, Stage::Acceleration);
    }
    return 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
           count;
  }
};

std::vector<int> parseList(const std::string& text) {
  std::vector<int> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> node_counts = {13, 21};
  int evaluations = 2000, rounds = 5;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--nodes" && has_value) node_counts = parseList(argv[++i]);
    else if (a == "--evaluations" && has_value) evaluations = std::atoi(argv[++i]);
    else if (a == "--rounds" && has_value) rounds = std::atoi(argv[++i]);
    else if (a == "--only" && has_value && (std::string(argv[i + 1]) == "chain" ||
                                            std::string(argv[i + 1]) == "single"))
      only = argv[++i];
    else {
      std::printf("usage: rotordrop_node_body_benchmark [--nodes 13,21] [--evaluations 2000] "
                  "[--rounds 5] [--only chain|single]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  std::printf("| nodes | realisation | mobilized bodies | us / evaluation (min of %d rounds of %d) |\n",
              rounds, evaluations);
  std::printf("|---|---|---|---|\n");
  for (const int n : node_counts) {
    RotorSystem single(n, RotorNodeBody::Realisation::SingleBody);
    RotorSystem chain(n, RotorNodeBody::Realisation::Chain);
    double best_single = std::numeric_limits<double>::infinity(), best_chain = best_single;
    for (int r = 0; r < rounds; ++r) {
      if (only != "single") best_chain = std::min(best_chain, chain.timeEvaluations(evaluations));
      if (only != "chain") best_single = std::min(best_single, single.timeEvaluations(evaluations));
    }
    std::printf("| %d | chain | %d | %.2f |\n", n, chain.matter.getNumBodies() - 1, best_chain);
    std::printf("| %d | single body | %d | %.2f |\n", n, single.matter.getNumBodies() - 1,
                best_single);
    std::printf("| %d | ratio chain / single | | %.2f |\n", n, best_chain / best_single);
    std::fflush(stdout);
  }
  return 0;
}
