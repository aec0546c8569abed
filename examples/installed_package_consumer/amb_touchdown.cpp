// A user's model built directly in Simbody with rotordrop's force elements:
// a single rigid rotor disc on a magnetic bearing, a touchdown race on a
// support, and the ring contact between them. The AMB fails at 20 ms; the
// program checks that the rotor then lands in the race and exits non-zero if
// the physics does not come out as expected.
#include <cmath>
#include <cstdio>

#include <Simbody.h>

#include "rotordrop/simbody/ElementFailureHandler.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/RingContact.h"

using namespace SimTK;

int main() {
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity(forces, matter, Vec3(9.81, 0, 0));  // x is down
  system.setDefaultLengthScale(1e-4);

  const Body::Rigid disc(MassProperties(10, Vec3(0), Inertia(0.05)));
  const Body::Rigid ring(MassProperties(1, Vec3(0), Inertia(0.005)));
  MobilizedBody::Planar rotor(matter.updGround(), Transform(), disc, Transform());
  MobilizedBody::Planar race(matter.updGround(), Transform(), ring, Transform());

  // The elements take the model's description structs as their parameters,
  // checked against the model format's ranges when they are built.
  rotordrop::MagneticBearingDescription amb_parameters;
  amb_parameters.name = "amb";
  amb_parameters.stiffness_N_m = 1e7;
  amb_parameters.damping_N_s_m = 2000;
  rotordrop::MagneticBearing amb(forces, rotor, Vec3(0), Vec3(0), amb_parameters);
  rotordrop::RaceSupportDescription support_parameters;
  support_parameters.name = "support";
  support_parameters.stiffness_N_m = 2e7;
  support_parameters.damping_N_s_m = 500;
  support_parameters.drag_coefficient = 0.0015;
  support_parameters.drag_radius_m = 0.05;
  rotordrop::RaceSupport support(forces, race, Vec3(0), support_parameters);
  rotordrop::RingContactDescription contact_parameters;
  contact_parameters.name = "contact";
  contact_parameters.radial_clearance_m = 0.2e-3;
  contact_parameters.contact_stiffness = 3e8;
  contact_parameters.contact_damping_N_s_m = 2000;
  contact_parameters.static_friction = 0.3;
  contact_parameters.kinetic_friction = 0.15;
  const double shaft_radius_m = 0.05;
  rotordrop::RingContact contact(forces, rotor, Vec3(0), shaft_radius_m, race, Vec3(0),
                                 contact_parameters);
  system.addEventHandler(new rotordrop::ElementFailureHandler(0.02, {amb}));

  State state = system.realizeTopology();
  rotor.setU(state, Vec3(1000, 0, 0));  // rad/s
  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-6);
  TimeStepper stepper(system, integrator);
  stepper.initialize(state);

  double first_contact_s = -1, peak_force_N = 0;
  for (double t = 1e-4; t <= 0.06 + 1e-12; t += 1e-4) {
    stepper.stepTo(t);
    const auto report = contact.calcReport(stepper.getState());
    if (report.normal_force_N > 0 && first_contact_s < 0) first_contact_s = t;
    peak_force_N = std::max(peak_force_N, report.normal_force_N);
  }
  const double race_spin = race.getU(stepper.getState())[0];
  std::printf("first contact %.4f s, peak normal force %.0f N, race spin %.1f rad/s\n",
              first_contact_s, peak_force_N, race_spin);
  // Free fall through 0.2 mm takes sqrt(2 c / g) = 6.4 ms after the failure.
  const bool landed_in_time = first_contact_s > 0.02 && first_contact_s < 0.02 + 0.0075;
  const bool race_spun_up = race_spin > 1.0;
  return landed_in_time && race_spun_up && peak_force_N > 10 * 9.81 ? 0 : 1;
}
