#pragma once
// Synthetic models and trajectories with known answers for the analysis
// tests: no engine is involved, so the expected values follow from the
// formulas used to build the samples, not from the code under test.

#include <cmath>
#include <functional>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::testing {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAuxClearance_m = 200e-6;
constexpr double kJournalClearance_m = 300e-6;
constexpr double kShaftRadius_m = 0.0635;
constexpr double kDropTime_s = 0.1;

/// Three stations like the paper's rig; M1 and M3 sit in races race1, race3
/// (contacts aux1, aux3); M2 in a fixed journal ring (contact journal).
/// Gravity along +x (the paper's x is vertical, downward). The AMBs fail at
/// kDropTime_s.
inline ModelDescription syntheticModel() {
  ModelDescription model;
  model.title = "synthetic drop";
  for (const char* name : {"M1", "M2", "M3"}) {
    StationDescription station;
    station.name = name;
    station.mass_kg = 14.9;
    station.polar_inertia_kg_m2 = name == std::string("M2") ? 0.149 : 0.083;
    station.shaft_radius_m = kShaftRadius_m;
    station.initial_spin_rad_s = 2303.8;
    model.stations.push_back(station);
  }
  for (const char* name : {"race1", "race3"}) {
    RaceDescription race;
    race.name = name;
    race.mass_kg = 2;
    race.polar_inertia_kg_m2 = 0.01;
    model.races.push_back(race);
  }
  auto contact = [&](const char* name, const char* station, const char* race, double c) {
    RingContactDescription description;
    description.name = name;
    description.station = station;
    description.race = race;
    description.radial_clearance_m = c;
    description.contact_stiffness = 5e8;
    model.ring_contacts.push_back(description);
  };
  contact("aux1", "M1", "race1", kAuxClearance_m);
  contact("journal", "M2", "", kJournalClearance_m);
  contact("aux3", "M3", "race3", kAuxClearance_m);
  for (const char* name : {"amb1", "amb3"}) {
    MagneticBearingDescription amb;
    amb.name = name;
    amb.station = name == std::string("amb1") ? "M1" : "M3";
    amb.stiffness_N_m = 1.75e7;
    amb.damping_N_s_m = 1000;
    model.magnetic_bearings.push_back(amb);
  }
  for (const char* name : {"support1", "support3"}) {
    RaceSupportDescription support;
    support.name = name;
    support.race = name == std::string("support1") ? "race1" : "race3";
    support.stiffness_N_m = 1e7;
    support.damping_N_s_m = 1000;
    model.race_supports.push_back(support);
  }
  FailureEvent failure;
  failure.time_s = kDropTime_s;
  failure.elements = {"amb1", "amb3"};
  model.failures.push_back(failure);
  model.simulation.end_time_s = 0.3;
  return model;
}

/// Samples t = 0, dt, ..., end (inclusive) with every body at rest at the
/// centre and every contact open, then lets fill(sample_index, sample) set
/// what the test needs.
inline Trajectory makeTrajectory(const ModelDescription& model, double dt_s, double end_s,
                                 const std::function<void(int, TrajectorySample&)>& fill) {
  Trajectory trajectory;
  for (const auto& s : model.stations) trajectory.station_names.push_back(s.name);
  for (const auto& r : model.races) trajectory.race_names.push_back(r.name);
  for (const auto& c : model.ring_contacts) trajectory.contact_names.push_back(c.name);
  const int count = static_cast<int>(std::lround(end_s / dt_s)) + 1;
  for (int i = 0; i < count; ++i) {
    TrajectorySample sample;
    sample.time_s = i * dt_s;
    sample.stations.resize(model.stations.size());
    for (std::size_t s = 0; s < model.stations.size(); ++s)
      sample.stations[s].spin_rad_s = model.stations[s].initial_spin_rad_s;
    sample.races.resize(model.races.size());
    sample.contacts.resize(model.ring_contacts.size());
    for (auto& contact : sample.contacts) contact.penetration_m = -kAuxClearance_m;
    fill(i, sample);
    trajectory.samples.push_back(sample);
  }
  trajectory.statistics.engine = "synthetic";
  trajectory.statistics.integrator = "none";
  return trajectory;
}

}  // namespace rotordrop::testing
