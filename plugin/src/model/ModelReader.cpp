// Reading the strict XML model format (docs/model-format.md) into a validated
// ModelDescription. Three passes, so that no partial model ever escapes:
//   1. load: parse XML, expand <include>s, check every element and attribute
//      name against the schema (ModelSchema.cpp), collect <set>s;
//   2. resolve: check names are unique, apply the file's <set>s and then the
//      command-line overrides, check required attributes;
//   3. convert: parse quantities with units, check ranges and references,
//      fill the ModelDescription.
// Every attribute value remembers the file and line it came from (the
// element's, or the <set>'s that replaced it), so messages point there.

#include "rotordrop/model/ModelReader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <typeindex>
#include <typeinfo>
#include <utility>

#include "DescriptionLists.h"
#include "MessageNumbers.h"
#include "rotordrop/model/DescriptionChecks.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/TransferFunctionController.h"
#include "rotordrop/model/Quantity.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {

namespace {
std::string locationPrefix(const std::string& file, int line) {
  // Command-line overrides have no line: "command line: ...".
  return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}
}  // namespace

ModelError::ModelError(std::string file, int line, const std::string& message)
    : std::runtime_error(locationPrefix(file, line) + message),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

namespace {

namespace fs = std::filesystem;

const char* const kCommandLine = "command line";
const std::string kSizeLimitText =
    "at most " + std::to_string(kMaxModelFileBytes) + " bytes (" +
    std::to_string(kMaxModelFileBytes / (1024 * 1024)) + " MiB)";
const std::string kFileExpectation = "a regular XML file of " + kSizeLimitText;
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

using detail::formatSi;

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> splitWhitespace(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

std::string joined(const std::vector<std::string>& words, const std::string& separator = ", ") {
  std::string text;
  for (const auto& word : words) {
    if (!text.empty()) text += separator;
    text += word;
  }
  return text;
}

std::string attributeNames(const ElementSchema& schema) {
  std::vector<std::string> names;
  for (const auto& attribute : schema.attributes) names.push_back(attribute.name);
  return joined(names);
}

/// What a kind of value is, for "missing required attribute" messages.
std::string kindPhrase(const AttributeSchema& attribute) {
  if (isNumericKind(attribute.kind)) {
    const auto& dimension = quantityDimension(attribute.kind);
    return dimension.si_unit.empty() ? dimension.phrase
                                     : dimension.phrase + " in " + dimension.si_unit;
  }
  switch (attribute.kind) {
    case QuantityKind::Name: return "a name";
    case QuantityKind::NameList: return "a list of names";
    case QuantityKind::NumberList: return "a list of numbers";
    case QuantityKind::Reference: return "the name of an element";
    case QuantityKind::Choice: return "one of " + joined(attribute.choices);
    case QuantityKind::FormatVersion: return "the format version 1";
    default: return "a text";
  }
}

// ---------------------------------------------------------------------------
// Pass 1: the flat list of elements.

struct RawValue {
  std::string text;
  std::string file;
  int line = 0;
};

struct RawElement {
  const ElementSchema* schema = nullptr;
  std::string file;
  int line = 0;
  std::vector<std::pair<std::string, RawValue>> attributes;  // in file order

  const RawValue* find(const std::string& name) const {
    for (const auto& [attribute_name, value] : attributes)
      if (attribute_name == name) return &value;
    return nullptr;
  }
  void assign(const std::string& name, RawValue value) {
    for (auto& [attribute_name, existing] : attributes)
      if (attribute_name == name) {
        existing = std::move(value);
        return;
      }
    attributes.emplace_back(name, std::move(value));
  }
  std::string name() const {
    const RawValue* value = find("name");
    return value ? value->text : std::string();
  }
  /// "<station name="M1">" or "<simulation>", to say which element is wrong.
  std::string label() const {
    if (schema->named && find("name")) return "<" + schema->name + " name=\"" + name() + "\">";
    return "<" + schema->name + ">";
  }
};

struct PendingSet {
  std::string path;
  std::string value;
  std::string file;
  int line = 0;  // 0 for command-line overrides
};

struct FlatModel {
  std::string title;
  bool title_given = false;
  std::vector<RawElement> elements;
  std::vector<PendingSet> sets;
};

class Loader {
 public:
  explicit Loader(FlatModel& model) : model_(model) {}

  void loadFile(const std::string& display_path, const std::string& include_file, int include_line) {
    std::error_code ignored;
    const std::string key = fs::weakly_canonical(fs::path(display_path), ignored).string();
    checkCycle(key, display_path, include_file, include_line);
    const std::string text = readBoundedFile(display_path, include_file, include_line);
    loadText(text, display_path, fs::path(display_path).parent_path(), key);
  }

  void loadText(const std::string& xml, const std::string& display_path, const fs::path& base_dir,
                const std::string& key) {
    if (xml.size() > kMaxModelFileBytes)
      throw ModelError(display_path, 0,
                       "the model text is " + std::to_string(xml.size()) + " bytes; expected " +
                           kSizeLimitText);
    include_stack_.emplace_back(key, display_path);
    tinyxml2::XMLDocument document;
    if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw ModelError(display_path, document.ErrorLineNum(),
                       std::string("the XML is not well-formed (") + document.ErrorName() +
                           "); expected a well-formed XML document");
    const tinyxml2::XMLElement* root = document.RootElement();
    if (!root)
      throw ModelError(display_path, 1, "the document has no element; expected <rotordrop format=\"1\">");
    for (const tinyxml2::XMLNode* node = root->NextSibling(); node; node = node->NextSibling())
      if (const auto* extra = node->ToElement())
        throw ModelError(display_path, extra->GetLineNum(),
                         std::string("second top-level element <") + extra->Name() +
                             ">; expected everything inside the one <rotordrop> root");
    if (std::string(root->Name()) != "rotordrop")
      throw ModelError(display_path, root->GetLineNum(),
                       std::string("root element is <") + root->Name() +
                           ">; expected <rotordrop format=\"1\">");

    const RawElement root_element = readAttributes(*root, display_path, *findElementSchema("rotordrop"));
    checkRequired(root_element);
    const RawValue* format = root_element.find("format");
    if (trim(format->text) != std::to_string(kModelFormatVersion))
      throw ModelError(format->file, format->line,
                       "<rotordrop> attribute 'format' is '" + format->text +
                           "'; expected format=\"1\", the only version this reader understands");
    // The outermost file is read first, so its title wins over its bases'.
    if (const RawValue* title = root_element.find("title"); title && !model_.title_given) {
      model_.title = title->text;
      model_.title_given = true;
    }

    // A file's own sets apply after those of every file it includes, so a
    // case overrides its base wherever its <set> stands.
    std::vector<PendingSet> own_sets;
    for (const tinyxml2::XMLNode* node = root->FirstChild(); node; node = node->NextSibling()) {
      rejectText(*node, display_path, "<rotordrop>");
      const tinyxml2::XMLElement* child = node->ToElement();
      if (!child) continue;  // comments
      readChild(*child, display_path, base_dir, own_sets);
    }
    model_.sets.insert(model_.sets.end(), own_sets.begin(), own_sets.end());
    include_stack_.pop_back();
  }

 private:
  /// The file's contents, refusing anything but a regular file of at most
  /// kMaxModelFileBytes: reading /dev/zero would grow memory without end and
  /// opening a FIFO would block until someone writes to it. The status is
  /// checked before opening, and the read is bounded too, because a file
  /// can grow (or be replaced) between the check and the read.
  static std::string readBoundedFile(const std::string& path, const std::string& include_file,
                                     int include_line) {
    const auto refuse = [&](const std::string& problem) {
      if (include_file.empty())
        return ModelError(path, 0, "the model file " + problem + "; expected " + kFileExpectation);
      return ModelError(include_file, include_line,
                        "<include> file '" + path + "' " + problem + "; expected " +
                            kFileExpectation + " (path relative to the including file)");
    };
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status)) throw refuse("cannot be opened (it does not exist)");
    switch (status.type()) {
      case fs::file_type::regular: break;
      case fs::file_type::directory: throw refuse("is a directory");
      case fs::file_type::fifo: throw refuse("is a FIFO (named pipe)");
      case fs::file_type::character: throw refuse("is a character device");
      case fs::file_type::block: throw refuse("is a block device");
      case fs::file_type::socket: throw refuse("is a socket");
      default: throw refuse("is not a regular file");
    }
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size > kMaxModelFileBytes)
      throw refuse("is " + std::to_string(size) + " bytes");
    std::ifstream stream(path, std::ios::binary);
    if (!stream) throw refuse("cannot be opened");
    std::string text;
    char chunk[65536];
    while (stream.read(chunk, sizeof chunk) || stream.gcount() > 0) {
      text.append(chunk, static_cast<std::size_t>(stream.gcount()));
      if (text.size() > kMaxModelFileBytes)
        throw refuse("is more than " + std::to_string(kMaxModelFileBytes) + " bytes");
    }
    if (stream.bad()) throw refuse("cannot be read");
    return text;
  }

  void checkCycle(const std::string& key, const std::string& display_path,
                  const std::string& include_file, int include_line) {
    for (std::size_t i = 0; i < include_stack_.size(); ++i)
      if (include_stack_[i].first == key) {
        std::string chain;
        for (std::size_t j = i; j < include_stack_.size(); ++j)
          chain += include_stack_[j].second + " -> ";
        chain += display_path;
        throw ModelError(include_file, include_line,
                         "<include> file '" + display_path + "' forms an include cycle (" + chain +
                             "); expected a base file that does not include its includer");
      }
  }

  static void rejectText(const tinyxml2::XMLNode& node, const std::string& file,
                         const std::string& parent) {
    if (const auto* text = node.ToText()) {
      const std::string content = trim(text->Value() ? text->Value() : "");
      if (!content.empty())
        throw ModelError(file, text->GetLineNum(),
                         "unexpected text '" + content.substr(0, 40) + "' inside " + parent +
                             "; expected only elements, with all values in attributes");
    }
  }

  static RawElement readAttributes(const tinyxml2::XMLElement& element, const std::string& file,
                                   const ElementSchema& schema) {
    RawElement raw;
    raw.schema = &schema;
    raw.file = file;
    raw.line = element.GetLineNum();
    for (const tinyxml2::XMLAttribute* attribute = element.FirstAttribute(); attribute;
         attribute = attribute->Next()) {
      const std::string name = attribute->Name();
      if (!schema.attribute(name))
        throw ModelError(file, attribute->GetLineNum(),
                         "<" + schema.name + "> has unknown attribute '" + name +
                             "'; expected one of: " + attributeNames(schema));
      raw.attributes.emplace_back(name, RawValue{attribute->Value(), file, attribute->GetLineNum()});
    }
    return raw;
  }

  void readChild(const tinyxml2::XMLElement& child, const std::string& file, const fs::path& base_dir,
                 std::vector<PendingSet>& own_sets) {
    const std::string tag = child.Name();
    const ElementSchema* schema = findElementSchema(tag);
    if (!schema || tag == "rotordrop") {
      std::vector<std::string> known;
      for (const auto& element : modelSchema())
        if (element.name != "rotordrop") known.push_back("<" + element.name + ">");
      throw ModelError(file, child.GetLineNum(),
                       "unknown element <" + tag + ">; expected one of " + joined(known));
    }
    for (const tinyxml2::XMLNode* node = child.FirstChild(); node; node = node->NextSibling()) {
      rejectText(*node, file, "<" + tag + ">");
      if (const auto* grandchild = node->ToElement())
        throw ModelError(file, grandchild->GetLineNum(),
                         "<" + tag + "> contains element <" + grandchild->Name() +
                             ">; expected model elements directly inside <rotordrop>");
    }
    RawElement raw = readAttributes(child, file, *schema);
    if (tag == "include") {
      checkRequired(raw);
      if (trim(raw.find("file")->text).empty())
        throw ModelError(file, raw.line,
                         "<include> attribute 'file' is empty; expected the path of a model file "
                         "(relative to the including file)");
      const fs::path included = (base_dir / fs::path(raw.find("file")->text)).lexically_normal();
      loadFile(included.string(), file, raw.line);
    } else if (tag == "set") {
      checkRequired(raw);
      own_sets.push_back({raw.find("path")->text, raw.find("value")->text, file, raw.line});
    } else {
      model_.elements.push_back(std::move(raw));
    }
  }

 public:
  static void checkRequired(const RawElement& element) {
    for (const auto& attribute : element.schema->attributes)
      if (attribute.required && !element.find(attribute.name))
        throw ModelError(element.file, element.line,
                         element.label() + " is missing required attribute '" + attribute.name +
                             "'; expected " + kindPhrase(attribute));
  }

 private:
  FlatModel& model_;
  std::vector<std::pair<std::string, std::string>> include_stack_;  // (key, display path)
};

