#pragma once
// The model of the levitated machine the plugin's linear analyses start
// from (SimbodyModes, SimbodyClosedLoopPoles): the homogeneous system, in
// which nothing fails or is disturbed and no unbalance forces it, and
// everything starts at rest, so that the equilibrium is the static one.

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::detail {

inline ModelDescription levitatedAtRest(ModelDescription model) {
  model.failures.clear();
  model.perturbations.clear();
  for (auto& rotor : model.rotors) {
    rotor.start_at_equilibrium = true;
    rotor.initial_spin_rad_s = 0;
    for (auto& disk : rotor.disks) disk.unbalance_kg_m = 0;
  }
  for (auto& station : model.stations) {
    station.initial_spin_rad_s = 0;
    station.unbalance_eccentricity_m = 0;
  }
  for (auto& race : model.races) race.initial_spin_rad_s = 0;
  return model;
}

}  // namespace rotordrop::detail
