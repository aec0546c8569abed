// models/rotordrop-model.xsd is generated from the schema table, and every
// shipped model is valid under it (checked with xmllint, as an editor or a
// user's CI would). xmllint and the reader agree on what is wrong.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/ShippedModels.h"
#include "common/TestDirectory.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = ROTORDROP_SOURCE_DIR;
const fs::path kShippedXsd = kSource / "models" / "rotordrop-model.xsd";

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

bool haveXmllint() { return std::system("command -v xmllint >/dev/null 2>&1") == 0; }

#define SKIP_WITHOUT_XMLLINT()                                                             \
  if (!haveXmllint()) GTEST_SKIP() << "xmllint is not installed (Debian: libxml2-utils; " \
                                      "scripts/install_dependencies.sh installs it)"

struct Lint {
  int exit_code = -1;
  std::string output;
};

Lint xmllint(const fs::path& file) {
  const std::string command = "xmllint --noout --schema '" + kShippedXsd.string() + "' '" +
                              file.string() + "' 2>&1";
  Lint lint;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return lint;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) lint.output.append(buffer, n);
  const int status = ::pclose(pipe);
  lint.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return lint;
}

class TempFiles : public ::testing::Test {
 protected:
  void SetUp() override { directory_ = test::freshTestDirectory("rotordrop_xsd_test"); }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = directory_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path directory_;
};

TEST(ModelXsd, TheShippedFileIsTheGeneratorsOutput) {
  const std::string generated = modelXsd();
  if (readText(kShippedXsd) != generated) {
    const fs::path fresh = fs::path(ROTORDROP_BINARY_DIR) / "rotordrop-model.xsd";
    std::ofstream(fresh, std::ios::binary) << generated;
    FAIL() << kShippedXsd << " differs from modelXsd(); after changing the schema table run\n  cp "
           << fresh << " " << kShippedXsd;
  }
}

TEST(ModelXsd, DeclaresEveryElementAndAttributeOfTheTable) {
  const std::string xsd = modelXsd();
  for (const auto& element : modelSchema()) {
    EXPECT_NE(xsd.find("<xs:element name=\"" + element.name + "\">"), std::string::npos) << element.name;
    for (const auto& attribute : element.attributes) {
      const bool declared = xsd.find("<xs:attribute name=\"" + attribute.name + "\"") != std::string::npos;
      // XML Schema itself provides xmlns:xsi and xsi:*; declaring them is an error.
      EXPECT_EQ(declared, !attribute.xml_markup) << element.name << "." << attribute.name;
    }
  }
}

using test::shippedModels;

TEST(ModelXsd, TheShippedModelsAreAllFound) {
  const std::vector<fs::path> models = shippedModels();
  EXPECT_GE(models.size(), 6u);  // paper_rig.xml, the five cases, and any added later
  for (const auto& model : models) EXPECT_NO_THROW(readModelFile(model.string())) << model;
}

TEST(ModelXsd, EveryShippedModelIsValid) {
  SKIP_WITHOUT_XMLLINT();
  for (const auto& model : shippedModels()) {
    const Lint lint = xmllint(model);
    EXPECT_EQ(lint.exit_code, 0) << model << ":\n" << lint.output;
  }
}

// The complete example in docs/model-format.md is a shipped model too.
TEST_F(TempFiles, TheDocumentationsExampleIsValid) {
  SKIP_WITHOUT_XMLLINT();
  const std::string docs = readText(kSource / "docs" / "model-format.md");
  const std::string fence = "```xml\n<?xml";
  const auto start = docs.find(fence);
  ASSERT_NE(start, std::string::npos);
  const auto xml_begin = start + std::string("```xml\n").size();
  const fs::path example = write("example.xml", docs.substr(xml_begin, docs.find("```", xml_begin) - xml_begin));
  const Lint lint = xmllint(example);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
}

const std::string kHead =
    "<?xml version=\"1.0\"?>\n<rotordrop format=\"1\">\n"
    "  <station name=\"A\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n"
    "  <race name=\"R\" mass=\"1\" polar_inertia=\"0.01\"/>\n";
const std::string kTail = "</rotordrop>\n";

struct Probe {
  const char* what;
  const char* line;
};

