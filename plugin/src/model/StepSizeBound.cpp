#include "rotordrop/model/StepSizeBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotordrop {

double contactPeriod(const ModelDescription& model, const RingContactDescription& contact) {
  const double inf = std::numeric_limits<double>::infinity();
  const int station = model.stationIndex(contact.station);
  if (station < 0) return inf;
  double mass_kg = model.stations[station].mass_kg;
  if (!contact.race.empty()) {
    const int race = model.raceIndex(contact.race);
    if (race >= 0) {
      const double race_mass_kg = model.races[race].mass_kg;
      mass_kg = mass_kg * race_mass_kg / (mass_kg + race_mass_kg);
    }
  }
  double stiffness_N_m = contact.contact_stiffness;
  if (contact.normal_law != NormalForceLaw::LinearSpringDamper) {
    const double n = contact.hertz_exponent;
    const double delta_m = kReferencePenetrationFraction * contact.radial_clearance_m;
    stiffness_N_m = n * contact.contact_stiffness * std::pow(delta_m, n - 1);
  }
  if (!(stiffness_N_m > 0) || !(mass_kg > 0)) return inf;
  return 2 * M_PI * std::sqrt(mass_kg / stiffness_N_m);
}

double maximumStepSize(const ModelDescription& model) {
  double shortest_s = std::numeric_limits<double>::infinity();
  for (const auto& contact : model.ring_contacts)
    shortest_s = std::min(shortest_s, contactPeriod(model, contact));
  return 0.25 * shortest_s;
}

}  // namespace rotordrop
