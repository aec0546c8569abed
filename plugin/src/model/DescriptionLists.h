#pragma once
// The lists of a ModelDescription in one place, so that the passes that
// treat every element alike (the comparison, the declared-range checks)
// cannot miss a kind: a new list in ModelDescription is added here once.

#include <string>
#include <type_traits>
#include <utility>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// Calls f(field, list_of_each_model...) for every element list of the given
/// models (one or two, of the same shape), in the order of ModelDescription.
/// The rotors' sections and disks are inside RotorDescription; the meshes
/// are derived, not descriptions, and are not visited.
template <class F, class... Models>
void forEachDescriptionList(F&& f, Models&... models) {
  f("materials", models.materials...);
  f("rotors", models.rotors...);
  f("stations", models.stations...);
  f("races", models.races...);
  f("fluid_film_bearings", models.fluid_film_bearings...);
  f("magnetic_bearings", models.magnetic_bearings...);
  f("shaft_couplings", models.shaft_couplings...);
  f("race_supports", models.race_supports...);
  f("ring_contacts", models.ring_contacts...);
  f("housings", models.housings...);
  f("mounts", models.mounts...);
  f("controlled_magnetic_bearings", models.controlled_magnetic_bearings...);
  f("failures", models.failures...);
  f("perturbations", models.perturbations...);
  f("drives", models.drives...);
  f("ball_bearings", models.ball_bearings...);
}

namespace detail {
template <class T, class = void>
struct HasName : std::false_type {};
template <class T>
struct HasName<T, std::void_t<decltype(std::declval<const T&>().name)>> : std::true_type {};
template <class T, class = void>
struct HasSourceLine : std::false_type {};
template <class T>
struct HasSourceLine<T, std::void_t<decltype(std::declval<const T&>().source_line)>>
    : std::true_type {};
}  // namespace detail

/// Whether a description remembers the line of the model file it was read
/// from (source_line): the reader sets it for every element, and the
/// comparison leaves it out, since where a value came from is not part of
/// the model.
template <class Description>
constexpr bool kHasSourceLine = detail::HasSourceLine<Description>::value;

/// The element's name for messages, empty for unnamed ones (failures).
template <class Description>
std::string descriptionName(const Description& description) {
  if constexpr (detail::HasName<Description>::value) return description.name;
  else return "";
}

/// Calls f(description, name) for every description of one model: each
/// element (with the rotors' sections and disks), the simulation settings
/// and the model itself (it holds gravity).
template <class F>
void forEachDescription(const ModelDescription& model, F&& f) {
  forEachDescriptionList(
      [&](const char*, const auto& list) {
        for (const auto& item : list) {
          f(item, descriptionName(item));
          if constexpr (std::is_same_v<std::decay_t<decltype(item)>, RotorDescription>) {
            for (const auto& section : item.sections) f(section, section.name);
            for (const auto& disk : item.disks) f(disk, disk.name);
          }
        }
      },
      model);
  f(model.simulation, std::string());
  f(model, std::string());
}

}  // namespace rotordrop
