#pragma once
// Models built in code for the engines' tests, so that each test states
// exactly what it contains and none depends on the XML reader.

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::test {

inline StationDescription station(const std::string& name, double mass_kg, double inertia_kg_m2,
                                  double shaft_radius_m = 0.03, double spin_rad_s = 0,
                                  double eccentricity_m = 0) {
  StationDescription s;
  s.name = name;
  s.mass_kg = mass_kg;
  s.polar_inertia_kg_m2 = inertia_kg_m2;
  s.shaft_radius_m = shaft_radius_m;
  s.initial_spin_rad_s = spin_rad_s;
  s.unbalance_eccentricity_m = eccentricity_m;
  return s;
}

inline RaceDescription race(const std::string& name, double mass_kg, double inertia_kg_m2) {
  RaceDescription r;
  r.name = name;
  r.mass_kg = mass_kg;
  r.polar_inertia_kg_m2 = inertia_kg_m2;
  return r;
}

inline MagneticBearingDescription magnet(const std::string& name, const std::string& station,
                                         double k, double c) {
  MagneticBearingDescription m;
  m.name = name;
  m.station = station;
  m.stiffness_N_m = k;
  m.damping_N_s_m = c;
  return m;
}

inline RaceSupportDescription support(const std::string& name, const std::string& race, double k,
                                      double c) {
  RaceSupportDescription s;
  s.name = name;
  s.race = race;
  s.stiffness_N_m = k;
  s.damping_N_s_m = c;
  return s;
}

inline RingContactDescription contact(const std::string& name, const std::string& station,
                                      const std::string& race, double clearance_m,
                                      double kc = 5e8, double cc = 200,
                                      FrictionLaw friction = FrictionLaw::ElasticStickSlip) {
  RingContactDescription c;
  c.name = name;
  c.station = station;
  c.race = race;
  c.radial_clearance_m = clearance_m;
  c.contact_stiffness = kc;
  c.contact_damping_N_s_m = cc;
  c.friction_law = friction;
  c.static_friction = 0.5;
  c.kinetic_friction = 0.2;
  return c;
}

inline SimulationSettings settings(IntegratorKind kind, double end_s, double output_s,
                                   double accuracy = 1e-8, double step_s = 1e-5) {
  SimulationSettings s;
  s.integrator = kind;
  s.end_time_s = end_s;
  s.output_interval_s = output_s;
  s.accuracy = accuracy;
  s.fixed_step_s = step_s;
  return s;
}

/// The seed paper's rig (Table 1) with the geometry fixed as in
/// models/paper_rig.xml, written out independently of the XML reader:
/// stations M1 M2 M3, races race1 race3, AMBs amb1 amb3, journal bearing jb,
/// shaft, supports aux1 aux3, contacts contact1 contact3 jb_bore.
inline ModelDescription paperRig(double kb_N_m = 1e7, double cb_N_s_m = 1000) {
  ModelDescription m;
  m.title = "paper rig (test copy)";
  const double spin = 22000 * 2 * 3.14159265358979323846 / 60;
  m.stations = {station("M1", 14.9, 0.083, 0.0635, spin), station("M2", 14.9, 0.149, 0.0635, spin, 5.73e-7),
                station("M3", 14.9, 0.083, 0.0635, spin)};
  m.races = {race("race1", 2, 0.01), race("race3", 2, 0.01)};
  FluidFilmBearingDescription jb;
  jb.name = "jb";
  jb.station = "M2";
  jb.kxx_N_m = 2.17e9; jb.kxy_N_m = 2.31e6; jb.kyx_N_m = 13.86e6; jb.kyy_N_m = 2.17e9;
  jb.cxx_N_s_m = 803e3; jb.cxy_N_s_m = 2276; jb.cyx_N_s_m = -210; jb.cyy_N_s_m = 803e3;
  m.fluid_film_bearings = {jb};
  m.magnetic_bearings = {magnet("amb1", "M1", 1.75e7, 1000), magnet("amb3", "M3", 1.75e7, 1000)};
  ShaftCouplingDescription shaft;
  shaft.name = "shaft";
  shaft.stations = {"M1", "M2", "M3"};
  shaft.bending_stiffness_N_m = 114e6;
  shaft.bending_damping_N_s_m = 1646.9;
  shaft.torsional_stiffness_N_m_rad = 1e6;
  shaft.torsional_damping_N_m_s_rad = 15.56;
  m.shaft_couplings = {shaft};
  auto aux1 = support("aux1", "race1", kb_N_m, cb_N_s_m);
  auto aux3 = support("aux3", "race3", kb_N_m, cb_N_s_m);
  aux1.torsional_damping_N_m_s_rad = aux3.torsional_damping_N_m_s_rad = 1e-4;
  aux1.drag_coefficient = aux3.drag_coefficient = 0.0015;
  aux1.drag_radius_m = aux3.drag_radius_m = 0.0635 + 0.25e-3;  // the ring radius
  m.race_supports = {aux1, aux3};
  m.ring_contacts = {contact("contact1", "M1", "race1", 0.25e-3),
                     contact("contact3", "M3", "race3", 0.25e-3),
                     contact("jb_bore", "M2", "", 0.30e-3)};
  FailureEvent drop;
  drop.time_s = 0.1;
  drop.elements = {"amb1", "amb3"};
  m.failures = {drop};
  return m;
}

/// The paper rig with every element kind and option the formulations know
/// made to act: the journal bearing fails with the AMBs, the journal bore is a
/// Hertz contact with Stribeck friction, and the auxiliary clearances are
/// smaller so that contacts close early.
inline ModelDescription allElementsRig() {
  ModelDescription m = paperRig(1e7, 200);
  m.title = "all elements";
  for (auto& c : m.ring_contacts) c.radial_clearance_m = c.race.empty() ? 2e-4 : 1e-4;
  auto& bore = m.ring_contacts[2];
  bore.normal_law = NormalForceLaw::HertzViscous;
  bore.hertz_exponent = 1.5;
  bore.friction_law = FrictionLaw::Stribeck;
  m.failures.front().elements.push_back("jb");
  m.simulation = settings(IntegratorKind::RungeKutta4Fixed, 0.3, 1e-4);
  return m;
}

}  // namespace rotordrop::test
