#pragma once
// The attribute tables of docs/model-format.md, generated from the schema
// table (ModelSchema.h) as the XSD is: one attribute list, so the reader, the
// XSD and the documentation cannot drift apart. tests/model/DocsTest.cpp
// holds the shipped document equal to its regenerated form.

#include <string>
#include <vector>

#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {

/// The Kind column of an attribute: the dimension's phrase without its
/// article for numbers ("length", "plain number"), "name", "list of names",
/// "name of an element", ... for text kinds, and the words of a choice
/// ("`linear` \| `hertz`", bars escaped for a markdown cell).
std::string attributeKindText(const AttributeSchema& attribute);

/// One element's attribute table as markdown: the header row
/// "| Attribute | Kind | SI unit | Default | Range | Meaning |", the
/// separator and one row per attribute in the schema's order, each line
/// ending in '\n'. SI unit: the kind's SI unit ("N/m^n" for a contact
/// stiffness, "—" without one); Default: "required", the default in
/// backquotes, or the default_note; Range: ValueRange::text() for numbers,
/// "—" otherwise; Meaning: the attribute's doc. A '|' in any cell is written
/// "\|".
std::string attributeTableMarkdown(const ElementSchema& element);

/// The markdown document `docs` with the attribute table of every
/// "### `<element>`" section replaced by attributeTableMarkdown of that
/// element of `schema`; all other text is kept byte for byte. A table is the
/// run of '|' lines starting at the first header row of the section. A
/// section of an element that has no table gets one after its first
/// paragraph; an element of `schema` without a section gets a new one (its
/// heading, its doc as a sentence and its table) after the section of the
/// element before it in `schema` (before the first section if there is
/// none). Sections naming no element of `schema` are left as they are.
std::string withGeneratedAttributeTables(const std::string& docs,
                                         const std::vector<ElementSchema>& schema);

}  // namespace rotordrop
