// One evaluation of the rotor's forces in the Simbody plugin must not touch
// the heap: it runs tens of thousands of times per drop, under the
// integrator, and an allocation there costs more than the force law itself.
// Every force element of the model (bearings, supports, contacts in sliding
// contact, shaft coupling, beams, gravity) is evaluated from a realized state
// into preallocated arrays, as the force subsystem does in each realize.
#include <gtest/gtest.h>

#include <string>

#include "common/AllocationCounter.h"
#include "common/TestModels.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

using namespace SimTK;

struct ForceEvaluation {
  Vector_<SpatialVec> body_forces;
  Vector_<Vec3> particle_forces;
  Vector mobility_forces;
  explicit ForceEvaluation(const SimbodyMatterSubsystem& matter)
      : body_forces(matter.getNumBodies()), particle_forces(matter.getNumParticles()),
        mobility_forces(matter.getNumMobilities()) {}
  // Allocations while every force of the subsystem adds its contribution,
  // repeated so that a lazily grown buffer would be seen too.
  long long allocationsOf(const GeneralForceSubsystem& forces, const State& state) {
    const long long before = test::allocationCount();
    for (int repeat = 0; repeat < 20; ++repeat)
      for (int i = 0; i < forces.getNumForces(); ++i)
        forces.getForce(ForceIndex(i)).calcForceContribution(state, body_forces, particle_forces,
                                                             mobility_forces);
    return test::allocationCount() - before;
  }
};

// A lumped rig with every element kind acting: each station pressed into its
// ring and sliding, so every branch of the contact and friction laws runs.
TEST(SimbodyForceAllocation, LumpedRigForcesDoNotAllocate) {
  ASSERT_TRUE(test::allocationCountingWorks()) << "the allocation hook is not in place";
  SimbodyRotorModel rotor(test::allElementsRig());
  State state = rotor.makeInitialState();
  const ModelDescription& m = rotor.description();
  for (const auto& contact : m.ring_contacts) {
    const auto& body = rotor.stations().at(static_cast<std::size_t>(m.stationIndex(contact.station)));
    body.setOneQ(state, 1, 1.5 * contact.radial_clearance_m);  // q = (theta, x, y)
  }
  rotor.system().realize(state, Stage::Velocity);
  ForceEvaluation evaluation(rotor.matter());
  evaluation.allocationsOf(rotor.forces(), state);  // the first call may size Simbody's own caches
  EXPECT_EQ(evaluation.allocationsOf(rotor.forces(), state), 0);
  double contact_force_N = 0;
  for (const RingContact& contact : rotor.contacts()) contact_force_N += contact.calcReport(state).normal_force_N;
  EXPECT_GT(contact_force_N, 0);  // the contact branch did run
  // The elements' output channels, sampled at every output time, into a
  // vector already of their size.
  std::vector<double> channels(rotor.channels().size());
  const long long before_channels = test::allocationCount();
  for (int repeat = 0; repeat < 20; ++repeat) rotor.sampleChannels(state, channels);
  EXPECT_EQ(test::allocationCount() - before_channels, 0);
  EXPECT_EQ(channels.size(), 12u);
  // And the counter counts (so the zero above means something).
  { Vector probe(1000, 0.0); }
  EXPECT_GT(test::allocationCount(), 0);
}

// The flexible compressor rotor: Timoshenko beams between 29 nodes, its
// bearings and contacts measured in their stators' frames.
TEST(SimbodyForceAllocation, FlexibleRotorForcesDoNotAllocate) {
  ASSERT_TRUE(test::allocationCountingWorks()) << "the allocation hook is not in place";
  SimbodyRotorModel rotor(readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/compressor/drop_both_ambs.xml",
                                        {{"rotor.start", "centred"}}));
  State state = rotor.makeInitialState();
  rotor.system().realize(state, Stage::Velocity);
  ForceEvaluation evaluation(rotor.matter());
  evaluation.allocationsOf(rotor.forces(), state);
  EXPECT_EQ(evaluation.allocationsOf(rotor.forces(), state), 0);
  EXPECT_GT(rotor.beams().size(), 20u);
}

}  // namespace
}  // namespace rotordrop