// Each of these is wrong for the reader, and xmllint must flag it too.
const Probe kInvalid[] = {
    {"a misspelt attribute", "<station name=\"C\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\" mas=\"2\"/>"},
    {"an unknown element", "<bearing name=\"x\"/>"},
    {"a missing required attribute", "<race name=\"C\" polar_inertia=\"0.1\"/>"},
    {"a unit of the wrong kind", "<station name=\"C\" mass=\"5 mm\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>"},
    {"not a number", "<race name=\"C\" mass=\"heavy\" polar_inertia=\"0.1\"/>"},
    {"inf", "<race name=\"C\" mass=\"inf\" polar_inertia=\"0.1\"/>"},
    {"a negative mass", "<race name=\"C\" mass=\"-1 kg\" polar_inertia=\"0.1\"/>"},
    {"a zero clearance", "<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"0.0 mm\" stiffness=\"1e9\" friction=\"none\"/>"},
    {"a negative damping", "<magnetic_bearing name=\"m\" station=\"A\" stiffness=\"1\" damping=\"-5\"/>"},
    {"an accuracy of 1", "<simulation accuracy=\"1\"/>"},
    {"a friction coefficient above 2", "<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" stiffness=\"1e9\" static_friction=\"3\" kinetic_friction=\"0.1\"/>"},
    {"a unit on a contact stiffness", "<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" stiffness=\"1e9 N/m\" friction=\"none\"/>"},
    {"an unknown choice", "<simulation integrator=\"euler\"/>"},
    {"an invalid name", "<race name=\"C 1\" mass=\"1\" polar_inertia=\"0.1\"/>"},
    {"a duplicate name", "<race name=\"A\" mass=\"1\" polar_inertia=\"0.1\"/>"},
    {"a child element", "<gravity><x/></gravity>"},
    {"text in an element", "<gravity>heavy</gravity>"},
    {"a set without value", "<set path=\"A.mass\"/>"},
    {"an include without file", "<include/>"},
    {"a Poisson's ratio of 0.5", "<material name=\"m\" youngs_modulus=\"211 GPa\" poisson_ratio=\"0.5\" density=\"7810\"/>"},
    {"a modulus in kg", "<material name=\"m\" youngs_modulus=\"211 kg\" poisson_ratio=\"0.3\" density=\"7810\"/>"},
    {"a section of zero length", "<section rotor=\"A\" length=\"0 mm\" outer_diameter=\"50 mm\" material=\"A\"/>"},
    {"an unknown mass discretisation", "<rotor name=\"r\" mass=\"diagonal\"/>"},
};

TEST_F(TempFiles, XmllintAndTheReaderFlagTheSameMistakes) {
  SKIP_WITHOUT_XMLLINT();
  int index = 0;
  for (const Probe& probe : kInvalid) {
    const fs::path file = write("invalid" + std::to_string(index++) + ".xml", kHead + "  " + probe.line + "\n" + kTail);
    const Lint lint = xmllint(file);
    EXPECT_NE(lint.exit_code, 0) << probe.what << " passes xmllint:\n" << lint.output;
    EXPECT_NE(lint.output.find(file.string() + ":5"), std::string::npos)
        << probe.what << ": xmllint does not point at line 5:\n" << lint.output;
    EXPECT_THROW(readModelFile(file.string()), ModelError) << probe.what;
  }
}

TEST_F(TempFiles, XmllintFlagsAWrongRoot) {
  SKIP_WITHOUT_XMLLINT();
  // An included file must be a complete model, not a bare element.
  const fs::path bare = write("bare.xml", "<station name=\"A\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n");
  EXPECT_NE(xmllint(bare).exit_code, 0);
  const fs::path version = write("version.xml", "<rotordrop format=\"2\"/>\n");
  EXPECT_NE(xmllint(version).exit_code, 0);
}

