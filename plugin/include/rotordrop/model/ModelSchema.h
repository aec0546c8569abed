#pragma once
// The one table of the model file format: every element, every attribute, its
// kind, whether it is required, its default and its valid range. The reader
// accepts exactly what is listed here; docs/model-format.md's attribute
// tables (ModelFormatTables.h) and the XML Schema models/rotordrop-model.xsd
// are generated from it, and the model writer, the model comparison and the
// declared-range checks of descriptions built in code (DeclaredRanges.h) work
// from its bindings, so none of them can drift apart.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include "rotordrop/model/Quantity.h"

namespace rotordrop {

struct ModelDescription;

/// The model format version this reader understands (<rotordrop format="1">).
constexpr int kModelFormatVersion = 1;

/// Largest model or include file the reader reads, and largest model text
/// readModelString takes. The paper rig is 4.6 kB; 4 MiB leaves room for
/// generated models with thousands of stations and still bounds the memory a
/// wrong path (a device, a log file) can make the reader use.
constexpr std::uintmax_t kMaxModelFileBytes = 4u * 1024u * 1024u;

/// Limits on what a run will store, checked by the reader before any run so
/// that a typo in end_time or output_interval is a model error instead of a
/// std::bad_alloc (or swapping) after the run has started. The paper's run
/// stores 3001 samples of about 0.5 kB; 5e7 samples is a 1 ns grid over
/// 50 ms, and 2 GiB a quarter of a small workstation.
constexpr double kMaxOutputSamples = 5e7;
constexpr double kMaxOutputBytes = 2.0 * 1024 * 1024 * 1024;

/// Most beam elements the mesh of a flexible rotor may have. A machine rotor
/// needs 20 to 200; the bound keeps a typo (max_element_length="1 um" on a
/// metre of shaft, elements="1e9") a model error instead of an allocation of
/// gigabytes while the mesh is built.
constexpr int kMaxRotorElements = 10000;

/// Estimated bytes of one output sample in memory: the time, x, y and spin
/// per station and race, four doubles per contact, one per output channel
/// (modelOutputChannelCount, trajectory/ModelOutputChannels.h), the four
/// std::vector headers of a sample and one heap block (with its allocator
/// header) per non-empty vector; within a few per cent of what glibc
/// allocates for a TrajectorySample (tests/model/ValueLimitsTest.cpp
/// measures it).
double outputSampleBytes(std::size_t station_count, std::size_t race_count,
                         std::size_t contact_count, std::size_t channel_count);

/// The interval of valid values of a numeric attribute, in SI units after
/// unit conversion. Unbounded sides have kind None.
struct ValueRange {
  enum class Bound { None, Inclusive, Exclusive };
  Bound lower_kind = Bound::None;
  double lower = 0;
  Bound upper_kind = Bound::None;
  double upper = 0;