// ---------------------------------------------------------------------------
// Pass 2: names, singletons, sets.

bool isValidName(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

class Resolver {
 public:
  explicit Resolver(FlatModel& model) : model_(model) {}

  void indexElements() {
    std::map<std::string, const RawElement*> singletons;
    for (std::size_t i = 0; i < model_.elements.size(); ++i) {
      const RawElement& element = model_.elements[i];
      if (element.schema->singleton) {
        const auto [it, inserted] = singletons.emplace(element.schema->name, &element);
        if (!inserted)
          throw ModelError(element.file, element.line,
                           "second <" + element.schema->name + ">, the first is at " +
                               it->second->file + ":" + std::to_string(it->second->line) +
                               "; expected at most one (change values with <set path=\"" +
                               element.schema->name + ".attribute\" value=\"...\"/>)");
        singleton_index_[element.schema->name] = i;
      }
      if (!element.schema->named) continue;
      Loader::checkRequired(element);
      // A <section>'s name is optional.
      if (!element.find("name")) continue;
      const RawValue& name = *element.find("name");
      if (!isValidName(name.text))
        throw ModelError(name.file, name.line,
                         "<" + element.schema->name + "> attribute 'name' is '" + name.text +
                             "'; expected a name of letters, digits, '_' and '-' that starts with "
                             "a letter or '_'");
      if (findElementSchema(name.text) && findElementSchema(name.text)->singleton)
        throw ModelError(name.file, name.line,
                         "<" + element.schema->name + "> attribute 'name' is '" + name.text +
                             "', which is reserved for the <" + name.text +
                             "> element in set paths; expected another name");
      const auto [it, inserted] = named_index_.emplace(name.text, i);
      if (!inserted) {
        const RawElement& first = model_.elements[it->second];
        throw ModelError(name.file, name.line,
                         "duplicate name '" + name.text + "': already used by <" +
                             first.schema->name + "> at " + first.file + ":" +
                             std::to_string(first.line) +
                             "; expected names unique across all elements (to change an element "
                             "of a base file, use <set>)");
      }
    }
  }

  void applySet(const PendingSet& set) {
    const bool from_command_line = set.line == 0;
    const std::string what = from_command_line ? "--set '" + set.path + "=" + set.value + "'"
                                               : "<set> path '" + set.path + "'";
    const std::string path = trim(set.path);
    const auto dot = path.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == path.size())
      throw ModelError(set.file, set.line,
                       what + " is not of the form element.attribute; expected e.g. "
                              "aux1.stiffness or simulation.end_time");
    const std::string element_name = path.substr(0, dot);
    const std::string attribute_name = path.substr(dot + 1);

    RawElement* target = nullptr;
    if (const auto it = named_index_.find(element_name); it != named_index_.end()) {
      target = &model_.elements[it->second];
    } else if (const ElementSchema* schema = findElementSchema(element_name);
               schema && schema->singleton && schema->name != "rotordrop") {
      const auto singleton = singleton_index_.find(element_name);
      if (singleton == singleton_index_.end()) {
        // Setting a value of an absent singleton creates it with its defaults.
        RawElement created;
        created.schema = schema;
        created.file = set.file;
        created.line = set.line;
        model_.elements.push_back(created);
        singleton_index_[element_name] = model_.elements.size() - 1;
        target = &model_.elements.back();
      } else {
        target = &model_.elements[singleton->second];
      }
    } else {
      std::vector<std::string> names;
      for (const auto& [name, index] : named_index_) names.push_back(name);
      throw ModelError(set.file, set.line,
                       what + " names no element '" + element_name +
                           "'; expected gravity, simulation or one of the element names: " +
                           joined(names));
    }
    if (!target->schema->attribute(attribute_name))
      throw ModelError(set.file, set.line,
                       what + ": " + target->label() + " has no attribute '" + attribute_name +
                           "'; expected one of: " + attributeNames(*target->schema));
    if (attribute_name == "name")
      throw ModelError(set.file, set.line,
                       what + " would rename an element; expected a value attribute (references "
                              "to the name would break)");
    target->assign(attribute_name, RawValue{set.value, set.file, set.line});
  }

  void checkAllRequired() const {
    for (const auto& element : model_.elements) Loader::checkRequired(element);
  }

 private:
  FlatModel& model_;
  std::map<std::string, std::size_t> named_index_;
  std::map<std::string, std::size_t> singleton_index_;
};

// ---------------------------------------------------------------------------
// Pass 3: values.

/// Reads the attributes of one element with its schema's defaults.
class ElementValues {
 public:
  explicit ElementValues(const RawElement& element) : element_(element) {}

  bool has(const std::string& name) const { return element_.find(name) != nullptr; }

  /// An error located at the attribute's value (or at the element if absent).
  ModelError error(const std::string& attribute, const std::string& message) const {
    const RawValue* value = element_.find(attribute);
    return value ? ModelError(value->file, value->line, element_.label() + " " + message)
                 : ModelError(element_.file, element_.line, element_.label() + " " + message);
  }

  Quantity quantity(const std::string& name) const {
    const AttributeSchema& schema = attributeSchema(name);
    const RawValue* value = element_.find(name);
    const std::string text = value ? value->text : schema.default_value;
    if (!value && text.empty())
      throw std::logic_error("rotordrop reader: attribute '" + name + "' has no default");
    try {
      return parseQuantity(text, schema.kind);
    } catch (const QuantityError& problem) {
      throw error(name, "attribute '" + name + "' " + problem.what());
    }
  }

  /// A number, checked against its range in the schema.
  double number(const std::string& name) const {
    const AttributeSchema& schema = attributeSchema(name);
    const Quantity value = quantity(name);
    if (!schema.range.contains(value.value_si)) {
      const std::string what =
          schema.phrase.empty() ? quantityDimension(schema.kind).phrase : schema.phrase;
      throw error(name, "attribute '" + name + "' is " + value.as_written + "; expected " + what +
                            " " + schema.range.text());
    }
    return value.value_si;
  }

