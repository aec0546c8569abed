#pragma once
// Builds the direct engine's elements (DirectElement.h) from a
// ModelDescription: the one place in the direct engine that lists the kinds
// of element, their order of summation and their order of output channels.

#include <memory>
#include <string>
#include <vector>

#include "rotordrop/direct/DirectElement.h"
#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::direct {

class RingContactElement;

/// What an element's set-up needs from the model besides its own
/// description: the formulation's body numbering (stations, then races) and
/// the housing points.
class ElementSetUp {
 public:
  explicit ElementSetUp(const ModelDescription& model) : model_(model) {}
  const ModelDescription& model() const { return model_; }
  int stationCount() const { return static_cast<int>(model_.stations.size()); }
  /// The body index of a station; throws naming the element if unknown.
  int station(const std::string& name, const std::string& element) const;
  /// The body index of a race; throws naming the element if unknown.
  int race(const std::string& name, const std::string& element, const std::string& kind) const;
  double bodyMass_kg(int body) const;
  /// The point of the named housing at axial position_m (the ground if empty).
  HousingPoint housingPoint(const std::string& housing, double position_m) const;

 private:
  const ModelDescription& model_;
};

/// The model's elements, owned in the order their forces are summed
/// (fluid-film bearings, magnetic bearings, shaft couplings, race supports,
/// ring contacts, mounts: the order of the formulation before issue 8, so
/// that results do not change; controlled magnetic bearings, drives,
/// ball bearings and housing stops after them), and the same elements in the order of their output channels
/// (magnetic bearings, fluid-film bearings, race supports, mounts,
/// controlled magnetic bearings, drives, ball bearings, housing stops,
/// dissipation: supports, contacts, ball bearings; ModelOutputChannels.h,
/// docs/results-format.md). New kinds go at the end of both, so that older
/// models keep their sums and channels.
struct DirectElements {
  std::vector<std::unique_ptr<DirectElement>> in_force_order;
  std::vector<const DirectElement*> in_channel_order;
  std::vector<RingContactElement*> contacts;  // model order
};

DirectElements makeDirectElements(const ModelDescription& model);

// The makers, one per law in its own file (e.g. makeMount in
// MountElement.cpp), are declared in DirectElementFactory.cpp, their one
// caller: a new element adds its declaration and its call there.

}  // namespace rotordrop::direct
