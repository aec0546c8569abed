// libFuzzer target for the model reader: any input must end in a model or a
// ModelError (or another std::exception), never in a crash, an abort, a leak,
// a hang or a sanitizer report. Built by scripts/run_fuzz.sh with clang.
//
// The reader resolves <include file="..."> of a string model against the
// working directory. So that fuzzing reads no file of the machine, the
// target runs in an empty temporary directory holding only a copy of the
// seed models it was given (ROTORDROP_FUZZ_INCLUDES), and skips inputs whose
// includes are absolute or climb out with "..".

#include <tinyxml2.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace fs = std::filesystem;

namespace {

bool includeStaysInside(const std::string& file) {
  if (file.empty()) return true;  // the directory itself: refused by the reader
  const fs::path path(file);
  if (path.is_absolute()) return false;
  for (const auto& part : path)
    if (part == "..") return false;
  return true;
}

/// Parses as the reader does and looks at every <include> at any depth.
bool includesStayInside(const std::string& xml) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return true;
  const tinyxml2::XMLNode* node = document.FirstChild();
  while (node) {
    if (const auto* element = node->ToElement())
      if (std::string(element->Name()) == "include")
        for (const auto* attribute = element->FirstAttribute(); attribute; attribute = attribute->Next())
          if (!includeStaysInside(attribute->Value())) return false;
    if (node->FirstChild()) {
      node = node->FirstChild();
      continue;
    }
    while (node && !node->NextSibling()) node = node->Parent();
    if (node) node = node->NextSibling();
  }
  return true;
}

/// A libFuzzer dictionary of the format's words, from the schema table and
/// the unit table, so that it cannot go stale.
void writeDictionary(const std::string& path) {
  std::set<std::string> words = {"<rotordrop format=\"1\">", "</rotordrop>", "/>", "<!--", "-->",
                                 "<?xml version=\"1.0\"?>", "=\"", "\"", "e-", "e+", "inf", "nan"};
  for (const auto& element : rotordrop::modelSchema()) {
    words.insert("<" + element.name + " ");
    for (const auto& attribute : element.attributes) {
      words.insert(" " + attribute.name + "=\"");
      for (const auto& choice : attribute.choices) words.insert(choice);
      if (!attribute.default_value.empty()) words.insert(attribute.default_value);
      if (element.named || element.singleton) words.insert(element.name + "." + attribute.name);
    }
  }
  for (const auto& dimension : rotordrop::allQuantityDimensions())
    for (const auto& unit : dimension.units) words.insert(" " + unit.suffix);
  std::ofstream out(path);
  for (const auto& word : words) {
    std::string escaped;
    for (const unsigned char c : word) {
      if (c == '"' || c == '\\') escaped += '\\';
      if (c < 0x20 || c >= 0x7f) {
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02x", c);
        escaped += hex;
      } else {
        escaped += static_cast<char>(c);
      }
    }
    out << '"' << escaped << "\"\n";
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dictionary = std::getenv("ROTORDROP_FUZZ_WRITE_DICT")) {
    writeDictionary(dictionary);
    std::exit(0);
  }
  char pattern[] = "/tmp/rotordrop_fuzz_XXXXXX";
  const char* directory = ::mkdtemp(pattern);
  if (!directory) std::abort();
  // Included files the fuzzer can reach by relative name: base.xml,
  // paper_rig.xml and cases/case.xml (which includes ../paper_rig.xml).
  if (const char* includes = std::getenv("ROTORDROP_FUZZ_INCLUDES")) {
    const fs::path source(includes);
    std::error_code ignored;
    fs::create_directories(fs::path(directory) / "cases", ignored);
    fs::copy_file(source / "paper_rig.xml", fs::path(directory) / "base.xml", ignored);
    fs::copy_file(source / "paper_rig.xml", fs::path(directory) / "paper_rig.xml", ignored);
    fs::copy_file(source / "cases" / "C_journal_lost_Kb1e7_Cb1000.xml",
                  fs::path(directory) / "cases" / "case.xml", ignored);
  }
  if (::chdir(directory) != 0) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!includesStayInside(text)) return -1;  // not added to the corpus
  try {
    rotordrop::readModelString(text, "fuzz.xml");
  } catch (const rotordrop::ModelError&) {
  } catch (const std::exception&) {
  }
  // The same bytes as a --set text.
  try {
    rotordrop::parseParameterOverride(text);
  } catch (const std::exception&) {
  }
  return 0;
}
