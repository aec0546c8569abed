#include "rotordrop/model/ModelFormatTables.h"

#include <cctype>
#include <initializer_list>
#include <map>
#include <stdexcept>

#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

const char* const kHeaderRow = "| Attribute | Kind | SI unit | Default | Range | Meaning |";
const char* const kSeparatorRow = "|---|---|---|---|---|---|";
const char* const kNoValue = "\u2014";  // an em dash: the cell does not apply

/// A '|' would end the markdown cell.
std::string cellText(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

/// Free text for a cell: '|' escaped, and an element tag written in the
/// schema's doc strings ("<housing> that carries the stator") set as code,
/// since a markdown renderer would take a bare <housing> for an HTML tag and
/// drop it.
std::string proseCell(const std::string& text) {
  std::string quoted;
  bool in_code = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '`') in_code = !in_code;
    if (!in_code && text[i] == '<') {
      std::size_t end = i + 1;
      while (end < text.size() && (std::islower(static_cast<unsigned char>(text[end])) || text[end] == '_'))
        ++end;
      if (end > i + 1 && end < text.size() && text[end] == '>') {
        quoted += "`" + text.substr(i, end + 1 - i) + "`";
        i = end;
        continue;
      }
    }
    quoted += text[i];
  }
  return cellText(quoted);
}

/// The kinds whose values are text have no phrase in Quantity.cpp (its
/// phrases are of the numeric dimensions, for messages): these are the
/// words the documentation has always used for them.
std::string textKindPhrase(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::Text: return "text";
    case QuantityKind::Name: return "name";
    case QuantityKind::NameList: return "list of names";
    case QuantityKind::NumberList: return "list of numbers";
    case QuantityKind::Reference: return "name of an element";
    case QuantityKind::FormatVersion: return "format version";
    default: break;
  }
  throw std::logic_error("attributeKindText: a kind without a phrase");
}

/// The message phrase of a numeric dimension ("a length") without its
/// article, the name the "Values and units" table gives the kind.
std::string dimensionPhrase(QuantityKind kind) {
  // Quantity.cpp's phrase "a polar moment of inertia" is right where a
  // message names a station's or race's inertia; the kind (kg*m^2) is also
  // that of the disks' and the housing's diametral inertias, so the column
  // names the dimension, not the axis.
  if (kind == QuantityKind::PolarInertia) return "moment of inertia";
  std::string phrase = quantityDimension(kind).phrase;
  for (const std::string article : {"a ", "an "})
    if (phrase.rfind(article, 0) == 0) return phrase.substr(article.size());
  return phrase;
}

std::string unitText(const AttributeSchema& attribute) {
  // A contact stiffness has no suffix, but it has a unit: N/m^n with the
  // contact's exponent n.
  if (attribute.kind == QuantityKind::ContactStiffness) return "N/m^n";
  if (!isNumericKind(attribute.kind)) return kNoValue;
  const std::string& si_unit = quantityDimension(attribute.kind).si_unit;
  return si_unit.empty() ? kNoValue : si_unit;
}

std::string defaultText(const AttributeSchema& attribute) {
  if (attribute.required) return "required";
  if (!attribute.default_value.empty()) return "`" + attribute.default_value + "`";
  return attribute.default_note;
}

std::string rangeText(const AttributeSchema& attribute) {
  return isNumericKind(attribute.kind) ? attribute.range.text() : kNoValue;
}

std::string attributeRow(const AttributeSchema& attribute) {
  return "| `" + cellText(attribute.name) + "` | " + attributeKindText(attribute) + " | " +
         cellText(unitText(attribute)) + " | " + proseCell(defaultText(attribute)) + " | " +
         cellText(rangeText(attribute)) + " | " + proseCell(attribute.doc) + " |\n";
}

// ---------------------------------------------------------------------------
// Finding the sections and their tables in a document.

struct Lines {
  std::vector<std::string> text;  // without their '\n'
  bool ends_with_newline = false;
};

Lines splitLines(const std::string& document) {
  Lines lines;
  std::size_t start = 0;
  while (start < document.size()) {
    const std::size_t end = document.find('\n', start);
    if (end == std::string::npos) {
      lines.text.push_back(document.substr(start));
      return lines;
    }
    lines.text.push_back(document.substr(start, end - start));
    start = end + 1;
  }
  lines.ends_with_newline = !document.empty();
  return lines;
}

std::vector<std::string> splitTable(const std::string& table) { return splitLines(table).text; }

bool isBlank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

struct Section {
  std::string element;         // from the heading "### `<element>`"
  std::size_t heading = 0;     // line index of the heading
  std::size_t end = 0;         // the next heading's line, or the line count
  bool has_table = false;
  std::size_t table_begin = 0;  // the header row
  std::size_t table_end = 0;    // one past its last '|' line
};

/// Every "### `<element>`" section, with its attribute table if it has one.
/// Lines inside ``` fences are never headings or tables.
std::vector<Section> findSections(const std::vector<std::string>& lines) {
  const std::string prefix = "### `<";
  std::vector<Section> sections;
  bool in_fence = false;
  Section* open = nullptr;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("```", 0) == 0) {
      in_fence = !in_fence;
      continue;
    }
    if (in_fence) continue;
    if (line.rfind("#", 0) == 0) {
      if (open) open->end = i;
      open = nullptr;
      const std::size_t close = line.find(">`", prefix.size());
      if (line.rfind(prefix, 0) == 0 && close != std::string::npos) {
        Section section;
        section.element = line.substr(prefix.size(), close - prefix.size());
        section.heading = i;
        sections.push_back(section);
        open = &sections.back();
      }
      continue;
    }
    if (open && !open->has_table && line == kHeaderRow) {
      open->has_table = true;
      open->table_begin = i;
      std::size_t end = i + 1;
      while (end < lines.size() && lines[end].rfind("|", 0) == 0) ++end;
      open->table_end = end;
    }
  }
  if (open) open->end = lines.size();
  return sections;
}

