// TimoshenkoBeam::calcEndMoments (the beam_moments channels of the Simbody
// plugin) against the statics of a cantilever: clamped at z = 0, a tip force
// P at z = L bends the section at z by |M| = |P| (L - z), a tip moment M_0
// every section by M_0, whatever the beams' stiffness. Both loads act in a
// direction between x and y, so that both bending planes carry a part.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/FlexibleTestModels.h"
#include "rotordrop/simbody/RotorNodeBody.h"
#include "rotordrop/simbody/SimbodyLinearization.h"
#include "rotordrop/simbody/TimoshenkoBeam.h"

namespace rotordrop {
namespace {

using namespace SimTK;

struct Bench {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
};

NodeMassProperties nodeMass() {
  NodeMassProperties p;
  p.mass_kg = 1;
  p.diametral_inertia_kg_m2 = 0.01;
  p.polar_inertia_kg_m2 = 0.01;
  return p;
}

// A stubby tube (shear about 8 % of the tip deflection) in four elements.
TEST(BeamEndMoments, CantileverUnderTipLoadsIsTheClosedForm) {
  const double L = 0.3, P = 2000, M0 = 300;
  const int N = 4;
  BeamElementMesh element;
  element.length_m = L / N;
  element.properties = beamSection(0.08, 0.05, test::steel());
  const TimoshenkoBeam::Properties p = TimoshenkoBeam::fromMesh(element);
  for (const bool tip_force : {true, false}) {
    SCOPED_TRACE(tip_force ? "tip force" : "tip moment");
    Bench bench;
    MobilizedBody::Weld root(bench.matter.updGround(), Transform(),
                             Body::Rigid(MassProperties(5, Vec3(0), Inertia(0.1))), Transform());
    std::vector<RotorNodeBody> nodes;
    std::vector<TimoshenkoBeam> beams;
    std::vector<GeneralizedCoordinate> free;
    for (int k = 1; k <= N; ++k) {
      nodes.emplace_back(bench.matter.updGround(), k * L / N, nodeMass(), "n" + std::to_string(k));
      for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1, RotorNodeBody::Tilt2})
        free.push_back(nodes.back().coordinate(dof));
      beams.emplace_back(bench.forces,
                         k == 1 ? static_cast<const MobilizedBody&>(root) : nodes[k - 2].body(),
                         nodes.back().body(), p);
    }
    if (tip_force)
      Force::ConstantForce(bench.forces, nodes.back().updBody(), Vec3(0), Vec3(0.6 * P, -0.8 * P, 0));
    else
      Force::ConstantTorque(bench.forces, nodes.back().updBody(), Vec3(0.8 * M0, 0.6 * M0, 0));
    State state = bench.system.realizeTopology();
    const StaticEquilibriumResult result = solveStaticEquilibrium(bench.system, state, free);
    ASSERT_TRUE(result.converged);
    bench.system.realize(state, Stage::Position);

    for (int e = 0; e < N; ++e) {
      SCOPED_TRACE("element " + std::to_string(e));
      const double za = e * L / N, zb = (e + 1) * L / N;
      const TimoshenkoBeam::EndMoments m = beams[e].calcEndMoments(state);
      const double expected_a = tip_force ? P * (L - za) : M0;
      const double expected_b = tip_force ? P * (L - zb) : M0;
      EXPECT_NEAR(m.a_N_m, expected_a, 1e-6 * P * L);
      EXPECT_NEAR(m.b_N_m, expected_b, 1e-6 * P * L);
    }
  }
}

}  // namespace
}  // namespace rotordrop