  bool contains(double value_si) const;
  /// "> 0", ">= 0", "in (0, 1)", "in [1, 3]", or "any" for no bound; the text
  /// messages and docs/model-format.md use.
  std::string text() const;
  bool unbounded() const { return lower_kind == Bound::None && upper_kind == Bound::None; }
};

/// How the reader resolves a reference attribute bound to a std::string
/// member, and how the writer writes it back.
enum class ReferenceForm {
  None,       ///< not a reference: a number, a word or a name
  Plain,      ///< the name of an element with one of the tags (race=, outer_race=)
  Housing,    ///< a <housing>, which only a model with a flexible rotor may have
  Attachment, ///< station= (body=), or rotor= with position=: the named body,
              ///< or the flexible rotor's mesh node at the position
};

/// What a bound reference may name: the tags of the elements it accepts and
/// the noun messages call them by ("station or race").
struct ReferenceBinding {
  ReferenceForm form = ReferenceForm::None;
  std::vector<std::string> tags;
  std::string noun;
};

/// The member of a description struct (ModelDescription.h,
/// RotorDescription.h) that an attribute fills: the reader converts the
/// attribute's value into it and the writer writes it from there, so that an
/// attribute's name, kind, default, range and field are written once, in its
/// declaration. A bound reference also says what it may name, so that the
/// reader resolves and checks it from there. Unbound (owner void) are the
/// attributes the reader converts by hand: one of two alternative forms,
/// values derived from others, the references of a rotor's parts and of a
/// failure's trigger.
struct AttributeBinding {
  std::type_index owner = typeid(void);
  /// Numeric kinds: the member's value in SI.
  std::function<void(void* description, double value_si)> set_number;
  std::function<double(const void* description)> get_number;
  /// Names, text and choices: the word as written in the file.
  std::function<void(void* description, const std::string& word)> set_word;
  std::function<std::string(const void* description)> get_word;
  /// The member's value in a default-constructed description, as the
  /// attribute would be written (SI for numbers): the struct's own default,
  /// which code that builds descriptions without XML gets, and which a test
  /// holds equal to the declared default.
  std::function<std::string()> struct_default;
  /// The reader converts this attribute by hand and the writer writes it by
  /// hand (its default depends on other values, or whether it is given
  /// matters), but the member it fills is still this one: the comparison and
  /// the declared-range checks (DeclaredRanges.h) read it through the binding.
  bool converted_by_hand = false;
  /// For a reference (QuantityKind::Reference): its form and what it may name.
  ReferenceBinding reference;

  bool bound() const { return owner != std::type_index(typeid(void)); }
  /// Bound and converted and written from the binding.
  bool convertedFromBinding() const { return bound() && !converted_by_hand; }
  bool isReference() const { return reference.form != ReferenceForm::None; }
};

struct AttributeSchema {
  std::string name;
  QuantityKind kind;
  bool required = false;
  /// The default as it would be written in the file (e.g. "1e8"); empty when
  /// the attribute is required or its default is derived (see default_note).
  std::string default_value;
  /// For optional attributes whose default depends on other values, how it
  /// is derived; empty otherwise.
  std::string default_note;
  /// For QuantityKind::Choice: the accepted words, the first is the default.
  std::vector<std::string> choices;
  /// For numeric kinds: the values the reader accepts.
  ValueRange range;
  /// For numeric kinds, what the value is in a range message ("a radial
  /// clearance"); empty: the phrase of its dimension ("a length").
  std::string phrase;
  /// Accepted on the root for XML Schema instance markup (xmlns:xsi,
  /// xsi:noNamespaceSchemaLocation) and otherwise ignored by the reader; the
  /// XSD does not declare them because XML Schema provides them itself.
  bool xml_markup = false;
  std::string doc;
  AttributeBinding binding;
};

/// A member of a stored description that no attribute fills: the reader
/// derives it (a flexible rotor's node position, a race's axial plane). The
/// comparison compares it under its member's name; get_number is set for a
/// number, get_word for a word.
struct DerivedMember {
  std::string name;
  std::function<double(const void* description)> get_number;
  std::function<std::string(const void* description)> get_word;
};

/// Where a ModelDescription keeps the descriptions of an element kind that is
/// its declaration (every attribute bound, the members the reader derives
/// declared as such): the reader appends one per element and converts it
/// through the bindings, the writer writes each from them, and the
/// comparison and the declared-range checks walk them through this, so such
/// a kind needs no line of its own elsewhere in the model layer. Empty (not
/// declared) for the kinds read and written by hand, which
/// src/model/DescriptionLists.h lists instead.
struct ElementStorage {
  std::type_index description = typeid(void);
  /// The list's member name in ModelDescription ("mounts"), as the
  /// comparison's messages name it: the element's tag in the plural.
  std::string list;
  /// A default description appended to the kind's list; the element's.
  std::function<void*(ModelDescription& model)> append;
  std::function<std::size_t(const ModelDescription& model)> count;
  std::function<const void*(const ModelDescription& model, std::size_t index)> item;
  /// Where in the file the description was read (its source_line).
  std::function<void(void* description, int line)> set_source_line;
  /// The element's name for messages; empty for unnamed kinds.
  std::function<std::string(const void* description)> name;
  /// The description struct's member count (AggregateFieldCount.h), which
  /// the comparison holds its bound attributes, derived members and
  /// source_line to: a member added without a binding fails every
  /// comparison.
  std::size_t member_count = 0;
  std::vector<DerivedMember> derived;
  /// Whether the writer writes an item as an element of its own (a flexible
  /// rotor's nodes are written as the rotor they are derived from); throws
  /// std::invalid_argument for an item the format cannot express. Empty:
  /// every item.
  std::function<bool(const void* description)> written_alone;
  /// Kept in ModelDescription::registered_elements: a kind declared beside
  /// its element (RegisteredElements.h) rather than in ModelSchema.cpp.
  bool registered = false;

