#pragma once
// The one table of the model file format: every element, every attribute, its
// kind, whether it is required and its default. The reader accepts exactly
// what is listed here, and a test checks docs/model-format.md against it, so
// the parser and the documentation cannot drift apart.

#include <string>
#include <vector>

#include "rotordrop/model/Quantity.h"

namespace rotordrop {

/// The model format version this reader understands (<rotordrop format="1">).
constexpr int kModelFormatVersion = 1;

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
  std::string doc;
};

struct ElementSchema {
  std::string name;
  /// Whether the element carries a unique "name" attribute others refer to.
  bool named = false;
  /// Whether at most one may appear (gravity, simulation); singletons are
  /// addressed by their element name in <set path="simulation.end_time">.
  bool singleton = false;
  std::vector<AttributeSchema> attributes;
  std::string doc;

  const AttributeSchema* attribute(const std::string& attribute_name) const;
};

/// All elements of the format; the root <rotordrop> first.
const std::vector<ElementSchema>& modelSchema();
/// The schema of an element, or nullptr if the format has no such element.
const ElementSchema* findElementSchema(const std::string& element_name);

}  // namespace rotordrop