/// Where a section without a table gets one: the line after its first
/// paragraph (the element's one-sentence description).
std::size_t afterFirstParagraph(const std::vector<std::string>& lines, const Section& section) {
  std::size_t i = section.heading + 1;
  while (i < section.end && isBlank(lines[i])) ++i;
  while (i < section.end && !isBlank(lines[i])) ++i;
  return i;
}

/// "### `<name>`", the element's doc as a sentence, its table.
std::vector<std::string> newSection(const ElementSchema& element) {
  std::string sentence = element.doc;
  if (!sentence.empty()) {
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
    sentence += ".";
  }
  std::vector<std::string> lines = {"### `<" + element.name + ">`", "", sentence, ""};
  for (const auto& row : splitTable(attributeTableMarkdown(element))) lines.push_back(row);
  lines.push_back("");
  // A kind declared beside its element says its channels here, as
  // docs/results-format.md does for the built-in ones.
  if (!element.channels.empty()) {
    std::string channels = "Its channels in trajectory.csv, `<name>.<quantity>`, after the "
                           "built-in kinds' (docs/results-format.md):";
    for (std::size_t c = 0; c < element.channels.size(); ++c)
      channels += std::string(c == 0 ? " " : "; ") + "`" + element.channels[c].quantity + "` [" +
                  element.channels[c].unit + "], " + element.channels[c].doc;
    lines.push_back(channels + ".");
    lines.push_back("");
  }
  return lines;
}

}  // namespace

std::string attributeKindText(const AttributeSchema& attribute) {
  if (attribute.kind == QuantityKind::Choice) {
    std::string words;
    for (const auto& word : attribute.choices)
      words += (words.empty() ? "`" : " \\| `") + cellText(word) + "`";
    return words;
  }
  if (isNumericKind(attribute.kind)) return cellText(dimensionPhrase(attribute.kind));
  return cellText(textKindPhrase(attribute.kind));
}

std::string attributeTableMarkdown(const ElementSchema& element) {
  std::string table = std::string(kHeaderRow) + "\n" + kSeparatorRow + "\n";
  for (const auto& attribute : element.attributes) table += attributeRow(attribute);
  return table;
}

std::string withGeneratedAttributeTables(const std::string& docs,
                                         const std::vector<ElementSchema>& schema) {
  const Lines lines = splitLines(docs);
  const std::vector<Section> sections = findSections(lines.text);

  std::map<std::string, const ElementSchema*> by_name;
  for (const auto& element : schema) by_name[element.name] = &element;

  // Line index -> the lines that replace [index, replaced_until) or are
  // inserted before it.
  struct Edit {
    std::size_t replaced_until = 0;  // == index for a pure insertion
    std::vector<std::string> lines;
  };
  std::map<std::size_t, Edit> edits;
  auto insertBefore = [&](std::size_t index, const std::vector<std::string>& inserted) {
    Edit& edit = edits.emplace(index, Edit{index, {}}).first->second;
    edit.lines.insert(edit.lines.end(), inserted.begin(), inserted.end());
  };

  std::map<std::string, std::size_t> section_end;  // of an element's last section
  for (const auto& section : sections) {
    section_end[section.element] = section.end;
    const auto element = by_name.find(section.element);
    if (element == by_name.end()) continue;
    const std::vector<std::string> table = splitTable(attributeTableMarkdown(*element->second));
    if (section.has_table) {
      edits[section.table_begin] = Edit{section.table_end, table};
      continue;
    }
    const std::size_t at = afterFirstParagraph(lines.text, section);
    std::vector<std::string> inserted = {""};
    inserted.insert(inserted.end(), table.begin(), table.end());
    if (at < lines.text.size() && !isBlank(lines.text[at])) inserted.push_back("");
    insertBefore(at, inserted);
  }

  // New sections, each after its predecessor in the schema (in schema order
  // when several follow one section).
  const std::size_t first_section = sections.empty() ? lines.text.size() : sections.front().heading;
  for (std::size_t e = 0; e < schema.size(); ++e) {
    if (section_end.count(schema[e].name)) continue;
    std::size_t at = first_section;
    for (std::size_t before = e; before-- > 0;)
      if (section_end.count(schema[before].name)) {
        at = section_end.at(schema[before].name);
        break;
      }
    std::vector<std::string> inserted;
    // At the end of a document whose last line is text, the first new
    // section needs a blank line before its heading; later ones follow the
    // blank line that ends the one before.
    if (at > 0 && at == lines.text.size() && !isBlank(lines.text[at - 1]) && !edits.count(at))
      inserted.push_back("");
    const std::vector<std::string> section = newSection(schema[e]);
    inserted.insert(inserted.end(), section.begin(), section.end());
    insertBefore(at, inserted);
  }

  std::vector<std::string> out;
  for (std::size_t i = 0; i <= lines.text.size();) {
    const auto edit = edits.find(i);
    if (edit != edits.end()) {
      out.insert(out.end(), edit->second.lines.begin(), edit->second.lines.end());
      if (edit->second.replaced_until > i) {
        i = edit->second.replaced_until;
        continue;
      }
    }
    if (i == lines.text.size()) break;
    out.push_back(lines.text[i]);
    ++i;
  }

  std::string result;
  for (const auto& line : out) result += line + "\n";
  // The last line as in the input: with or without its '\n'.
  if (!lines.ends_with_newline && !result.empty()) result.pop_back();
  return result;
}

}  // namespace rotordrop
