#include "DirectElementFactory.h"

#include <stdexcept>

#include "RingContactElement.h"

namespace rotordrop::direct {

// One maker per law, each defined in its element's file and called only here.
std::unique_ptr<DirectElement> makeFluidFilmBearing(const ElementSetUp& setup,
                                                    const FluidFilmBearingDescription& bearing);
std::unique_ptr<DirectElement> makeMagneticBearing(const ElementSetUp& setup,
                                                   const MagneticBearingDescription& bearing);
std::unique_ptr<DirectElement> makeShaftCoupling(const ElementSetUp& setup,
                                                 const ShaftCouplingDescription& coupling);
std::unique_ptr<DirectElement> makeRaceSupport(const ElementSetUp& setup,
                                               const RaceSupportDescription& support);
std::unique_ptr<RingContactElement> makeRingContact(const ElementSetUp& setup,
                                                    const RingContactDescription& contact);
std::unique_ptr<DirectElement> makeMount(const ElementSetUp& setup, const MountDescription& mount);
std::unique_ptr<DirectElement> makeControlledMagneticBearing(
    const ElementSetUp& setup, const ControlledMagneticBearingDescription& bearing);
std::unique_ptr<DirectElement> makeDrive(const ElementSetUp& setup, const DriveDescription& drive);
/// The dissipation channels of a race support and of a ring contact
/// (SimulationSettings::dissipation_channels), elements without force.
std::unique_ptr<DirectElement> makeRaceSupportDissipation(const DirectElement& support);
std::unique_ptr<DirectElement> makeRingContactDissipation(const RingContactElement& contact);
std::unique_ptr<DirectElement> makeBallBearing(const ElementSetUp& setup,
                                               const BallBearingDescription& bearing);
/// The dissipation channel of a ball bearing (friction_power), an element
/// without force.
std::unique_ptr<DirectElement> makeBallBearingDissipation(const DirectElement& bearing);
/// The housing stop of a support with one (RaceSupportDescription::hasStop).
std::unique_ptr<DirectElement> makeHousingStop(const ElementSetUp& setup,
                                               const RaceSupportDescription& support);

int ElementSetUp::station(const std::string& name, const std::string& element) const {
  const int station = model_.stationIndex(name);
  if (station >= 0) return station;
  throw std::invalid_argument("direct formulation: element '" + element +
                              "' names unknown station '" + name + "'");
}

int ElementSetUp::race(const std::string& name, const std::string& element,
                       const std::string& kind) const {
  const int race = model_.raceIndex(name);
  if (race < 0)
    throw std::invalid_argument("direct formulation: " + kind + " '" + element +
                                "' names unknown race '" + name + "'");
  return stationCount() + race;
}

double ElementSetUp::bodyMass_kg(int body) const {
  return body < stationCount() ? model_.stations[body].mass_kg
                               : model_.races[body - stationCount()].mass_kg;
}

HousingPoint ElementSetUp::housingPoint(const std::string& housing, double position_m) const {
  if (housing.empty()) return {};
  const int index = model_.housingIndex(housing);
  if (index < 0)
    throw std::invalid_argument("direct formulation: unknown housing '" + housing + "'");
  return {index, position_m - model_.housings[index].position_m};
}

DirectElements makeDirectElements(const ModelDescription& model) {
  const ElementSetUp setup(model);
  DirectElements out;
  std::vector<const DirectElement*> films, magnets, supports, mounts, drives, dissipation;
  auto keep = [&](std::unique_ptr<DirectElement> element, std::vector<const DirectElement*>* list) {
    if (list) list->push_back(element.get());
    out.in_force_order.push_back(std::move(element));
  };
  for (const auto& b : model.fluid_film_bearings) keep(makeFluidFilmBearing(setup, b), &films);
  for (const auto& b : model.magnetic_bearings) keep(makeMagneticBearing(setup, b), &magnets);
  for (const auto& c : model.shaft_couplings) keep(makeShaftCoupling(setup, c), nullptr);
  for (const auto& s : model.race_supports) keep(makeRaceSupport(setup, s), &supports);
  for (const auto& c : model.ring_contacts) {
    std::unique_ptr<RingContactElement> contact = makeRingContact(setup, c);
    out.contacts.push_back(contact.get());
    keep(std::move(contact), nullptr);
  }
  for (const auto& m : model.mounts) keep(makeMount(setup, m), &mounts);
  std::vector<const DirectElement*> controlled;
  for (const auto& b : model.controlled_magnetic_bearings)
    keep(makeControlledMagneticBearing(setup, b), &controlled);
  for (const auto& d : model.drives) keep(makeDrive(setup, d), &drives);
  std::vector<const DirectElement*> ball_bearings, stops;
  for (const auto& b : model.ball_bearings) keep(makeBallBearing(setup, b), &ball_bearings);
  for (const auto& s : model.race_supports)
    if (s.hasStop()) keep(makeHousingStop(setup, s), &stops);
  if (model.simulation.dissipation_channels) {
    for (const DirectElement* support : std::vector<const DirectElement*>(supports))
      keep(makeRaceSupportDissipation(*support), &dissipation);
    for (const RingContactElement* contact : out.contacts)
      keep(makeRingContactDissipation(*contact), &dissipation);
    for (const DirectElement* bearing : std::vector<const DirectElement*>(ball_bearings))
      keep(makeBallBearingDissipation(*bearing), &dissipation);
  }
  // The kinds declared beside their elements, last in both orders.
  std::vector<std::unique_ptr<DirectElement>> registered_elements;
  makeRegisteredDirectElements(setup, model, registered_elements);
  std::vector<const DirectElement*> registered;
  for (auto& element : registered_elements) keep(std::move(element), &registered);
  for (const auto* list : {&magnets, &films, &supports, &mounts, &controlled, &drives,
                           &ball_bearings, &stops, &dissipation, &registered})
    out.in_channel_order.insert(out.in_channel_order.end(), list->begin(), list->end());
  return out;
}

}  // namespace rotordrop::direct