  std::string text(const std::string& name) const {
    const RawValue* value = element_.find(name);
    return value ? value->text : attributeSchema(name).default_value;
  }

  std::string choice(const std::string& name) const {
    const AttributeSchema& schema = attributeSchema(name);
    const std::string word = trim(text(name));
    if (std::find(schema.choices.begin(), schema.choices.end(), word) == schema.choices.end())
      throw error(name, "attribute '" + name + "' is '" + word + "'; expected one of " +
                            joined(schema.choices));
    return word;
  }

  std::vector<std::string> names(const std::string& name) const {
    const std::vector<std::string> words = splitWhitespace(text(name));
    if (words.empty())
      throw error(name, "attribute '" + name + "' is empty; expected a whitespace-separated list "
                                               "of element names");
    return words;
  }

  int line() const { return element_.line; }
  std::string rangeText(const std::string& name) const { return attributeSchema(name).range.text(); }
  const RawElement& raw() const { return element_; }

 private:
  const AttributeSchema& attributeSchema(const std::string& name) const {
    const AttributeSchema* schema = element_.schema->attribute(name);
    if (!schema)
      throw std::logic_error("rotordrop reader: <" + element_.schema->name +
                             "> has no attribute '" + name + "' in the schema");
    return *schema;
  }

  const RawElement& element_;
};

/// The element's bindings are to members of the description being filled
/// (of type `type`): a declaration bound to another struct is a mistake in
/// the schema table.
void requireOwner(const ElementValues& values, const AttributeSchema& attribute,
                  std::type_index type) {
  if (attribute.binding.owner != type)
    throw std::logic_error("rotordrop reader: <" + values.raw().schema->name + "> attribute '" +
                           attribute.name + "' is bound to another description");
}

/// The values a description check (DescriptionChecks.h) quotes, as the file
/// wrote them (an absent one's default, or its derived value in SI); and,
/// for derived attributes, where an absent one would have been taken from.
class WrittenValues : public QuotedValues {
 public:
  explicit WrittenValues(const ElementValues& values, std::map<std::string, std::string> sources = {})
      : values_(values), sources_(std::move(sources)) {}

  std::string value(const std::string& attribute, double value_si) const override {
    const AttributeSchema* schema = values_.raw().schema->attribute(attribute);
    if (schema && (values_.has(attribute) || !schema->default_value.empty()))
      return values_.quantity(attribute).as_written;
    return quotedSi(value_si, schema && isNumericKind(schema->kind) ? schema->kind
                                                                     : QuantityKind::Dimensionless);
  }
  std::string source(const std::string& attribute) const override {
    const auto found = sources_.find(attribute);
    return found == sources_.end() ? "" : found->second;
  }

  /// Throws the check's problem, if any, at its attribute's line.
  void require(const std::optional<DescriptionProblem>& problem) const {
    if (problem)
      throw values_.error(problem->attribute, "attribute '" + problem->attribute + "' " + problem->message);
  }

 private:
  const ElementValues& values_;
  std::map<std::string, std::string> sources_;
};

/// Converts every attribute of the element that its declaration binds to a
/// member of the description (ModelSchema.h: unit, range, choice word,
/// default) into that member, in the declaration's order; the bound
/// references are Converter::resolveReferences', the rest (alternative
/// forms, derived values) and the checks across attributes the caller's.
void convertValues(const ElementValues& values, void* description, std::type_index type) {
  for (const auto& attribute : values.raw().schema->attributes) {
    const AttributeBinding& binding = attribute.binding;
    if (!binding.convertedFromBinding() || binding.isReference()) continue;
    requireOwner(values, attribute, type);
    if (attribute.kind == QuantityKind::Reference)
      throw std::logic_error("rotordrop reader: <" + values.raw().schema->name + "> attribute '" +
                             attribute.name + "' is a reference bound without what it may name");
    if (attribute.kind == QuantityKind::Choice)
      binding.set_word(description, values.choice(attribute.name));
    else if (isNumericKind(attribute.kind))
      binding.set_number(description, values.number(attribute.name));
    else
      binding.set_word(description, values.text(attribute.name));
  }
}

/// The same for a description of a type known here, which also remembers
/// the element's line.
template <class Description>
void convertValues(const ElementValues& values, Description& description) {
  if constexpr (kHasSourceLine<Description>) description.source_line = values.line();
  convertValues(values, &description, typeid(Description));
}

class Converter {
 public:
  explicit Converter(const FlatModel& flat) : flat_(flat) {
    for (const auto& element : flat_.elements)
      if (element.schema->named && element.find("name"))
        kind_of_name_[element.name()] = element.schema->name;
  }

  ModelDescription convert(const std::string& source_file) {
    ModelDescription model;
    model.title = flat_.title;
    model.source_file = source_file;
    // Bodies first, so references and derived defaults can use them.
    for (const auto& element : flat_.elements) {
      const ElementValues values(element);
      const std::string& tag = element.schema->name;
      if (tag == "gravity") readGravity(values, model);
      else if (element.schema->body) readStored(values, model);
      else if (tag == "simulation") model.simulation = readSimulation(values);
      else if (tag == "material") model.materials.push_back(readMaterial(values));
      else if (tag == "rotor") model.rotors.push_back(readRotor(values, model));
    }
    // The flexible rotor's parts, in file order: the order of the sections
    // is their order along the axis.
    for (const auto& element : flat_.elements) {
      const ElementValues values(element);
      const std::string& tag = element.schema->name;
      // Read before the rotor is looked up: reading checks that it exists.
      if (tag == "section") {
        ShaftSectionDescription section = readSection(values);
        model.rotors.front().sections.push_back(std::move(section));
      } else if (tag == "disk") {
        DiskDescription disk = readDisk(values, model);
        model.rotors.front().disks.push_back(std::move(disk));
        disk_elements_.push_back(&element);
      }
    }
    // Its mesh and node stations before anything that refers to stations.
    if (model.hasFlexibleRotor()) meshFlexibleRotor(model);
    for (const auto& element : flat_.elements) {
      const ElementValues values(element);
      const std::string& tag = element.schema->name;
      if (tag == "shaft") model.shaft_couplings.push_back(readShaft(values));
      else if (tag == "ring_contact") {
        model.ring_contacts.push_back(readRingContact(values, model));
        placeRace(values, model);
      } else if (tag == "failure") {
        model.failures.push_back(readFailure(values, model));
        failure_elements_.push_back(&element);
      }
      else if (tag == "controlled_magnetic_bearing")
        model.controlled_magnetic_bearings.push_back(readControlledMagnetic(values, model));
      else if (tag == "drive") model.drives.push_back(readDrive(values, model));
      // The kinds that are their declaration (ElementStorage), where the
      // schema keeps them.
      else if (element.schema->storage.declared() && !element.schema->body)
        readStored(values, model);
    }
    // Supports last: the drag radius defaults to a ring contact's ring radius.
    for (const auto& element : flat_.elements)
      if (element.schema->name == "race_support")
        model.race_supports.push_back(readRaceSupport(ElementValues(element), model));
    for (const auto& element : flat_.elements)
      if (element.schema->name == "ball_bearing") {
        model.ball_bearings.push_back(readBallBearing(ElementValues(element), model));
        placeOuterRace(model);
      }
    checkRaceCarriers();
    checkHousings(model);
    checkFailureChannels(model);
    checkOutputSize(model, source_file);
    requireBeamElements(model, source_file);
    // Without a rotor there is nothing to drop: such a file runs and reports
    // nothing but NaN.
    if (model.stations.empty())
      throw ModelError(source_file, 0,
                       "the model has no <station> and no <rotor>; expected at least one rotor "
                       "station or a flexible rotor");
    return model;
  }

 private:
  /// Checks that `name` (from attribute `attribute`) names an element with
  /// one of the tags; noun says what was expected ("station").
  std::string reference(const ElementValues& values, const std::string& attribute,
                        const std::vector<std::string>& tags, const std::string& noun,
                        const std::string& name) const {
    std::vector<std::string> candidates;
    for (const auto& [candidate, tag] : kind_of_name_)
      if (std::find(tags.begin(), tags.end(), tag) != tags.end()) candidates.push_back(candidate);
    const std::string expected =
        "expected the name of a " + noun + " (one of: " +
        (candidates.empty() ? std::string("none defined") : joined(candidates)) + ")";
    const auto it = kind_of_name_.find(name);
    if (it == kind_of_name_.end())
      throw values.error(attribute, "attribute '" + attribute + "' names unknown " + noun + " '" +
                                        name + "'; " + expected);
    if (std::find(tags.begin(), tags.end(), it->second) == tags.end())
      throw values.error(attribute, "attribute '" + attribute + "' names '" + name +
                                        "', which is a <" + it->second + ">, not a " + noun +
                                        "; " + expected);
    return name;
  }

  std::string reference(const ElementValues& values, const std::string& attribute,
                        const std::vector<std::string>& tags, const std::string& noun) const {
    return reference(values, attribute, tags, noun, trim(values.text(attribute)));
  }

