// Inputs in tests/model/fuzz/: what the fuzzer (fuzz/model_reader_fuzzer.cpp,
// scripts/run_fuzz.sh) found, and hand-made inputs aimed at the reader's
// limits. Each must end in a model or in a ModelError with the stated
// message, read as the fuzzer reads it: as a string, from an empty working
// directory, so that includes reach nothing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "rotordrop/model/ModelReader.h"

namespace rotordrop {
namespace {

namespace fs = std::filesystem;

const fs::path kInputs = fs::path(ROTORDROP_SOURCE_DIR) / "tests" / "model" / "fuzz";

// File -> a part of the expected ModelError message ("" for an accepted model).
const std::map<std::string, std::string> kExpected = {
    // tinyxml2 refuses nesting deeper than its limit as not well-formed.
    {"deep_nesting.xml", "the XML is not well-formed"},
    // An empty path would otherwise name the working directory.
    {"include_empty.xml", "<include> attribute 'file' is empty"},
    {"include_directory.xml", "<include> file '.' is a directory; expected a regular XML file"},
    // 1e300 / 1e-300 overflows to inf samples.
    {"output_grid_overflow.xml", "output samples; expected at most 5e7 samples"},
    {"long_name_list.xml", ""},
    // The last set wins, and its subnormal gravity is refused.
    {"sets_without_elements.xml", "attribute 'x' is '1e-320', which is a subnormal number"},
};

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

class FuzzRegression : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("rotordrop_fuzz_regression_" + std::to_string(::getpid()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
    previous_ = fs::current_path();
    fs::current_path(directory_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(directory_);
  }
  fs::path directory_, previous_;
};

TEST_F(FuzzRegression, EveryInputHasAnExpectation) {
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(kInputs)) files.insert(entry.path().filename().string());
  for (const auto& file : files) EXPECT_EQ(kExpected.count(file), 1u) << file << " has no expectation here";
  for (const auto& [file, expected] : kExpected) EXPECT_EQ(files.count(file), 1u) << file << " is missing";
}

TEST_F(FuzzRegression, EveryInputEndsInAModelOrTheExpectedModelError) {
  for (const auto& [file, expected] : kExpected) {
    SCOPED_TRACE(file);
    const std::string text = readText(kInputs / file);
    try {
      readModelString(text, file);
      EXPECT_EQ(expected, "") << "accepted";
    } catch (const ModelError& error) {
      EXPECT_NE(expected, "") << error.what();
      EXPECT_NE(error.message().find(expected), std::string::npos) << error.what();
      EXPECT_EQ(std::string(error.what()).rfind(file + ":", 0), 0u) << error.what();
    }
  }
}

}  // namespace
}  // namespace rotordrop
