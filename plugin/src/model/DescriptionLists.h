#pragma once
// The lists of a ModelDescription in one place, so that the passes that
// treat every element alike (the comparison, the declared-range checks)
// cannot miss a kind: the kinds whose storage the schema declares
// (ElementStorage, ModelSchema.h) are walked through it, the others, which
// have hand code, are listed here once. ElementStorageTest holds the two to
// every list of ModelDescription, each once.

#include <string>
#include <type_traits>
#include <utility>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ElementDeclaration.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {

/// Calls f(field, list_of_each_model...) for every element list of the given
/// models (one or two, of the same shape) that the schema does not store, in
/// the order of ModelDescription. The rotors' sections and disks are inside
/// RotorDescription; the meshes are derived, not descriptions, and are not
/// visited.
template <class F, class... Models>
void forEachDescriptionList(F&& f, Models&... models) {
  f("materials", models.materials...);
  f("rotors", models.rotors...);
  f("shaft_couplings", models.shaft_couplings...);
  f("race_supports", models.race_supports...);
  f("ring_contacts", models.ring_contacts...);
  f("controlled_magnetic_bearings", models.controlled_magnetic_bearings...);
  f("failures", models.failures...);
  f("drives", models.drives...);
  f("ball_bearings", models.ball_bearings...);
}

/// Calls f(storage) for every element kind the schema stores, in schema
/// order.
template <class F>
void forEachStoredKind(F&& f) {
  for (const ElementSchema& element : modelSchema())
    if (element.storage.declared()) f(element.storage);
}

/// Calls f(description, name) for every description of one model that is
/// not stored (forEachStoredKind): each element (with the rotors' sections
/// and disks), the simulation settings and the model itself (it holds
/// gravity).
template <class F>
void forEachUnstoredDescription(const ModelDescription& model, F&& f) {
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
