// The generator of docs/model-format.md's attribute tables, on hand-made
// schemas whose markdown is written out here by hand (the real document is
// checked against the real schema in DocsTest.cpp).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rotordrop/model/ModelFormatTables.h"

namespace rotordrop {
namespace {

using B = ValueRange::Bound;

AttributeSchema attribute(std::string name, QuantityKind kind, std::string doc) {
  AttributeSchema a;
  a.name = std::move(name);
  a.kind = kind;
  a.doc = std::move(doc);
  return a;
}

// One of each kind of row: required, optional with a default, derived
// default, a choice, text kinds, a unit-less contact stiffness, a bounded
// plain number, and bars in a doc and a note.
ElementSchema seal() {
  AttributeSchema name = attribute("name", QuantityKind::Name, "unique name");
  name.required = true;
  AttributeSchema station = attribute("station", QuantityKind::Reference, "sealed station");
  station.required = true;
  AttributeSchema clearance = attribute("clearance", QuantityKind::Length, "radial gap c");
  clearance.required = true;
  clearance.range = {B::Exclusive, 0, B::None, 0};
  AttributeSchema damping = attribute("damping", QuantityKind::Damping, "Cs");
  damping.default_value = "0";
  damping.range = {B::Inclusive, 0, B::None, 0};
  AttributeSchema length = attribute("length", QuantityKind::Length, "axial length L");
  length.default_note = "twice the clearance";
  length.range = {B::Exclusive, 0, B::None, 0};
  AttributeSchema law = attribute("law", QuantityKind::Choice, "flow law");
  law.choices = {"laminar", "turbulent"};
  law.default_value = "laminar";
  AttributeSchema swirl = attribute("swirl", QuantityKind::Dimensionless,
                                    "inlet swirl ratio of |v| to the surface speed");
  swirl.default_value = "0.5";
  swirl.range = {B::Inclusive, 0, B::Inclusive, 1};
  AttributeSchema contact = attribute("stiffness", QuantityKind::ContactStiffness, "Kc");
  contact.default_note = "|F| / d^n at rest";
  contact.range = {B::Exclusive, 0, B::None, 0};
  AttributeSchema inertia = attribute("inertia", QuantityKind::PolarInertia, "diametral inertia");
  inertia.default_value = "0";
  AttributeSchema stations = attribute("neighbours", QuantityKind::NameList, "stations nearby");
  stations.default_note = "absent";
  AttributeSchema note = attribute("note", QuantityKind::Text, "free text");
  note.default_note = "empty";
  return ElementSchema("seal", true, false,
                       {name, station, clearance, damping, length, law, swirl, contact, inertia,
                        stations, note},
                       "annular seal: a spring-damper to the housing");
}

const std::string kSealTable =
    "| Attribute | Kind | SI unit | Default | Range | Meaning |\n"
    "|---|---|---|---|---|---|\n"
    "| `name` | name | — | required | — | unique name |\n"
    "| `station` | name of an element | — | required | — | sealed station |\n"
    "| `clearance` | length | m | required | > 0 | radial gap c |\n"
    "| `damping` | damping coefficient | N*s/m | `0` | >= 0 | Cs |\n"
    "| `length` | length | m | twice the clearance | > 0 | axial length L |\n"
    "| `law` | `laminar` \\| `turbulent` | — | `laminar` | — | flow law |\n"
    "| `swirl` | plain number | — | `0.5` | in [0, 1] | inlet swirl ratio of \\|v\\| to the surface speed |\n"
    "| `stiffness` | contact stiffness in N/m^n | N/m^n | \\|F\\| / d^n at rest | > 0 | Kc |\n"
    "| `inertia` | moment of inertia | kg*m^2 | `0` | any | diametral inertia |\n"
    "| `neighbours` | list of names | — | absent | — | stations nearby |\n"
    "| `note` | text | — | empty | — | free text |\n";

TEST(ModelFormatTables, RendersEveryKindOfRowAsTheDocumentWritesIt) {
  EXPECT_EQ(attributeTableMarkdown(seal()), kSealTable);
}

TEST(ModelFormatTables, AnElementTagInADocIsSetAsCodeSoThatMarkdownKeepsIt) {
  AttributeSchema housing = attribute("housing", QuantityKind::Reference,
                                      "<housing> that carries the stator, not `<race>` a < b");
  housing.default_note = "absent: the ground, or a <mount>";
  const std::string table =
      attributeTableMarkdown(ElementSchema("seal", true, false, {housing}, "seal"));
  EXPECT_NE(table.find("| absent: the ground, or a `<mount>` | — | `<housing>` that carries the "
                       "stator, not `<race>` a < b |"),
            std::string::npos)
      << table;
}

TEST(ModelFormatTables, AChoiceListsItsWordsInOrder) {
  AttributeSchema mode = attribute("mode", QuantityKind::Choice, "");
  mode.choices = {"a", "b|c", "d"};
  EXPECT_EQ(attributeKindText(mode), "`a` \\| `b\\|c` \\| `d`");
}

TEST(ModelFormatTables, AnElementWithoutAttributesHasOnlyTheHeader) {
  EXPECT_EQ(attributeTableMarkdown(ElementSchema("empty", false, false, {}, "nothing")),
            "| Attribute | Kind | SI unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n");
}

ElementSchema gasket() {
  AttributeSchema thickness = attribute("thickness", QuantityKind::Length, "thickness");
  thickness.required = true;
  thickness.range = {B::Exclusive, 0, B::None, 0};
  return ElementSchema("gasket", false, false, {thickness}, "flat gasket");
}

const std::string kGasketTable =
    "| Attribute | Kind | SI unit | Default | Range | Meaning |\n"
    "|---|---|---|---|---|---|\n"
    "| `thickness` | length | m | required | > 0 | thickness |\n";

TEST(ModelFormatTables, ReplacesEachSectionsTableAndKeepsTheProse) {
  const std::string docs =
      "# Format\n\nIntro | with a bar.\n\n"
      "### `<seal>`\n\nAn annular seal.\n\n"
      "| Attribute | Kind | SI unit | Default | Range | Meaning |\n"
      "|---|---|---|---|---|---|\n"
      "| `name` | name | — | required | — | hand-written, out of date |\n"
      "\nAfter the table, kept.\n\n"
      "| a | b |\n|---|---|\n| other table | kept |\n\n"
      "```xml\n### `<gasket>` inside a fence is not a heading\n```\n\n"
      "### `<gasket>`\n\nA gasket.\n\n"
      "| Attribute | Kind | SI unit | Default | Range | Meaning |\n"
      "|---|---|---|---|---|---|\n"
      "## Next chapter\n\nText.\n";
  const std::string expected =
      "# Format\n\nIntro | with a bar.\n\n"
      "### `<seal>`\n\nAn annular seal.\n\n" + kSealTable +
      "\nAfter the table, kept.\n\n"
      "| a | b |\n|---|---|\n| other table | kept |\n\n"
      "```xml\n### `<gasket>` inside a fence is not a heading\n```\n\n"
      "### `<gasket>`\n\nA gasket.\n\n" + kGasketTable +
      "## Next chapter\n\nText.\n";
  EXPECT_EQ(withGeneratedAttributeTables(docs, {seal(), gasket()}), expected);
  // The generated document is its own regeneration.
  EXPECT_EQ(withGeneratedAttributeTables(expected, {seal(), gasket()}), expected);
}

TEST(ModelFormatTables, ASectionWithoutATableGetsOneAfterItsFirstParagraph) {
  const std::string docs =
      "### `<gasket>`\n\nA gasket,\nin two lines.\n\nMore prose.\n";
  EXPECT_EQ(withGeneratedAttributeTables(docs, {gasket()}),
            "### `<gasket>`\n\nA gasket,\nin two lines.\n\n" + kGasketTable + "\nMore prose.\n");
  // A heading straight after the paragraph stays apart from the table.
  EXPECT_EQ(withGeneratedAttributeTables("### `<gasket>`\n\nA gasket.\n## Next\n", {gasket()}),
            "### `<gasket>`\n\nA gasket.\n\n" + kGasketTable + "\n## Next\n");
}

TEST(ModelFormatTables, AnElementWithoutASectionGetsOneAfterItsPredecessor) {
  ElementSchema ring("ring", false, false, {}, "a ring");
  const std::string docs =
      "# Format\n\n### `<ring>`\n\nA ring.\n\n### `<unknown>`\n\nNot in the schema, kept.\n\n"
      "## Limits\n\nNone.\n";
  // The schema order: ring, gasket (after ring), seal (after gasket, so
  // after ring too, in that order); <unknown> is left alone.
  EXPECT_EQ(withGeneratedAttributeTables(docs, {ring, gasket(), seal()}),
            "# Format\n\n### `<ring>`\n\nA ring.\n\n"
            "| Attribute | Kind | SI unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n"
            "\n### `<gasket>`\n\nFlat gasket.\n\n" + kGasketTable +
            "\n### `<seal>`\n\nAnnular seal: a spring-damper to the housing.\n\n" + kSealTable +
            "\n### `<unknown>`\n\nNot in the schema, kept.\n\n## Limits\n\nNone.\n");
  // Without a predecessor: before the first section.
  EXPECT_EQ(withGeneratedAttributeTables("Intro.\n\n### `<ring>`\n\nA ring.\n", {gasket(), ring}),
            "Intro.\n\n### `<gasket>`\n\nFlat gasket.\n\n" + kGasketTable +
            "\n### `<ring>`\n\nA ring.\n\n"
            "| Attribute | Kind | SI unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n");
}

TEST(ModelFormatTables, ADocumentWithoutSectionsGetsThemAtItsEnd) {
  ElementSchema ring("ring", false, false, {}, "a ring");
  EXPECT_EQ(withGeneratedAttributeTables("# Format\n", {ring, gasket()}),
            "# Format\n\n### `<ring>`\n\nA ring.\n\n"
            "| Attribute | Kind | SI unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n"
            "\n### `<gasket>`\n\nFlat gasket.\n\n" + kGasketTable + "\n");
}

TEST(ModelFormatTables, KeepsAMissingFinalNewline) {
  EXPECT_EQ(withGeneratedAttributeTables("Text without sections", {}), "Text without sections");
  EXPECT_EQ(withGeneratedAttributeTables("", {}), "");
}

}  // namespace
}  // namespace rotordrop
