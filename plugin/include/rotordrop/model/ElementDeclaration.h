#pragma once
// The vocabulary an element's declaration is written in (ModelSchema.h): an
// attribute's kind, default, range and doc, the description member it fills
// (bound), what a reference may name, and the element's properties (attachable
// to the rotor, may fail, where its descriptions are kept). ModelSchema.cpp
// declares the built-in kinds with it, and a kind declared beside its element
// (plugin/include/rotordrop/model/elements/, RegisteredElements.h) uses the
// same words, so both are read, written, compared and range-checked alike.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rotordrop/model/AggregateFieldCount.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {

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

namespace declare {

using K = QuantityKind;

inline AttributeSchema required(std::string name, QuantityKind kind, std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.required = true;
  attribute.doc = std::move(doc);
  return attribute;
}

inline AttributeSchema optional(std::string name, QuantityKind kind, std::string default_value,
                         std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.default_value = std::move(default_value);
  attribute.doc = std::move(doc);
  return attribute;
}

inline AttributeSchema derived(std::string name, QuantityKind kind, std::string default_note,
                        std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.default_note = std::move(default_note);
  attribute.doc = std::move(doc);
  return attribute;
}

// The keywords of an enum's values, the first being the default.
template <class Enum, std::size_t N>
std::vector<std::string> keywords(const Enum (&values)[N]) {
  std::vector<std::string> words;
  for (const Enum value : values) words.push_back(keyword(value));
  return words;
}

inline AttributeSchema choice(std::string name, std::vector<std::string> choices, std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = K::Choice;
  attribute.default_value = choices.front();
  attribute.choices = std::move(choices);
  attribute.doc = std::move(doc);
  return attribute;
}

inline AttributeSchema nameAttribute() {
  return required("name", K::Name, "unique name across all elements");
}

// Ranges. Lower bounds: 0 where a zero coefficient switches a term off
// (stiffness, damping, unbalance, friction), exclusive 0 where the model
// divides by the value or a body would be massless. Upper bounds only where
// the physics or a solver sets one.
using B = ValueRange::Bound;
inline const ValueRange kAnySign{};
inline const ValueRange kNonNegative{B::Inclusive, 0, B::None, 0};
inline const ValueRange kPositive{B::Exclusive, 0, B::None, 0};
// A relative accuracy of 1 or more means no error control (Simbody's
// integrators abort on it).
inline const ValueRange kRelativeAccuracy{B::Exclusive, 0, B::Exclusive, 1};
// Hertz: 1.5 for a point contact, about 1.1 for a line contact; empirical
// fits of rolling-element and polymer contacts stay below 3. Below 1 the
// contact stiffness dN/dd is infinite at first touch.
inline const ValueRange kContactExponent{B::Inclusive, 1, B::Inclusive, 3};
// Dry friction of auxiliary-bearing material pairs is 0.05..0.6; clean metals
// in vacuum reach about 1.5. Above 2 it is a misplaced decimal point.
inline const ValueRange kFrictionCoefficient{B::Inclusive, 0, B::Inclusive, 2};
// Rolling-bearing friction coefficients are 0.001..0.01; 1 would be a
// sliding contact, not a rolling element bearing.
inline const ValueRange kRollingDragCoefficient{B::Inclusive, 0, B::Inclusive, 1};
// An isotropic material is stable for -1 < nu < 0.5 (positive shear and bulk
// moduli); 0.5 is incompressible, for which G = E / 3 and the bulk modulus
// is infinite.
inline const ValueRange kPoissonRatio{B::Exclusive, -1, B::Exclusive, 0.5};
inline const ValueRange kElementCount{B::Inclusive, 1, B::Inclusive, kMaxRotorElements};

inline AttributeSchema ranged(AttributeSchema attribute, const ValueRange& range,
                       std::string phrase = "") {
  attribute.range = range;
  attribute.phrase = std::move(phrase);
  return attribute;
}

// Bindings of attributes to the description members they fill.

/// A number in the shortest form that reads back to it.
inline std::string formatQuantityValue(double value) {
  return formatQuantity(value, QuantityKind::Dimensionless);
}

template <class Description>
AttributeSchema bound(AttributeSchema attribute, double Description::*member) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member] { return formatQuantityValue(Description{}.*member); };
  attribute.binding.set_number = [member](void* d, double value) {
    static_cast<Description*>(d)->*member = value;
  };
  attribute.binding.get_number = [member](const void* d) {
    return static_cast<const Description*>(d)->*member;
  };
  return attribute;
}

