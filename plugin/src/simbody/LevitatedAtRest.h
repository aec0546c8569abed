#pragma once
// The levitated machine the plugin's linear analyses start from
// (SimbodyModes, SimbodyClosedLoopPoles): the homogeneous system, in which
// nothing fails or is disturbed and no unbalance forces it, and everything
// starts at rest, so that the equilibrium is the static one; and the check
// that the machine really is levitated there.

#include <stdexcept>
#include <string>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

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

/// Throws std::runtime_error naming the first contact that is closed in
/// equilibrium (realized to Stage::Position at least): a linear analysis
/// with open contacts, `analysis` (e.g. "the modal analysis"), would not
/// describe a rotor resting on its touchdown bearing.
inline void requireOpenContacts(const SimbodyRotorModel& simbody, const SimTK::State& equilibrium,
                                const std::string& analysis) {
  for (std::size_t c = 0; c < simbody.contacts().size(); ++c) {
    const auto report = simbody.contacts()[c].calcReport(equilibrium);
    if (!(report.penetration_m < 0))
      throw std::runtime_error(
          "contact '" + simbody.description().ring_contacts[c].name +
          "' is closed at the static equilibrium with every element working (penetration " +
          std::to_string(1e6 * report.penetration_m) + " um): the machine is not levitated, and " +
          analysis + " with open contacts does not describe it");
  }
}

}  // namespace rotordrop::detail