  bool declared() const { return static_cast<bool>(append); }
};

/// One output channel of an element kind: its quantity and unit
/// (OutputChannel.h), and what it is, for docs/model-format.md.
struct ChannelDeclaration {
  std::string quantity;
  std::string unit;
  std::string doc;
};

struct ElementSchema {
  ElementSchema() = default;
  ElementSchema(std::string name_, bool named_, bool singleton_,
                std::vector<AttributeSchema> attributes_, std::string doc_)
      : name(std::move(name_)),
        named(named_),
        singleton(singleton_),
        attributes(std::move(attributes_)),
        doc(std::move(doc_)) {}

  std::string name;
  /// Whether the element carries a unique "name" attribute others refer to.
  bool named = false;
  /// Whether at most one may appear (gravity, simulation); singletons are
  /// addressed by their element name in <set path="simulation.end_time">.
  bool singleton = false;
  std::vector<AttributeSchema> attributes;
  std::string doc;
  /// For an element that acts on the rotor and may do so either on a lumped
  /// body it names or at an axial position of a flexible rotor (rotor= with
  /// position=): the attribute that names the body ("station", "body");
  /// empty for other elements. The reader puts a mesh node at each position.
  std::string attachment_attribute;
  /// Whether the element produces force and so may be named by a <failure>.
  bool can_fail = false;
  /// Whether the element belongs to the paper's lumped rotor (<station>,
  /// <shaft>), which a model with a flexible <rotor> cannot have.
  bool lumped_rotor_part = false;
  /// Whether the element is a body others refer to (station, race,
  /// housing): the reader converts it first, before the rotor's parts and
  /// the elements that act on bodies.
  bool body = false;
  /// Where its descriptions are kept, when reading and writing it is
  /// generic.
  ElementStorage storage;
  /// The output channels each element of a kind declared beside its element
  /// reports (RegisteredElements.h), in the order its engines write them;
  /// empty for the built-in kinds, whose channels ModelOutputChannels.cpp
  /// lists.
  std::vector<ChannelDeclaration> channels;

  bool attachable() const { return !attachment_attribute.empty(); }
  const AttributeSchema* attribute(const std::string& attribute_name) const;
};

/// All elements of the format; the root <rotordrop> first.
const std::vector<ElementSchema>& modelSchema();
/// The schema of an element, or nullptr if the format has no such element.
const ElementSchema* findElementSchema(const std::string& element_name);

/// An attribute bound to a description member, with the element it belongs to.
struct BoundAttribute {
  const ElementSchema* element;
  const AttributeSchema* attribute;
};
/// Every attribute the schema binds to members of descriptions of type
/// `owner` (ModelDescription.h, RotorDescription.h), in table order; empty
/// for a type it does not describe. What the comparison and the
/// declared-range checks read a description through.
const std::vector<BoundAttribute>& boundAttributes(std::type_index owner);

/// The XML Schema (XSD 1.0) of the format, generated from modelSchema() and
/// the unit table; models/rotordrop-model.xsd is this text. It checks the
/// structure, names, choices and the written form of numbers and units, and
/// the ranges of unit-less numbers; the reader checks everything else
/// (ranges of values with units, references, includes, cross-checks).
std::string modelXsd();

}  // namespace rotordrop