template <class Description>
AttributeSchema bound(AttributeSchema attribute, std::string Description::*member) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member] { return Description{}.*member; };
  attribute.binding.set_word = [member](void* d, const std::string& word) {
    static_cast<Description*>(d)->*member = word;
  };
  attribute.binding.get_word = [member](const void* d) {
    return static_cast<const Description*>(d)->*member;
  };
  return attribute;
}

/// A choice attribute bound to an enum member; its words are the keywords
/// of the values, the first the default.
template <class Description, class Enum, std::size_t N>
AttributeSchema bound(AttributeSchema attribute, Enum Description::*member, const Enum (&values)[N]) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member] { return std::string(keyword(Description{}.*member)); };
  const Enum* first = values;
  attribute.binding.set_word = [member, first](void* d, const std::string& word) {
    for (std::size_t i = 0; i < N; ++i)
      if (word == keyword(first[i])) {
        static_cast<Description*>(d)->*member = first[i];
        return;
      }
    throw std::logic_error("schema choice '" + word + "' has no value in ModelDescription.h");
  };
  attribute.binding.get_word = [member](const void* d) {
    return std::string(keyword(static_cast<const Description*>(d)->*member));
  };
  return attribute;
}

/// A choice of two words bound to a bool member (true: the first word).
template <class Description>
AttributeSchema bound(AttributeSchema attribute, bool Description::*member) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member, attribute_choices = attribute.choices] {
    return Description{}.*member ? attribute_choices.at(0) : attribute_choices.at(1);
  };
  const std::string yes = attribute.choices.at(0), no = attribute.choices.at(1);
  attribute.binding.set_word = [member, yes](void* d, const std::string& word) {
    static_cast<Description*>(d)->*member = word == yes;
  };
  attribute.binding.get_word = [member, yes, no](const void* d) {
    return static_cast<const Description*>(d)->*member ? yes : no;
  };
  return attribute;
}

/// A numeric attribute bound to one entry of an array member.
template <class Description, std::size_t N>
AttributeSchema bound(AttributeSchema attribute, double (Description::*member)[N], std::size_t index) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member, index] {
    return formatQuantityValue((Description{}.*member)[index]);
  };
  attribute.binding.set_number = [member, index](void* d, double value) {
    (static_cast<Description*>(d)->*member)[index] = value;
  };
  attribute.binding.get_number = [member, index](const void* d) {
    return (static_cast<const Description*>(d)->*member)[index];
  };
  return attribute;
}

/// A whole-number attribute bound to an int member (a ball count).
template <class Description>
AttributeSchema bound(AttributeSchema attribute, int Description::*member) {
  attribute.binding.owner = typeid(Description);
  attribute.binding.struct_default = [member] {
    return formatQuantityValue(static_cast<double>(Description{}.*member));
  };
  attribute.binding.set_number = [member](void* d, double value) {
    static_cast<Description*>(d)->*member = static_cast<int>(value);
  };
  attribute.binding.get_number = [member](const void* d) {
    return static_cast<double>(static_cast<const Description*>(d)->*member);
  };
  return attribute;
}

/// A derived attribute the reader converts by hand (its default depends on
/// other values), bound so that the comparison and the declared-range
/// checks still read its member.
template <class Description, class Member>
AttributeSchema boundByHand(AttributeSchema attribute, Member Description::*member) {
  attribute = bound(std::move(attribute), member);
  attribute.binding.converted_by_hand = true;
  return attribute;
}

/// A reference bound to the std::string member it fills: the name of an
/// element with one of `tags`, called `noun` in messages. An attachable
/// element's station (body) reference becomes its attachment (attachable()).
template <class Description>
AttributeSchema boundReference(AttributeSchema attribute, std::string Description::*member,
                               std::vector<std::string> tags, std::string noun) {
  attribute = bound(std::move(attribute), member);
  attribute.binding.reference = {ReferenceForm::Plain, std::move(tags), std::move(noun)};
  return attribute;
}

/// A housing= reference bound to its member: a <housing>, only in a model
/// with a flexible rotor (whose positions say where the housing is acted on).
template <class Description>
AttributeSchema boundHousing(AttributeSchema attribute, std::string Description::*member) {
  attribute = boundReference(std::move(attribute), member, {"housing"}, "housing");
  attribute.binding.reference.form = ReferenceForm::Housing;
  return attribute;
}

template <class Description>
AttributeSchema nameOf() {
  return bound(nameAttribute(), &Description::name);
}

// Where an element acts on the rotor: a lumped <station> (the paper's form),
// or an axial position on a flexible <rotor>, where the reader puts a mesh
// node. Exactly one of the two forms; the reader checks it.
inline std::vector<AttributeSchema> attachment(const std::string& station_attribute,
                                        const std::string& station_doc) {
  return {derived(station_attribute, K::Reference, "absent: rotor and position instead",
                  station_doc),
          derived("rotor", K::Reference, "absent: " + station_attribute + " instead",
                  "flexible rotor acted on, at position"),
          ranged(derived("position", K::Length, "required with rotor",
                         "axial position on the rotor, from its z = 0 end"),
                 kNonNegative, "an axial position")};
}