  /// Resolves every reference the element's declaration binds to a member
  /// of Description (ModelSchema.h: what it may name, and its form) into that
  /// member, in the declaration's order, with the checks of its form.
  void resolveReferences(const ElementValues& values, void* description, std::type_index type,
                         const ModelDescription& model) const {
    for (const auto& attribute : values.raw().schema->attributes) {
      const AttributeBinding& binding = attribute.binding;
      if (!binding.convertedFromBinding() || !binding.isReference()) continue;
      requireOwner(values, attribute, type);
      const ReferenceBinding& target = binding.reference;
      switch (target.form) {
        case ReferenceForm::Attachment:
          binding.set_word(description,
                           attachedStation(values, model, target.tags, target.noun, attribute.name));
          break;
        case ReferenceForm::Housing:
          binding.set_word(description, housingReference(values, model, attribute.name));
          break;
        case ReferenceForm::Plain:
          // Absent, an optional reference leaves its member empty (no race: a fixed ring).
          if (values.has(attribute.name))
            binding.set_word(description, reference(values, attribute.name, target.tags, target.noun));
          break;
        case ReferenceForm::None: break;
      }
    }
  }
  template <class Description>
  void resolveReferences(const ElementValues& values, Description& description,
                         const ModelDescription& model) const {
    resolveReferences(values, &description, typeid(Description), model);
  }

  /// Everything the element's declaration binds: references first (as the
  /// reader has always checked them), then the values.
  template <class Description>
  void convertBound(const ElementValues& values, Description& description,
                    const ModelDescription& model) const {
    resolveReferences(values, description, model);
    convertValues(values, description);
  }

  /// An element of a kind that is its declaration and nothing else
  /// (ElementStorage: every attribute bound, no check across attributes),
  /// appended to the model's list of its kind.
  void readStored(const ElementValues& values, ModelDescription& model) const {
    const ElementStorage& storage = values.raw().schema->storage;
    if (!storage.declared())
      throw std::logic_error("rotordrop reader: <" + values.raw().schema->name +
                             "> has no storage declared in the schema");
    void* description = storage.append(model);
    storage.set_source_line(description, values.line());
    resolveReferences(values, description, storage.description, model);
    convertValues(values, description, storage.description);
  }

  static void readGravity(const ElementValues& values, ModelDescription& model) {
    convertValues(values, model);
    model.gravity_m_s2[2] = 0.0;  // the rotor axis: motion is planar
  }

  /// The housing an element names in `attribute` (empty if it names none).
  /// A housing sits on the axis of a flexible rotor, whose positions say
  /// where it is acted on.
  std::string housingReference(const ElementValues& values, const ModelDescription& model,
                               const std::string& attribute) const {
    if (!values.has(attribute)) return "";
    const std::string name = reference(values, attribute, {"housing"}, "housing");
    if (!model.hasFlexibleRotor())
      throw values.error(attribute, "attribute '" + attribute + "' names '" + name +
                                        "', but the model has no flexible <rotor>; expected a "
                                        "housing only with a <rotor> (its elements act at axial "
                                        "positions)");
    return name;
  }

  /// Every housing rests on at least one mount (else it floats free).
  void checkHousings(const ModelDescription& model) const {
    for (const auto& element : flat_.elements) {
      if (element.schema->name != "housing") continue;
      const ElementValues values(element);
      const std::string name = values.text("name");
      if (!model.hasFlexibleRotor())
        throw values.error("name", "is in a model without a flexible <rotor>; expected a "
                                   "housing only with a <rotor> (its elements act at axial "
                                   "positions)");
      const bool mounted = std::any_of(model.mounts.begin(), model.mounts.end(),
                                       [&](const MountDescription& m) { return m.housing == name; });
      if (!mounted)
        throw values.error("name", "has no <mount>; expected at least one <mount housing=\"" +
                                       name + "\" .../> to carry it");
    }
  }

  // --- the flexible rotor --------------------------------------------------

  static MaterialDescription readMaterial(const ElementValues& values) {
    MaterialDescription material;
    convertValues(values, material);
    const bool has_shear = values.has("shear_modulus"), has_poisson = values.has("poisson_ratio");
    if (has_shear && has_poisson)
      throw values.error("poisson_ratio",
                         "has both shear_modulus and poisson_ratio; expected exactly one of them "
                         "(the other follows from G = E / (2 (1 + nu)))");
    if (!has_shear && !has_poisson)
      throw values.error("shear_modulus",
                         "is missing attribute 'shear_modulus' or 'poisson_ratio'; expected "
                         "exactly one of them (the other follows from G = E / (2 (1 + nu)))");
    const double modulus = material.youngs_modulus_Pa;
    if (has_poisson) {
      material.shear_modulus_Pa = modulus / (2 * (1 + values.number("poisson_ratio")));
    } else {
      material.shear_modulus_Pa = values.number("shear_modulus");
    }
    const WrittenValues written(values);
    written.require(checkMaterial(material, written));
    return material;
  }

  RotorDescription readRotor(const ElementValues& values, const ModelDescription& model) {
    if (!model.rotors.empty())
      throw ModelError(values.raw().file, values.line(),
                       values.raw().label() + " is a second flexible rotor, the first is <rotor "
                       "name=\"" + model.rotors.front().name + "\"> at " + rotor_element_->file +
                       ":" + std::to_string(rotor_element_->line) +
                       "; expected at most one <rotor> per model");
    rotor_element_ = &values.raw();
    RotorDescription rotor;
    convertValues(values, rotor);
    return rotor;
  }

  /// Checks that attribute `inner` is below attribute `outer` (both read).
  static void checkBore(const ElementValues& values, double inner_m, double outer_m) {
    if (inner_m >= outer_m)
      throw values.error("inner_diameter",
                         "attribute 'inner_diameter' is " + values.quantity("inner_diameter").as_written +
                             ", not less than outer_diameter " +
                             values.quantity("outer_diameter").as_written +
                             "; expected inner_diameter < outer_diameter");
  }

  ShaftSectionDescription readSection(const ElementValues& values) const {
    ShaftSectionDescription section;
    section.rotor = reference(values, "rotor", {"rotor"}, "rotor");
    convertValues(values, section);
    section.material = reference(values, "material", {"material"}, "material");
    const double elements = values.number("elements");
    if (elements != std::floor(elements))
      throw values.error("elements", "attribute 'elements' is " + values.quantity("elements").as_written +
                                         "; expected a whole number of beam elements " +
                                         values.rangeText("elements"));
    section.min_elements = static_cast<int>(elements);
    const WrittenValues written(values);
    written.require(checkSection(section, written));
    return section;
  }

  DiskDescription readDisk(const ElementValues& values, const ModelDescription& model) const {
    DiskDescription disk;
    disk.rotor = reference(values, "rotor", {"rotor"}, "rotor");
    // The position is checked against the rotor's length once all its
    // sections are read.
    convertValues(values, disk);
    static const char* const kInertias[] = {"mass", "polar_inertia", "diametral_inertia"};
    static const char* const kGeometry[] = {"width", "outer_diameter", "inner_diameter", "material"};
    const char* geometry_given = nullptr;
    for (const char* attribute : kGeometry)
      if (!geometry_given && values.has(attribute)) geometry_given = attribute;
    const std::string forms =
        "expected either mass, polar_inertia and diametral_inertia, or the geometry width, "
        "outer_diameter (inner_diameter) and material";
    if (geometry_given) {
      for (const char* inertia : kInertias)
        if (values.has(inertia))
          throw values.error(inertia, std::string("attribute '") + inertia +
                                          "' is given together with the geometry attribute '" +
                                          geometry_given + "'; " + forms + ", not both");
      for (const char* needed : {"width", "outer_diameter", "material"})
        if (!values.has(needed))
          throw values.error(needed, std::string("is missing attribute '") + needed +
                                         "' of the geometry form (it has '" + geometry_given +
                                         "'); " + forms);
      const double width = values.number("width");
      const double outer = values.number("outer_diameter");
      const double inner = values.number("inner_diameter");
      checkBore(values, inner, outer);
      const std::string material_name = reference(values, "material", {"material"}, "material");
      const auto material = std::find_if(model.materials.begin(), model.materials.end(),
                                         [&](const MaterialDescription& m) { return m.name == material_name; });
      constexpr double kPi = 3.14159265358979323846;
      // A hollow cylinder: Id about a diameter through its centre is
      // m (3 (ro^2 + ri^2) + w^2) / 12 = Ip / 2 + m w^2 / 12.
      disk.mass_kg = material->density_kg_m3 * kPi * (outer * outer - inner * inner) / 4 * width;
      disk.polar_inertia_kg_m2 = disk.mass_kg * (outer * outer + inner * inner) / 8;
      disk.diametral_inertia_kg_m2 = disk.polar_inertia_kg_m2 / 2 + disk.mass_kg * width * width / 12;
      if (!std::isnormal(disk.mass_kg) || !std::isfinite(disk.diametral_inertia_kg_m2))
        throw values.error("width", "has a geometry that gives a mass of " + formatSi(disk.mass_kg, "kg") +
                                        " and a diametral inertia of " +
                                        formatSi(disk.diametral_inertia_kg_m2, "kg*m^2") +
                                        "; expected a finite mass > 0 (check the units of width, "
                                        "the diameters and the material's density)");
    } else {
      for (const char* needed : kInertias)
        if (!values.has(needed))
          throw values.error(needed, std::string("is missing attribute '") + needed + "'; " + forms);
      disk.mass_kg = values.number("mass");
      disk.polar_inertia_kg_m2 = values.number("polar_inertia");
      disk.diametral_inertia_kg_m2 = values.number("diametral_inertia");
    }
    const WrittenValues written(values);
    written.require(checkDisk(disk, written));
    return disk;
  }

