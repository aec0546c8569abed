#include "rotordrop/model/ModelDescription.h"

#include <algorithm>
#include <stdexcept>

namespace rotordrop {
namespace {
template <class Items>
int indexByName(const Items& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int ModelDescription::stationIndex(const std::string& name) const {
  return indexByName(stations, name);
}

int ModelDescription::raceIndex(const std::string& name) const {
  return indexByName(races, name);
}

std::optional<double> ModelDescription::failureTime(const std::string& element) const {
  std::optional<double> earliest;
  for (const auto& failure : failures)
    if (std::find(failure.elements.begin(), failure.elements.end(), element) !=
        failure.elements.end())
      if (!earliest || failure.time_s < *earliest) earliest = failure.time_s;
  return earliest;
}

double ModelDescription::ringRadius(const RingContactDescription& contact) const {
  const int station = stationIndex(contact.station);
  if (station < 0)
    throw std::invalid_argument("ring contact '" + contact.name +
                                "' names unknown station '" + contact.station + "'");
  return stations[station].shaft_radius_m + contact.radial_clearance_m;
}

}  // namespace rotordrop