/// The element with its reference `attribute` (station= or body=) replaced
/// by the attachment's forms, in its place.
inline ElementSchema attachable(ElementSchema element, const std::string& attribute) {
  auto& attributes = element.attributes;
  const auto at = std::find_if(attributes.begin(), attributes.end(),
                               [&](const AttributeSchema& a) { return a.name == attribute; });
  const std::string doc = at->doc;
  // The station reference's member and what it may name: the attachment
  // fills that member with the station named or the mesh node placed.
  AttributeBinding binding = at->binding;
  if (binding.isReference()) binding.reference.form = ReferenceForm::Attachment;
  const auto next = attributes.erase(at);
  std::vector<AttributeSchema> forms = attachment(attribute, doc);
  forms.front().binding = std::move(binding);
  attributes.insert(next, forms.begin(), forms.end());
  element.attachment_attribute = attribute;
  return element;
}

/// An element kind that is its declaration and nothing else, kept in `list`
/// of the model: the reader, the writer, the comparison and the
/// declared-range checks treat it generically.
template <class Description>
ElementSchema storedIn(ElementSchema element, std::vector<Description> ModelDescription::*list) {
  static_assert(kHasSourceLine<Description>, "a stored description remembers its source_line");
  ElementStorage& storage = element.storage;
  storage.description = typeid(Description);
  storage.list = element.name + "s";
  storage.append = [list](ModelDescription& model) -> void* { return &(model.*list).emplace_back(); };
  storage.count = [list](const ModelDescription& model) { return (model.*list).size(); };
  storage.item = [list](const ModelDescription& model, std::size_t index) -> const void* {
    return &(model.*list).at(index);
  };
  storage.set_source_line = [](void* description, int line) {
    static_cast<Description*>(description)->source_line = line;
  };
  storage.name = [](const void* description) {
    return descriptionName(*static_cast<const Description*>(description));
  };
  storage.member_count = detail::aggregateFieldCount<Description>();
  return element;
}

/// A stored kind's member that the reader derives instead of reading it
/// (see DerivedMember).
template <class Description>
void deriveMember(ElementSchema& element, std::string name, double Description::*member) {
  element.storage.derived.push_back(
      {std::move(name),
       [member](const void* description) { return static_cast<const Description*>(description)->*member; },
       nullptr});
}
template <class Description>
void deriveMember(ElementSchema& element, std::string name, std::string Description::*member) {
  element.storage.derived.push_back(
      {std::move(name), nullptr,
       [member](const void* description) { return static_cast<const Description*>(description)->*member; }});
}

/// A body others refer to, read before them.
inline ElementSchema body(ElementSchema element) {
  element.body = true;
  return element;
}

inline ElementSchema lumpedRotorPart(ElementSchema element) {
  element.lumped_rotor_part = true;
  return element;
}

/// A force element, which a <failure> may switch off.
inline ElementSchema failing(ElementSchema element) {
  element.can_fail = true;
  return element;
}

// The body that carries a stator, a race support or a fixed ring.
template <class Description>
AttributeSchema housingAttribute(const std::string& what, std::string Description::*member) {
  return boundHousing(derived("housing", K::Reference, "absent: the ground",
                              "<housing> that carries " + what + " (flexible rotors)"),
                      member);
}

/// The storage of a kind kept in ModelDescription::registered_elements (a
/// kind declared beside its element): as storedIn, through the registry.
template <class Description>
ElementSchema registeredIn(ElementSchema element) {
  static_assert(kHasSourceLine<Description>, "a stored description remembers its source_line");
  ElementStorage& storage = element.storage;
  storage.description = typeid(Description);
  storage.list = element.name + "s";
  storage.append = [](ModelDescription& model) -> void* {
    return &model.registered_elements.of<Description>().emplace_back();
  };
  storage.count = [](const ModelDescription& model) {
    return model.registered_elements.of<Description>().size();
  };
  storage.item = [](const ModelDescription& model, std::size_t index) -> const void* {
    return &model.registered_elements.of<Description>().at(index);
  };
  storage.set_source_line = [](void* description, int line) {
    static_cast<Description*>(description)->source_line = line;
  };
  storage.name = [](const void* description) {
    return descriptionName(*static_cast<const Description*>(description));
  };
  storage.member_count = detail::aggregateFieldCount<Description>();
  storage.registered = true;
  return element;
}

}  // namespace declare
}  // namespace rotordrop