  /// "rotor_n07": node k of a rotor with node_count nodes, zero-padded to the
  /// width of node_count so that the names sort in axial order.
  static std::string nodeStationName(const std::string& rotor, std::size_t k, std::size_t node_count) {
    const std::string digits = std::to_string(k);
    const std::size_t width = std::to_string(node_count).size();
    return rotor + "_n" + std::string(width - std::min(width, digits.size()), '0') + digits;
  }

  /// The attribute an attachable element names its station with.
  static std::string stationAttribute(const ElementValues& values) {
    return values.raw().schema->attachment_attribute;
  }

  /// Checks that a position lies on the rotor (the sections are all read).
  static void checkOnRotor(const ElementValues& values, double position_m, const RotorDescription& rotor) {
    const double length = rotor.length_m();
    if (position_m > length + RotorMesh::kPositionTolerance_m)
      throw values.error("position", "attribute 'position' is " + values.quantity("position").as_written +
                                         ", beyond the end of rotor '" + rotor.name + "' (length " +
                                         formatSi(length, "m") + "); expected a position from 0 to " +
                                         formatSi(length, "m") + " along the rotor");
  }

  /// Checks that an attachable element (bearing, contact, perturbation) uses
  /// exactly one form, station= (body=) or rotor= with position=; returns
  /// the position for the second form.
  std::optional<double> attachmentPosition(const ElementValues& values,
                                           const ModelDescription& model) const {
    return attachmentPosition(values, model, stationAttribute(values));
  }
  /// The same for an element whose station attribute is `station` (a
  /// <failure>'s trigger, which is attached only when it watches a station).
  std::optional<double> attachmentPosition(const ElementValues& values, const ModelDescription& model,
                                           const std::string& station) const {
    const bool by_station = values.has(station), by_rotor = values.has("rotor"),
               by_position = values.has("position");
    const std::string forms = "expected either " + station + "= (a <station>" +
                              (station == "body" ? std::string(" or <race>") : "") +
                              ") or rotor= with position= (a place on a flexible <rotor>)";
    if (by_station && (by_rotor || by_position)) {
      const std::string other = by_rotor ? "rotor" : "position";
      throw values.error(other, "has both " + station + "= and " + other + "=; " + forms + ", not both");
    }
    if (!by_station && !by_rotor && !by_position)
      throw values.error(station, "is missing attribute '" + station + "' (or 'rotor' and 'position'); " + forms);
    if (by_station) {
      // A flexible rotor's stations are its mesh nodes, whose names depend
      // on the mesh: they are addressed by position.
      const std::string name = trim(values.text(station));
      const auto kind = kind_of_name_.find(name);
      if (model.hasFlexibleRotor() && (kind == kind_of_name_.end() || kind->second != "race"))
        throw values.error(station, "attribute '" + station + "' names '" + name +
                                        "', but the model's rotor is the flexible <rotor name=\"" +
                                        model.rotors.front().name +
                                        "\">, whose stations are its mesh nodes; expected rotor=\"" +
                                        model.rotors.front().name + "\" and position= instead");
      return std::nullopt;
    }
    if (!by_position)
      throw values.error("rotor", "has rotor= but no position=; expected position=, the axial position "
                                  "on the rotor from its z = 0 end");
    if (!by_rotor)
      throw values.error("position", "has position= but no rotor=; expected rotor=, the flexible "
                                     "rotor the position is on");
    reference(values, "rotor", {"rotor"}, "rotor");
    const double position = values.number("position");
    checkOnRotor(values, position, model.rotors.front());
    return position;
  }

  /// The station an attachable element acts on: the one it names, or the
  /// mesh node at its position.
  std::string attachedStation(const ElementValues& values, const ModelDescription& model,
                              const std::vector<std::string>& tags, const std::string& noun) const {
    return attachedStation(values, model, tags, noun, stationAttribute(values));
  }
  std::string attachedStation(const ElementValues& values, const ModelDescription& model,
                              const std::vector<std::string>& tags, const std::string& noun,
                              const std::string& station_attribute) const {
    const std::optional<double> position = attachmentPosition(values, model, station_attribute);
    if (!position) return reference(values, station_attribute, tags, noun, trim(values.text(station_attribute)));
    const RotorDescription& rotor = model.rotors.front();
    const int node = model.rotor_meshes.front().nodeAt(std::clamp(*position, 0.0, rotor.length_m()));
    if (node < 0) throw std::logic_error("rotordrop reader: no mesh node at an attachment position");
    return model.stations.at(static_cast<std::size_t>(node)).name;
  }

  /// A race of a flexible rotor's ring contact lies in that contact's plane;
  /// two contacts on one race must agree on it.
  void placeRace(const ElementValues& values, ModelDescription& model) {
    const RingContactDescription& contact = model.ring_contacts.back();
    if (!model.hasFlexibleRotor() || contact.race.empty()) return;
    RaceDescription& race = model.races.at(static_cast<std::size_t>(model.raceIndex(contact.race)));
    const double position = model.stations.at(static_cast<std::size_t>(model.stationIndex(contact.station))).position_m;
    const auto [placed, first] = race_placed_by_.emplace(contact.race, &values.raw());
    if (first) {
      race.position_m = position;
      return;
    }
    if (std::abs(position - race.position_m) > RotorMesh::kPositionTolerance_m)
      throw values.error("position", "attribute 'position' puts race '" + contact.race + "' at " +
                                         formatSi(position, "m") + ", but " + placed->second->label() +
                                         " at " + placed->second->file + ":" +
                                         std::to_string(placed->second->line) + " puts it at " +
                                         formatSi(race.position_m, "m") +
                                         "; expected one axial position per race (a race lies in "
                                         "one plane)");
  }

  /// Builds the flexible rotor's mesh from its sections, disks and the
  /// positions of the elements attached to it, and makes one station per
  /// mesh node, so that everything downstream keyed by station names works
  /// for a flexible rotor unchanged.
  void meshFlexibleRotor(ModelDescription& model) const {
    const RotorDescription& rotor = model.rotors.front();
    const ElementValues rotor_values(*rotor_element_);
    for (const auto& element : flat_.elements) {
      if (element.schema->lumped_rotor_part)
        throw ModelError(element.file, element.line,
                         element.label() + " is part of a lumped rotor, but the model has the "
                         "flexible <rotor name=\"" + rotor.name + "\"> at " + rotor_element_->file +
                         ":" + std::to_string(rotor_element_->line) +
                         "; expected either lumped <station>s and <shaft>s or one flexible "
                         "<rotor>, not both");
    }
    if (rotor.sections.empty())
      throw rotor_values.error("name", "has no <section>; expected at least one <section rotor=\"" +
                                           rotor.name + "\" length=... outer_diameter=... material=...>");
    for (std::size_t d = 0; d < rotor.disks.size(); ++d)
      checkOnRotor(ElementValues(*disk_elements_[d]), rotor.disks[d].position_m, rotor);

    std::vector<double> positions;
    for (const auto& element : flat_.elements) {
      // A displacement trigger watches a point on the rotor.
      if (element.schema->name == "failure" && ElementValues(element).has("position")) {
        const ElementValues failure(element);
        checkOnRotor(failure, failure.number("position"), rotor);
        positions.push_back(failure.number("position"));
      }
      if (!element.schema->attachable()) continue;
      const std::optional<double> position = attachmentPosition(ElementValues(element), model);
      if (position) positions.push_back(*position);
      // A controlled AMB's sensor is a second point on the rotor.
      if (element.schema->name == "controlled_magnetic_bearing" &&
          ElementValues(element).has("sensor_position")) {
        const ElementValues amb(element);
        checkOnRotor(amb, amb.number("sensor_position"), rotor);
        positions.push_back(amb.number("sensor_position"));
      }
    }

    // Bound the mesh before building it: the fewest elements the sections
    // and max_element_length need (attachment nodes only add to it).
    double fewest = 0;
    for (const auto& section : rotor.sections)
      fewest += std::max(static_cast<double>(section.min_elements),
                         rotor.max_element_length_m > 0
                             ? std::ceil(section.length_m / rotor.max_element_length_m - 1e-9)
                             : 1.0);
    const auto too_many = [&](double count, const std::string& qualifier) {
      return rotor_values.error(
          "max_element_length",
          "gives a mesh of " + qualifier +
              (count < 1e15 ? std::to_string(static_cast<long long>(count)) : formatSi(count, "")) +
              " beam elements (length " +
              formatSi(rotor.length_m(), "m") + ", max_element_length " +
              formatSi(rotor.max_element_length_m, "m") + "); expected at most " +
              std::to_string(kMaxRotorElements) +
              " elements; raise max_element_length or lower the sections' elements");
    };
    if (fewest > kMaxRotorElements) throw too_many(fewest, "at least ");

    RotorMesh mesh;
    try {
      mesh = buildRotorMesh(rotor, model.materials, positions);
    } catch (const std::invalid_argument& problem) {
      // The reader has checked materials and positions; this is a safety net.
      throw rotor_values.error("name", std::string("cannot be meshed: ") + problem.what() +
                                           "; expected sections of known materials and every "
                                           "position on the rotor");
    }
    if (mesh.elements.size() > static_cast<std::size_t>(kMaxRotorElements))
      throw too_many(static_cast<double>(mesh.elements.size()), "");

    const std::size_t count = mesh.nodes.size();
    for (std::size_t k = 0; k < count; ++k) {
      const RotorNodeMesh& node = mesh.nodes[k];
      const NodeInertia inertia = mesh.lumpedInertia(static_cast<int>(k), rotor);
      StationDescription station;
      station.name = nodeStationName(rotor.name, k, count);
      station.rotor = rotor.name;
      station.position_m = node.position_m;
      station.mass_kg = inertia.mass_kg;
      station.polar_inertia_kg_m2 = inertia.polar_inertia_kg_m2;
      station.shaft_radius_m = node.outer_radius_m;
      station.initial_spin_rad_s = rotor.initial_spin_rad_s;
      // The resultant of the node's disk unbalances as an eccentricity of
      // the node's whole mass, at its angle from the node body's x axis.
      const NodeUnbalance unbalance = mesh.resultantUnbalance(static_cast<int>(k), rotor);
      station.unbalance_eccentricity_m = unbalance.unbalance_kg_m / inertia.mass_kg;
      station.unbalance_phase_rad = unbalance.phase_rad;
      station.source_line = rotor.source_line;
      if (!std::isnormal(station.mass_kg) || !std::isfinite(station.polar_inertia_kg_m2) ||
          !std::isfinite(station.unbalance_eccentricity_m))
        throw rotor_values.error("name", "has node " + station.name + " at " + formatSi(node.position_m, "m") +
                                             " with a mass of " + formatSi(station.mass_kg, "kg") +
                                             "; expected a finite mass > 0 (check the units of the "
                                             "sections' diameters and the materials' densities)");
      if (const auto taken = kind_of_name_.find(station.name); taken != kind_of_name_.end()) {
        const RawElement& element = namedElement(station.name);
        throw ElementValues(element).error(
            "name", "has the name of node " + std::to_string(k) + " of <rotor name=\"" + rotor.name +
                        "\">, whose " + std::to_string(count) + " nodes are " +
                        nodeStationName(rotor.name, 0, count) + " to " +
                        nodeStationName(rotor.name, count - 1, count) + "; expected another name");
      }
      model.stations.push_back(station);
    }
    model.rotor_meshes.push_back(std::move(mesh));
  }

