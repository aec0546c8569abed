// docs/model-format.md documents exactly the schema the reader uses: its
// attribute tables are the ones generated from the schema, it documents
// nothing the schema lacks, and its example models read without error.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rotordrop/model/ModelFormatTables.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

std::string readDocs() {
  std::ifstream stream(std::string(ROTORDROP_SOURCE_DIR) + "/docs/model-format.md");
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) result.push_back(line);
  return result;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

/// The cells of a markdown table row; "\|" is a literal bar inside a cell.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> result;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      result.push_back(trim(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return result;
}

/// Element name -> its table rows (attribute name -> cells), from the
/// "### `<element>`" sections.
std::map<std::string, std::map<std::string, std::vector<std::string>>> documentedElements(
    const std::string& docs) {
  std::map<std::string, std::map<std::string, std::vector<std::string>>> elements;
  std::string current;
  for (const auto& line : lines(docs)) {
    if (line.rfind("#", 0) == 0) {
      current.clear();
      const std::string prefix = "### `<";
      if (line.rfind(prefix, 0) == 0) {
        current = line.substr(prefix.size(), line.find(">`") - prefix.size());
        elements[current];
      }
      continue;
    }
    if (current.empty() || line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> row = cells(line);
    const std::string attribute = row.at(0).substr(1, row.at(0).find('`', 1) - 1);
    EXPECT_EQ(elements[current].count(attribute), 0u) << "documented twice: " << current << "." << attribute;
    elements[current][attribute] = row;
  }
  return elements;
}

/// Element name -> the text of its section's attribute table: the header
/// row and the '|' lines after it, each with its '\n'.
std::map<std::string, std::string> documentedTables(const std::string& docs) {
  std::map<std::string, std::string> tables;
  std::string current;
  bool in_table = false;
  for (const auto& line : lines(docs)) {
    if (line.rfind("#", 0) == 0) {
      current.clear();
      in_table = false;
      const std::string prefix = "### `<";
      if (line.rfind(prefix, 0) == 0) current = line.substr(prefix.size(), line.find(">`") - prefix.size());
      continue;
    }
    if (current.empty()) continue;
    if (line == "| Attribute | Kind | SI unit | Default | Range | Meaning |" && !tables.count(current))
      in_table = true;
    else if (line.rfind("|", 0) != 0)
      in_table = false;
    if (in_table) tables[current] += line + "\n";
  }
  return tables;
}

// The tables are generated from the schema (ModelFormatTables.h); a table
// edited by hand, or a schema changed without regenerating, fails here, and
// the regenerated document is written to the build folder.
TEST(ModelFormatDocs, EveryElementsTableIsTheGeneratedOne) {
  const std::string docs = readDocs();
  const auto tables = documentedTables(docs);
  for (const auto& element : modelSchema()) {
    const auto table = tables.find(element.name);
    if (table == tables.end()) {
      ADD_FAILURE() << "no section ### `<" << element.name << ">` with an attribute table";
      continue;
    }
    const std::vector<std::string> documented = lines(table->second);
    const std::vector<std::string> generated = lines(attributeTableMarkdown(element));
    std::string differences;
    for (std::size_t i = 0; i < std::max(documented.size(), generated.size()); ++i) {
      const std::string doc_line = i < documented.size() ? documented[i] : "(none)";
      const std::string generated_line = i < generated.size() ? generated[i] : "(none)";
      if (doc_line != generated_line)
        differences += "\n  documented: " + doc_line + "\n  generated:  " + generated_line;
    }
    EXPECT_TRUE(differences.empty()) << "the table of <" << element.name << ">:" << differences;
  }
  const std::string regenerated = withGeneratedAttributeTables(docs, modelSchema());
  if (regenerated != docs) {
    const std::string fresh = std::string(ROTORDROP_BINARY_DIR) + "/model-format.md";
    std::ofstream(fresh, std::ios::binary) << regenerated;
    const std::string shipped = std::string(ROTORDROP_SOURCE_DIR) + "/docs/model-format.md";
    FAIL() << '"' << shipped << "\" differs from its regenerated tables; after changing the schema "
           << "table run\n  cp \"" << fresh << "\" \"" << shipped << '"';
  }
}

TEST(ModelFormatDocs, NothingIsDocumentedThatTheSchemaLacks) {
  for (const auto& [element_name, rows] : documentedElements(readDocs())) {
    const ElementSchema* schema = findElementSchema(element_name);
    ASSERT_NE(schema, nullptr) << "documented element <" << element_name << "> is not in the schema";
    for (const auto& [attribute_name, row] : rows)
      EXPECT_NE(schema->attribute(attribute_name), nullptr)
          << "documented attribute " << element_name << "." << attribute_name
          << " is not in the schema";
  }
}

TEST(ModelFormatDocs, EveryUnitSuffixIsListed) {
  const std::string docs = readDocs();
  for (const auto& dimension : allQuantityDimensions())
    for (const auto& unit : dimension.units)
      EXPECT_NE(docs.find("`" + unit.suffix + "`"), std::string::npos) << unit.suffix;
}

TEST(ModelFormatDocs, TheReadersLimitsAreStated) {
  const std::string docs = readDocs();
  // Typed here as the docs state them; the constants must agree.
  EXPECT_EQ(kMaxModelFileBytes, 4u * 1024 * 1024);
  EXPECT_NE(docs.find("4 MiB (4194304 bytes"), std::string::npos);
  EXPECT_EQ(kMaxOutputSamples, 5e7);
  EXPECT_NE(docs.find("5e7 samples"), std::string::npos);
  EXPECT_EQ(kMaxOutputBytes, 2.0 * 1024 * 1024 * 1024);
  EXPECT_NE(docs.find("2 GiB"), std::string::npos);
}

TEST(ModelFormatDocs, TheExampleModelReads) {
  const std::string docs = readDocs();
  const std::string fence = "```xml\n<?xml";
  const auto start = docs.find(fence);
  ASSERT_NE(start, std::string::npos) << "no complete example model in the docs";
  const auto xml_begin = start + std::string("```xml\n").size();
  const auto xml_end = docs.find("```", xml_begin);
  const ModelDescription model =
      readModelString(docs.substr(xml_begin, xml_end - xml_begin), "model-format.md example");
  EXPECT_EQ(model.stations.size(), 2u);
  EXPECT_EQ(model.ring_contacts.size(), 1u);
  EXPECT_NEAR(model.race_supports.at(0).drag_radius_m, 0.0402, 1e-15);
  EXPECT_EQ(model.perturbations.size(), 1u);
}

TEST(ModelFormatDocs, TheFlexibleRotorExampleReads) {
  const std::string docs = readDocs();
  const std::string fence = "```xml\n<!-- flexible rotor example -->\n";
  const auto start = docs.find(fence);
  ASSERT_NE(start, std::string::npos) << "no flexible rotor example in the docs";
  const auto xml_begin = start + std::string("```xml\n").size();
  const auto xml_end = docs.find("```", xml_begin);
  const ModelDescription model =
      readModelString(docs.substr(xml_begin, xml_end - xml_begin), "model-format.md flexible example");
  ASSERT_TRUE(model.hasFlexibleRotor());
  EXPECT_EQ(model.rotors.at(0).sections.size(), 3u);
  EXPECT_DOUBLE_EQ(model.rotors.at(0).length_m(), 0.9);
  // Section ends, disks and attachments, and no element longer than 50 mm:
  // 6 nodes up to 0.2 m, 10 more to 0.7 m, 5 more to 0.9 m.
  ASSERT_EQ(model.stations.size(), 21u);
  EXPECT_EQ(model.stations.front().name, "rotor_n00");
  EXPECT_EQ(model.stations.back().name, "rotor_n20");
  EXPECT_EQ(model.magnetic_bearings.at(0).station, "rotor_n03");   // 0.1 m
  EXPECT_EQ(model.ring_contacts.at(1).station, "rotor_n19");       // 0.88 m
  EXPECT_DOUBLE_EQ(model.races.at(1).position_m, 0.88);
  // The collar from its geometry: 7810 pi (0.1^2 - 0.06^2) / 4 * 0.02.
  EXPECT_NEAR(model.rotors.at(0).disks.at(1).mass_kg, 0.78514, 1e-5);
}

}  // namespace
}  // namespace rotordrop
