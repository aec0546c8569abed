#pragma once
// Element kinds declared beside their element instead of in the shared
// model-layer files (issue 8: "a new force element in at most 6 files").
// Such a kind is one header plugin/include/rotordrop/model/elements/<Kind>.h
// holding its description struct <Kind>Description (name, source_line and
// the members its attributes fill) and its declaration
// `ElementSchema declare<Kind>()` in the words of ElementDeclaration.h, with
// `registeredIn<...>()` as its storage. The build finds the headers
// (plugin/CMakeLists.txt) and generates the lists that call, per kind:
//  - declare<Kind>() in the model layer (modelSchema() ends with them, in
//    the headers' alphabetical order), so that the reader, the writer, the
//    comparison, the declared-range checks, the XSD and docs/model-format.md
//    take the kind from its declaration;
//  - build<Kind>(SimbodyElementContext, description) in the Simbody plugin,
//    declared in rotordrop/simbody/<Kind>.h (SimbodyElementContext.h);
//  - make<Kind>(ElementSetUp, description) in the direct engine, defined in
//    plugin/src/direct/<Kind>Element.cpp.
// Both engines build the elements in that kind order, each kind's in file
// order, and write their channels (ElementSchema::channels) after the
// built-in kinds' (ModelOutputChannels.h).

#include <any>
#include <map>
#include <typeindex>
#include <vector>

namespace rotordrop {

struct ElementSchema;

/// The descriptions of every registered kind in a model, one list per
/// description type. Copyable like the rest of ModelDescription.
class RegisteredElementLists {
 public:
  /// The list of a kind, created empty on first use.
  template <class Description>
  std::vector<Description>& of() {
    std::any& list = lists_[typeid(Description)];
    if (!list.has_value()) list = std::vector<Description>();
    return std::any_cast<std::vector<Description>&>(list);
  }
  /// The list of a kind (empty if the model has none).
  template <class Description>
  const std::vector<Description>& of() const {
    static const std::vector<Description> kNone;
    const auto found = lists_.find(typeid(Description));
    return found == lists_.end() ? kNone
                                 : std::any_cast<const std::vector<Description>&>(found->second);
  }

 private:
  std::map<std::type_index, std::any> lists_;
};

/// The declarations of the registered kinds, in the order above: generated
/// by the build from the headers under rotordrop/model/elements/.
std::vector<ElementSchema> registeredElementSchemas();

}  // namespace rotordrop