  const RawElement& namedElement(const std::string& name) const {
    for (const auto& element : flat_.elements)
      if (element.schema->named && element.find("name") && element.name() == name) return element;
    throw std::logic_error("rotordrop reader: no element named " + name);
  }

  ShaftCouplingDescription readShaft(const ElementValues& values) const {
    ShaftCouplingDescription shaft;
    shaft.stations = values.names("stations");
    for (std::size_t i = 0; i < shaft.stations.size(); ++i) {
      reference(values, "stations", {"station"}, "station", shaft.stations[i]);
      for (std::size_t j = 0; j < i; ++j)
        if (shaft.stations[j] == shaft.stations[i])
          throw values.error("stations", "attribute 'stations' lists station '" + shaft.stations[i] +
                                             "' twice; expected each station at most once");
    }
    if (shaft.stations.size() < 2)
      throw values.error("stations", "attribute 'stations' lists only one station; expected at "
                                     "least two stations to couple");
    convertValues(values, shaft);
    return shaft;
  }

  ControlledMagneticBearingDescription readControlledMagnetic(const ElementValues& values,
                                                              const ModelDescription& model) const {
    ControlledMagneticBearingDescription amb;
    resolveReferences(values, amb, model);
    amb.sensor_station = amb.station;
    if (values.has("sensor_position")) {
      if (!model.hasFlexibleRotor())
        throw values.error("sensor_position",
                           "attribute 'sensor_position' is given on a lumped rotor; expected it "
                           "only with rotor= and position= on a flexible <rotor> (a lumped "
                           "station senses where it acts)");
      const RotorDescription& rotor = model.rotors.front();
      const int node = model.rotor_meshes.front().nodeAt(
          std::clamp(values.number("sensor_position"), 0.0, rotor.length_m()));
      if (node < 0) throw std::logic_error("rotordrop reader: no mesh node at a sensor position");
      amb.sensor_station = model.stations.at(static_cast<std::size_t>(node)).name;
    }
    convertValues(values, amb);
    readAmbController(values, amb);

    // Exactly one form of the magnet per law; a value the law derives is
    // not also accepted as input (it could disagree).
    const bool linearised = amb.law == AmbForceLaw::Linearised;
    const std::string law = keyword(amb.law);
    const std::vector<std::string> given = linearised
        ? std::vector<std::string>{"current_stiffness", "position_stiffness"}
        : std::vector<std::string>{"magnet_constant", "air_gap"};
    const std::vector<std::string> derived = linearised
        ? std::vector<std::string>{"magnet_constant", "air_gap"}
        : std::vector<std::string>{"current_stiffness", "position_stiffness"};
    for (const auto& attribute : given)
      if (!values.has(attribute))
        throw values.error(attribute, "is missing attribute '" + attribute + "' (required with law=\"" +
                                          law + "\"); expected " +
                                          (linearised ? "current_stiffness, position_stiffness and "
                                                        "bias_current (ki, ks, i0)"
                                                      : "magnet_constant, air_gap and bias_current "
                                                        "(k_m, g0, i0)"));
    for (const auto& attribute : derived)
      if (values.has(attribute))
        throw values.error(attribute, "attribute '" + attribute + "' is given with law=\"" + law +
                                          "\", which derives it; expected " +
                                          (linearised ? "ki, ks, i0 (the air gap is i0 ki / ks)"
                                                      : "k_m, g0, i0 (ki = 4 k_m i0 / g0^2, ks = "
                                                        "4 k_m i0^2 / g0^3)"));
    const double i0 = amb.bias_current_A;
    if (linearised) {
      amb.current_stiffness_N_A = values.number("current_stiffness");
      amb.position_stiffness_N_m = values.number("position_stiffness");
      // ki / ks = g0 / i0 for the magnet pair that linearises to ki, ks.
      amb.air_gap_m = i0 * amb.current_stiffness_N_A / amb.position_stiffness_N_m;
      amb.magnet_constant_N_m2_A2 =
          amb.current_stiffness_N_A * amb.air_gap_m * amb.air_gap_m / (4 * i0);
    } else {
      amb.magnet_constant_N_m2_A2 = values.number("magnet_constant");
      amb.air_gap_m = values.number("air_gap");
      const double g0 = amb.air_gap_m;
      amb.current_stiffness_N_A = 4 * amb.magnet_constant_N_m2_A2 * i0 / (g0 * g0);
      amb.position_stiffness_N_m = 4 * amb.magnet_constant_N_m2_A2 * i0 * i0 / (g0 * g0 * g0);
    }
    amb.current_limit_A = values.has("current_limit") ? values.number("current_limit") : i0;
    const WrittenValues written(values);
    written.require(checkControlledMagneticBearing(amb, written));
    return amb;
  }

  /// The controller's own attributes and no other's: the PID's gains, or a
  /// transfer function's coefficients (a_n != 0, proper, at most
  /// kMaxTransferFunctionOrder, no common factor s).
  void readAmbController(const ElementValues& values, ControlledMagneticBearingDescription& amb) const {
    const std::string controller = keyword(amb.controller);
    auto reject = [&](const std::string& attribute, const std::string& belongs_to) {
      if (values.has(attribute))
        throw values.error(attribute, "attribute '" + attribute + "' is given with controller=\"" +
                                          controller + "\"; expected it only with controller=\"" +
                                          belongs_to + "\"");
    };
    if (amb.controller == AmbController::Pid) {
      reject("numerator", "transfer_function");
      reject("denominator", "transfer_function");
      if (!values.has("proportional_gain"))
        throw values.error("proportional_gain",
                           "is missing attribute 'proportional_gain' (required with "
                           "controller=\"pid\"); expected kp in A/m");
      amb.proportional_gain_A_m = values.number("proportional_gain");
      return;
    }
    for (const char* attribute : {"proportional_gain", "integral_gain", "derivative_gain"})
      reject(attribute, "pid");
    for (const char* attribute : {"numerator", "denominator"})
      if (!values.has(attribute))
        throw values.error(attribute, "is missing attribute '" + std::string(attribute) +
                                          "' (required with controller=\"transfer_function\"); "
                                          "expected the coefficients of C(s), highest power of s "
                                          "first");
    // Their form is checked with the rest of the bearing
    // (checkControlledMagneticBearing).
    amb.numerator = coefficients(values, "numerator");
    amb.denominator = coefficients(values, "denominator");
  }

  /// A list of plain numbers (SI, no unit suffix: the coefficients differ
  /// in dimension), at least one.
  static std::vector<double> coefficients(const ElementValues& values, const std::string& name) {
    const std::vector<std::string> words = splitWhitespace(values.text(name));
    if (words.empty())
      throw values.error(name, "attribute '" + name + "' is empty; expected whitespace-separated "
                                                      "numbers, highest power of s first");
    std::vector<double> out;
    for (const auto& word : words) {
      try {
        out.push_back(parseQuantity(word, QuantityKind::Dimensionless).value_si);
      } catch (const QuantityError& problem) {
        throw values.error(name, "attribute '" + name + "' has '" + word + "': " + problem.what() +
                                     " (coefficients are plain SI numbers)");
      }
    }
    return out;
  }