// The XSD must not be stricter than the reader on what the format allows.
const char* const kValid[] = {
    "<station name=\"C\" mass=\"+3\" polar_inertia=\".5 kg*m^2\" shaft_radius=\"63.5mm\" "
    "unbalance=\" 2 \u00b5m \" spin=\"-22000 rpm\"/>",
    "<station name=\"_c-2\" mass=\"1E3 g\" polar_inertia=\"1.\" shaft_radius=\"1e-2 m\" unbalance=\"0\" spin=\"5 Hz\"/>",
    "<shaft name=\"s\" stations=\"  A\tC  \" bending_stiffness=\"1e7 N/um\" torsional_stiffness=\"0 N*m/rad\"/>",
    "<magnetic_bearing name=\"m\" station=\" A \" stiffness=\"1.75e7\" damping=\"1e3 Ns/m\"/>",
    "<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"250 \u03bcm\" stiffness=\"1e10\" law=\" hertz \" "
    "exponent=\"1.5\" friction=\"stribeck\" static_friction=\"0.3\" kinetic_friction=\"0.1\" stribeck_velocity=\"5 mm/s\"/>",
    "<fluid_film_bearing name=\"f\" station=\"A\" kxx=\"0\" kxy=\"-2.31e6\" kyx=\"13.86e6\" kyy=\"2.17e9\" "
    "cxx=\"803e3\" cxy=\"-2276 N.s/m\" cyx=\"-210\" cyy=\"0\"/>",
    "<race_support name=\"rs\" race=\"R\" stiffness=\"20 N/mm\" drag_coefficient=\"0.0015\" drag_radius=\"40 mm\"/>",
    "<failure time=\"100 ms\" elements=\"m\"/>",
    "<perturbation time=\"0\" body=\"R\" dx=\"-1 um\"/>",
    "<simulation end_time=\"50 ms\" output_interval=\"10 us\" integrator=\"rk4\" accuracy=\"1e-8\" step=\"1 \u00b5s\"/>",
    "<gravity x=\"-9.81 m/s^2\" y=\"0\"/>",
    "<set path=\"A.mass\" value=\"2 kg\"/>",
    // A material no rotor uses is not wrong.
    "<material name=\"steel\" youngs_modulus=\"211e9 N/m^2\" shear_modulus=\"81 GPa\" density=\"7.81 g/cm^3\" "
    "stiffness_damping=\"0 s\"/>",
};

TEST_F(TempFiles, WhatTheReaderAcceptsXmllintAccepts) {
  SKIP_WITHOUT_XMLLINT();
  std::string body;
  for (const char* line : kValid) body += std::string("  ") + line + "\n";
  // The magnetic bearing the failure names is among the lines.
  const fs::path file = write("valid.xml", kHead + body + kTail);
  EXPECT_NO_THROW(readModelFile(file.string()));
  const Lint lint = xmllint(file);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
}

// The flexible rotor example of docs/model-format.md.
TEST_F(TempFiles, TheDocumentationsFlexibleRotorExampleIsValid) {
  SKIP_WITHOUT_XMLLINT();
  const std::string docs = readText(kSource / "docs" / "model-format.md");
  const std::string fence = "```xml\n<!-- flexible rotor example -->\n";
  const auto start = docs.find(fence);
  ASSERT_NE(start, std::string::npos);
  const auto xml_begin = start + std::string("```xml\n").size();
  const fs::path example =
      write("flexible.xml", docs.substr(xml_begin, docs.find("```", xml_begin) - xml_begin));
  EXPECT_NO_THROW(readModelFile(example.string()));
  const Lint lint = xmllint(example);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
}

TEST_F(TempFiles, IncludesAndSetsAreValidAndTheRootTakesTheSchemaLocation) {
  SKIP_WITHOUT_XMLLINT();
  write("base.xml", kHead + "  <magnetic_bearing name=\"m\" station=\"A\" stiffness=\"1e7\"/>\n" + kTail);
  const fs::path case_file = write(
      "case.xml",
      "<rotordrop format=\"1\" title=\"case\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
      "           xsi:noNamespaceSchemaLocation=\"" + kShippedXsd.string() + "\">\n"
      "  <include file=\"base.xml\"/>\n"
      "  <set path=\"m.stiffness\" value=\"5 N/um\"/>\n"
      "  <failure time=\"0.1\" elements=\"m\"/>\n"
      "</rotordrop>\n");
  EXPECT_DOUBLE_EQ(readModelFile(case_file.string()).magnetic_bearings.at(0).stiffness_N_m, 5e6);
  const Lint lint = xmllint(case_file);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
}

}  // namespace
}  // namespace rotordrop
