// With every damping, friction and unbalance removed, repeated bouncing of the
// dropped rotor in its auxiliary bearings must conserve mechanical energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/TestModels.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

using namespace SimTK;

ModelDescription conservativeDrop() {
  ModelDescription m = test::paperRig();
  for (auto& s : m.stations) s.unbalance_eccentricity_m = 0;
  m.fluid_film_bearings.clear();  // journal bearing lost: the rotor bounces
  for (auto& shaft : m.shaft_couplings)
    shaft.bending_damping_N_s_m = shaft.torsional_damping_N_m_s_rad = 0;
  for (auto& s : m.race_supports) s.damping_N_s_m = s.torsional_damping_N_m_s_rad = s.drag_coefficient = 0;
  for (auto& c : m.ring_contacts) {
    c.contact_damping_N_s_m = 0;
    c.friction_law = FrictionLaw::None;
  }
  m.failures.front().time_s = 0;  // AMBs off from the start
  return m;
}

TEST(EnergyConservation, UndampedBouncingConservesEnergyOver50ms) {
  const ModelDescription model = conservativeDrop();
  SimbodyRotorModel rotor(model);
  // RK-Merson at accuracy 1e-9 (relative to the clearance length scale the
  // model sets) resolves every contact onset well enough for the bound below.
  RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(1e-9);
  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());
  stepper.stepTo(0.0);  // handle the failure event at t = 0

  double total_mass_kg = 0;
  for (const auto& s : model.stations) total_mass_kg += s.mass_kg;
  for (const auto& r : model.races) total_mass_kg += r.mass_kg;
  const double energy_scale_J = 9.81 * 0.25e-3 * total_mass_kg;

  const double initial_energy_J = rotor.system().calcEnergy(stepper.getState());
  double worst_drift_J = 0;
  int contact_episodes = 0;
  bool in_contact = false;
  for (double t = 1e-4; t <= 0.05 + 1e-12; t += 1e-4) {
    stepper.stepTo(t);
    const State& state = stepper.getState();
    worst_drift_J = std::max(worst_drift_J,
                             std::abs(rotor.system().calcEnergy(state) - initial_energy_J));
    const bool touching = rotor.contacts()[0].calcReport(state).normal_force_N > 0;
    if (touching && !in_contact) ++contact_episodes;
    in_contact = touching;
  }
  std::printf("episodes %d drift %.3g J of scale %.3g J\n", contact_episodes, worst_drift_J, energy_scale_J);
  EXPECT_GE(contact_episodes, 3) << "the test must cover repeated bouncing";
  EXPECT_LT(worst_drift_J, 1e-6 * energy_scale_J)
      << "energy scale g*c*sum(m) = " << energy_scale_J << " J";
}

}  // namespace
}  // namespace rotordrop