  RingContactDescription readRingContact(const ElementValues& values,
                                         const ModelDescription& model) const {
    RingContactDescription contact;
    resolveReferences(values, contact, model);
    if (!contact.race.empty() && !contact.housing.empty())
      throw values.error("housing", "attribute 'housing' is given for a ring formed by race '" +
                                        contact.race + "'; expected housing only for a ring fixed "
                                        "in a housing (no race): a race is carried by its "
                                        "<race_support>'s housing");
    convertValues(values, contact);

    const bool linear = contact.normal_law == NormalForceLaw::LinearSpringDamper;
    contact.hertz_exponent = values.has("exponent") ? values.number("exponent") : linear ? 1.0 : 1.5;
    if (contact.friction_law != FrictionLaw::None) {
      for (const char* coefficient : {"static_friction", "kinetic_friction"})
        if (!values.has(coefficient))
          throw values.error(coefficient, std::string("is missing attribute '") + coefficient +
                                              "' (required unless friction=\"none\"); expected a "
                                              "friction coefficient " +
                                              values.rangeText(coefficient));
    }
    if (values.has("static_friction"))
      contact.static_friction = values.number("static_friction");
    if (values.has("kinetic_friction"))
      contact.kinetic_friction = values.number("kinetic_friction");
    const WrittenValues written(values);
    written.require(checkRingContact(contact, written));
    return contact;
  }

  RaceSupportDescription readRaceSupport(const ElementValues& values,
                                         const ModelDescription& model) const {
    RaceSupportDescription support;
    convertBound(values, support, model);
    if (values.has("drag_radius")) {
      support.drag_radius_m = values.number("drag_radius");
    } else {
      const auto contact = std::find_if(model.ring_contacts.begin(), model.ring_contacts.end(),
                                        [&](const RingContactDescription& c) { return c.race == support.race; });
      if (contact != model.ring_contacts.end()) support.drag_radius_m = model.ringRadius(*contact);
    }
    // The housing stop's clearance (0 without a stop); checkRaceSupport
    // checks it with the stiffness.
    if (values.has("stop_clearance")) support.stop_clearance_m = values.number("stop_clearance");
    const WrittenValues written(values, {{"drag_radius", "<ring_contact> on race '" + support.race + "'"}});
    written.require(checkRaceSupport(support, written));
    return support;
  }

  DriveDescription readDrive(const ElementValues& values, const ModelDescription& model) const {
    DriveDescription drive;
    convertBound(values, drive, model);
    drive.end_torque_N_m = values.has("end_torque") ? values.number("end_torque") : drive.torque_N_m;
    const WrittenValues written(values);
    written.require(checkDrive(drive, written));
    return drive;
  }

  BallBearingDescription readBallBearing(const ElementValues& values,
                                         const ModelDescription& model) const {
    BallBearingDescription bearing;
    convertBound(values, bearing, model);
    const double balls = values.number("balls");
    if (balls != std::floor(balls))
      throw values.error("balls", "attribute 'balls' is " + values.quantity("balls").as_written +
                                      "; expected a whole number of balls " +
                                      values.rangeText("balls"));
    bearing.ball_count = static_cast<int>(balls);
    if (values.has("bore_diameter")) {
      bearing.bore_diameter_m = values.number("bore_diameter");
    } else {
      const auto contact = std::find_if(model.ring_contacts.begin(), model.ring_contacts.end(),
                                        [&](const RingContactDescription& c) { return c.race == bearing.race; });
      if (contact != model.ring_contacts.end()) bearing.bore_diameter_m = 2 * model.ringRadius(*contact);
    }
    const WrittenValues written(values, {{"bore_diameter", "<ring_contact> on race '" + bearing.race + "'"}});
    written.require(checkBallBearing(bearing, written));
    if (values.has("outer_race")) readOuterRace(values, model, bearing);
    return bearing;
  }

  /// A ball bearing's outer race body: a race of its own, carried by a
  /// race_support whose torsional law holds its spin, and nothing else.
  void readOuterRace(const ElementValues& values, const ModelDescription& model,
                     BallBearingDescription& bearing) const {
    const std::string& outer = bearing.outer_race;
    if (outer == bearing.race)
      throw values.error("outer_race", "attribute 'outer_race' names race '" + outer +
                                           "', the bearing's own (inner) race; expected another "
                                           "<race>, the body of the outer race");
    if (values.has("housing"))
      throw values.error("housing", "attribute 'housing' names '" + trim(values.text("housing")) +
                                        "' but the bearing has an outer_race; expected no housing "
                                        "(the outer race's <race_support> names the housing it "
                                        "sits in)");
    const auto support = std::find_if(model.race_supports.begin(), model.race_supports.end(),
                                      [&](const RaceSupportDescription& s) { return s.race == outer; });
    if (support == model.race_supports.end())
      throw values.error("outer_race", "attribute 'outer_race' names race '" + outer +
                                           "', which no <race_support> carries; expected a "
                                           "<race_support race=\"" + outer +
                                           "\" .../> (the tolerance ring or damper that holds "
                                           "the outer race in the housing)");
    if (!(support->torsional_damping_N_m_s_rad > 0) && !(support->drag_coefficient > 0))
      throw values.error("outer_race",
                         "attribute 'outer_race' names race '" + outer + "', whose <race_support> '" +
                             support->name + "' has neither torsional_damping nor drag_coefficient, "
                             "so nothing holds the outer race's spin and the bearing's friction "
                             "would spin it up with the inner race; expected torsional_damping > 0 "
                             "on that support (the tolerance ring's grip: the outer race creeps "
                             "at friction torque / torsional_damping)");
    for (const auto& contact : model.ring_contacts)
      if (contact.race == outer)
        throw values.error("outer_race", "attribute 'outer_race' names race '" + outer +
                                             "', which <ring_contact> '" + contact.name +
                                             "' uses as its ring; expected an outer race that no "
                                             "journal touches (the journal touches the inner race)");
    for (const auto& other : model.ball_bearings)
      if (other.outer_race == outer)
        throw values.error("outer_race", "attribute 'outer_race' names race '" + outer +
                                             "', already the outer race of <ball_bearing> '" +
                                             other.name + "'; expected one bearing per outer race");
  }

  /// A flexible rotor's outer race lies in its inner race's plane.
  static void placeOuterRace(ModelDescription& model) {
    const BallBearingDescription& bearing = model.ball_bearings.back();
    if (bearing.outer_race.empty()) return;
    model.races.at(static_cast<std::size_t>(model.raceIndex(bearing.outer_race))).position_m =
        model.races.at(static_cast<std::size_t>(model.raceIndex(bearing.race))).position_m;
  }

  /// A race is carried by exactly one <race_support> or <ball_bearing>.
  void checkRaceCarriers() const {
    std::map<std::string, const RawElement*> carrier_of;
    for (const auto& element : flat_.elements) {
      const std::string& tag = element.schema->name;
      if (tag != "race_support" && tag != "ball_bearing") continue;
      const ElementValues values(element);
      const std::string race = trim(values.text("race"));
      const auto [first, inserted] = carrier_of.emplace(race, &element);
      if (!inserted)
        throw values.error("race", "attribute 'race' names race '" + race + "', which " +
                                       first->second->label() + " at line " +
                                       std::to_string(first->second->line) +
                                       " already carries; expected one <race_support> or one "
                                       "<ball_bearing> per race");
    }
  }

  FailureEvent readFailure(const ElementValues& values, const ModelDescription& model) const {
    static const std::vector<std::string> force_elements = [] {
      std::vector<std::string> tags;
      for (const auto& element : modelSchema())
        if (element.can_fail) tags.push_back(element.name);
      return tags;
    }();
    FailureEvent failure;
    convertBound(values, failure, model);
    // The time's range first, as when it was the only form.
    if (values.has("time")) failure.time_s = values.number("time");
    failure.elements = values.names("elements");
    for (const auto& name : failure.elements) reference(values, "elements", force_elements, "force element", name);
    checkFailureMode(values, failure);
    readFailureTrigger(values, model, failure);
    const WrittenValues written(values);
    written.require(checkFailure(failure, written));
    return failure;
  }

  /// The fault modes and one-axis failures are the controlled AMB's; each
  /// mode takes its own parameters and no other's.
  void checkFailureMode(const ElementValues& values, FailureEvent& failure) const {
    const bool partial = failure.mode != FailureMode::PowerLoss || failure.axis != FailureAxis::Both;
    for (const auto& name : failure.elements) {
      const std::string& tag = kind_of_name_.at(name);
      if (partial && tag != "controlled_magnetic_bearing") {
        const std::string attribute = failure.mode != FailureMode::PowerLoss ? "mode" : "axis";
        throw values.error(attribute, "attribute '" + attribute + "' is '" +
                                          trim(values.text(attribute)) + "' and names '" + name +
                                          "', which is a <" + tag +
                                          ">; expected only controlled_magnetic_bearing elements "
                                          "with a mode other than power_loss or an axis other "
                                          "than both (every other element fails whole)");
      }
    }
    const std::string mode = keyword(failure.mode);
    auto reject = [&](const std::string& attribute, const std::string& belongs_to) {
      if (values.has(attribute))
        throw values.error(attribute, "attribute '" + attribute + "' is given with mode=\"" + mode +
                                          "\"; expected it only with mode=\"" + belongs_to + "\"");
    };
    if (failure.mode != FailureMode::Sensor) {
      reject("sensor_gain", "sensor");
      reject("sensor_offset", "sensor");
    }
    if (failure.mode != FailureMode::Amplifier) reject("current_limit", "amplifier");
    if (failure.mode == FailureMode::Sensor) {
      if (values.has("sensor_gain")) failure.sensor_gain = values.number("sensor_gain");
      if (values.has("sensor_offset")) failure.sensor_offset_m = values.number("sensor_offset");
    }
    if (failure.mode == FailureMode::Amplifier) {
      if (!values.has("current_limit"))
        throw values.error("current_limit",
                           "is missing attribute 'current_limit' (required with mode=\"amplifier\"); "
                           "expected the amplifier's saturation of |ic| in A (0: no control current)");
      failure.current_limit_A = values.number("current_limit");
    }
  }

  /// Exactly one of time= and trigger=, and with a trigger the attributes
  /// that trigger uses and no others. The channel is checked once the whole
  /// model is read (checkFailureChannels).
  void readFailureTrigger(const ElementValues& values, const ModelDescription& model,
                          FailureEvent& failure) const {
    const std::string forms = "expected either time= (a scheduled failure) or trigger=\"displacement\" "
                              "or trigger=\"channel\" with above= (a triggered one)";
    const char* trigger_only[] = {"station", "rotor", "position", "housing", "channel", "above", "delay"};
    if (!failure.triggered()) {
      if (!values.has("time"))
        throw values.error("time", "is missing attribute 'time' (or a trigger); " + forms);
      failure.time_s = values.number("time");
      for (const char* attribute : trigger_only)
        if (values.has(attribute))
          throw values.error(attribute, std::string("has attribute '") + attribute +
                                            "' but no trigger; '" + attribute +
                                            "' belongs to a triggered failure (trigger=\"displacement\" or "
                                            "\"channel\")");
      return;
    }
    const std::string trigger = keyword(failure.trigger);
    if (values.has("time"))
      throw values.error("time", "has both time= and trigger=\"" + trigger + "\"; " + forms + ", not both");
    failure.time_s = std::numeric_limits<double>::quiet_NaN();
    if (!values.has("above"))
      throw values.error("trigger", "has trigger=\"" + trigger + "\" but no above=; expected above=, the "
                                    "level at which the failure is triggered");
    failure.threshold = values.number("above");
    const auto notWith = [&](const char* attribute) {
      if (values.has(attribute))
        throw values.error(attribute, std::string("has attribute '") + attribute + "', which trigger=\"" +
                                          trigger + "\" does not use");
    };
    if (failure.trigger == FailureTrigger::Displacement) {
      notWith("channel");
      failure.station = attachedStation(values, model, {"station"}, "station", "station");
      if (values.has("housing")) {
        failure.housing = trim(values.text("housing"));
        reference(values, "housing", {"housing"}, "housing", failure.housing);
      }
    } else {
      for (const char* attribute : {"station", "rotor", "position", "housing"}) notWith(attribute);
      if (!values.has("channel"))
        throw values.error("trigger", "has trigger=\"channel\" but no channel=; expected channel=, an "
                                      "output channel's name element.quantity (e.g. amb1.force_x)");
      failure.channel = trim(values.text("channel"));
    }
  }

  /// A channel trigger names a channel the model outputs
  /// (modelOutputChannels, the list both engines fill).
  void checkFailureChannels(const ModelDescription& model) const {
    std::vector<std::string> columns;
    for (const auto& channel : modelOutputChannels(model)) columns.push_back(channel.column());
    for (std::size_t f = 0; f < model.failures.size(); ++f) {
      const FailureEvent& failure = model.failures[f];
      if (failure.trigger != FailureTrigger::Channel) continue;
      if (std::find(columns.begin(), columns.end(), failure.channel) != columns.end()) continue;
      throw ElementValues(*failure_elements_.at(f))
          .error("channel", "attribute 'channel' names unknown output channel '" + failure.channel +
                                "'; expected one of the model's channels (" +
                                (columns.empty() ? std::string("none") : joined(columns)) + ")");
    }
  }

  static SimulationSettings readSimulation(const ElementValues& values) {
    SimulationSettings simulation;
    convertValues(values, simulation);
    const WrittenValues written(values);
    written.require(checkSimulation(simulation, written));
    return simulation;
  }

  /// Refuses a run whose output would not fit in memory, before any engine
  /// reserves it. Both engines store end_time / output_interval + 1 samples
  /// (one more when end_time is off the grid).
  void checkOutputSize(const ModelDescription& model, const std::string& source_file) const {
    const SimulationSettings& simulation = model.simulation;
    const double samples = std::ceil(simulation.end_time_s / simulation.output_interval_s - 1e-9) + 1;
    const double sample_bytes = outputSampleBytes(model.stations.size(), model.races.size(),
                                                  model.ring_contacts.size(),
                                                  modelOutputChannelCount(model) +
                                                      modelEnergyChannelCount(model));
    const double bytes = samples * sample_bytes;
    if (samples <= kMaxOutputSamples && bytes <= kMaxOutputBytes) return;

    const RawElement* element = nullptr;
    for (const auto& candidate : flat_.elements)
      if (candidate.schema->name == "simulation") element = &candidate;
    const std::string settings = "end_time " + formatSi(simulation.end_time_s, "s") +
                                 " with output_interval " +
                                 formatSi(simulation.output_interval_s, "s") + " gives " +
                                 formatSi(samples, "") + " output samples";
    const std::string remedy = "; raise output_interval or lower end_time";
    std::string message;
    if (samples > kMaxOutputSamples) {
      message = settings + "; expected at most " + formatSi(kMaxOutputSamples, "") + " samples" + remedy;
    } else {
      message = settings + " of about " + formatSi(sample_bytes, "bytes") + " each (stations " +
                std::to_string(model.stations.size()) + ", races " +
                std::to_string(model.races.size()) + ", ring contacts " +
                std::to_string(model.ring_contacts.size()) + "), " +
                formatSi(bytes / kGiB, "GiB") + "; expected at most " +
                formatSi(kMaxOutputBytes / kGiB, "GiB") + " of output" + remedy;
    }
    if (!element)
      throw ModelError(source_file, 0, "the default <simulation> " + message);
    const ElementValues values(*element);
    throw values.error(element->find("output_interval") ? "output_interval" : "end_time", message);
  }

  /// checkBeamMoments at the line of <simulation beam_moments> (or of the
  /// <set> that switched it on).
  void requireBeamElements(const ModelDescription& model, const std::string& source_file) const {
    const std::optional<DescriptionProblem> problem = checkBeamMoments(model);
    if (!problem) return;
    for (const auto& element : flat_.elements)
      if (element.schema->name == "simulation") WrittenValues(ElementValues(element)).require(problem);
    throw ModelError(source_file, 0,
                     "the default <simulation> attribute '" + problem->attribute + "' " + problem->message);
  }

  const FlatModel& flat_;
  std::map<std::string, std::string> kind_of_name_;  // element name -> element tag
  // The flexible rotor's elements, for messages located at them.
  const RawElement* rotor_element_ = nullptr;
  std::vector<const RawElement*> disk_elements_;
  // Each <failure>, in the order of model.failures.
  std::vector<const RawElement*> failure_elements_;
  // Race name -> the ring contact of the flexible rotor that placed it.
  std::map<std::string, const RawElement*> race_placed_by_;
};

ModelDescription resolveAndConvert(FlatModel& flat, const std::string& source_file,
                                   const std::vector<ParameterOverride>& overrides) {
  Resolver resolver(flat);
  resolver.indexElements();
  for (const auto& set : flat.sets) resolver.applySet(set);
  for (const auto& override_value : overrides)
    resolver.applySet({override_value.path, override_value.value, kCommandLine, 0});
  resolver.checkAllRequired();
  return Converter(flat).convert(source_file);
}

}  // namespace

ParameterOverride parseParameterOverride(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw OverrideSyntaxError("--set '" + text +
                              "' has no '='; expected path=value, e.g. aux1.stiffness=5e7");
  ParameterOverride result{trim(text.substr(0, equals)), trim(text.substr(equals + 1))};
  const auto dot = result.path.find('.');
  if (result.path.empty() || dot == std::string::npos || dot == 0 || dot + 1 == result.path.size())
    throw OverrideSyntaxError("--set '" + text + "' has path '" + result.path +
                              "'; expected element.attribute, e.g. aux1.stiffness or "
                              "simulation.end_time");
  if (result.value.empty())
    throw OverrideSyntaxError("--set '" + text + "' has an empty value; expected path=value");
  return result;
}

ModelDescription readModelFile(const std::string& path,
                               const std::vector<ParameterOverride>& overrides) {
  FlatModel flat;
  Loader(flat).loadFile(path, "", 0);
  return resolveAndConvert(flat, path, overrides);
}

ModelDescription readModelString(const std::string& xml, const std::string& source_name,
                                 const std::vector<ParameterOverride>& overrides) {
  FlatModel flat;
  // Not a file: its key cannot collide with a real path, so a string cannot
  // take part in an include cycle except through the files it includes.
  Loader(flat).loadText(xml, source_name, fs::path(), "<string>" + source_name);
  return resolveAndConvert(flat, source_name, overrides);
}

}  // namespace rotordrop
