// Numbers the engines would choke on are refused by the reader, at the
// attribute's file:line: values that overflow or become subnormal in SI,
// values outside the ranges of the schema table, settings that Simbody
// cannot integrate, and output grids that would not fit in memory.

#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {
namespace {

// Lines 1-4, the lines under test from line 5 (as in ModelErrorTest).
std::string inlineModel(const std::vector<std::string>& lines) {
  std::string xml =
      "<rotordrop format=\"1\" title=\"inline\">\n"
      "<station name=\"A\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n"
      "<station name=\"B\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n"
      "<race name=\"R\" mass=\"1\" polar_inertia=\"0.01\"/>\n";
  for (const auto& line : lines) xml += line + "\n";
  return xml + "</rotordrop>\n";
}

struct Failure {
  bool thrown = false;
  int line = -1;
  std::string message;
};

Failure readFailure(const std::string& xml) {
  Failure failure;
  try {
    readModelString(xml, "inline.xml");
  } catch (const ModelError& error) {
    failure = {true, error.line(), error.message()};
  }
  return failure;
}

void expectError(const std::vector<std::string>& lines, int line, const std::string& message) {
  const Failure failure = readFailure(inlineModel(lines));
  ASSERT_TRUE(failure.thrown) << "accepted: " << lines.front();
  EXPECT_EQ(failure.line, line) << lines.front();
  EXPECT_EQ(failure.message, message);
}

void expectAccepted(const std::vector<std::string>& lines) {
  const Failure failure = readFailure(inlineModel(lines));
  EXPECT_FALSE(failure.thrown) << lines.front() << ": " << failure.message;
}

// --- finite, normal numbers ---------------------------------------------

TEST(FiniteNormalNumbers, OverflowAfterUnitScalingIsRefused) {
  // 1e303 N/um = 1e309 N/m, beyond the largest double.
  expectError({"<magnetic_bearing name=\"m\" station=\"A\" stiffness=\"1e303 N/um\"/>"}, 5,
              "<magnetic_bearing name=\"m\"> attribute 'stiffness' is '1e303 N/um', which overflows "
              "to infinity in N/m; expected a finite number (magnitude below 1.8e308 in N/m)");
}

TEST(FiniteNormalNumbers, NumbersBeyondTheRangeOfADoubleAreNotCalledNonNumbers) {
  expectError({"<station name=\"C\" mass=\"1e400\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>"}, 5,
              "<station name=\"C\"> attribute 'mass' is '1e400', which is outside the range of a "
              "double (magnitude from 2.2e-308 to 1.8e308, or 0); expected a mass");
}

TEST(FiniteNormalNumbers, SubnormalValuesAreRefused) {
  expectError({"<station name=\"C\" mass=\"1e-320\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>"}, 5,
              "<station name=\"C\"> attribute 'mass' is '1e-320', which is a subnormal number in kg "
              "(too small to hold full precision); expected 0 or a magnitude of at least 2.2e-308 "
              "in kg");
  // Normal as written, subnormal in SI: 1e-305 um = 1e-311 m.
  expectError({"<station name=\"C\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\" "
               "unbalance=\"1e-305 um\"/>"},
              5,
              "<station name=\"C\"> attribute 'unbalance' is '1e-305 um', which is a subnormal "
              "number in m (too small to hold full precision); expected 0 or a magnitude of at "
              "least 2.2e-308 in m");
  // Negative subnormals too, where any sign is allowed.
  const Failure failure = readFailure(inlineModel({"<gravity y=\"-4e-310\"/>"}));
  ASSERT_TRUE(failure.thrown);
  EXPECT_NE(failure.message.find("subnormal"), std::string::npos) << failure.message;
}

TEST(FiniteNormalNumbers, ZeroStaysAllowedWhereTheRangeAllows) {
  expectAccepted({"<station name=\"C\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\" "
                  "unbalance=\"0 um\" spin=\"-0 rpm\"/>",
                  "<magnetic_bearing name=\"m\" station=\"A\" stiffness=\"0\" damping=\"0.0 N*s/m\"/>",
                  "<failure time=\"0\" elements=\"m\"/>", "<gravity x=\"0\" y=\"0e5\"/>"});
  // The smallest normal double is still a number.
  expectAccepted({"<gravity y=\"2.2250738585072014e-308\"/>"});
}

// --- ranges of the schema table -------------------------------------------

TEST(Ranges, AccuracyMustBeBelowOne) {
  // Simbody's integrators abort on an accuracy >= 1.
  expectError({"<simulation accuracy=\"1\"/>"}, 5,
              "<simulation> attribute 'accuracy' is 1; expected an accuracy in (0, 1)");
  expectError({"<simulation accuracy=\"0\"/>"}, 5,
              "<simulation> attribute 'accuracy' is 0; expected an accuracy in (0, 1)");
  expectAccepted({"<simulation accuracy=\"0.01\"/>"});
}

TEST(Ranges, FixedStepMayExceedTheOutputInterval) {
  // The engines step freely and interpolate the samples, so a fixed step
  // longer than the output interval is the step the run takes.
  for (const char* integrator : {"rk3", "rk-merson-fixed", "rk4"})
    expectAccepted({std::string("<simulation integrator=\"") + integrator +
                    "\" output_interval=\"1e-5\" step=\"2e-5\"/>"});
  expectAccepted({"<simulation integrator=\"rk-merson\" output_interval=\"1e-5\" step=\"1e-3\"/>"});
}

TEST(Ranges, ContactExponentAndFrictionHaveUpperBounds) {
  const std::string head = "<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" stiffness=\"1e10\" ";
  expectError({head + "law=\"hertz\" exponent=\"3.5\" friction=\"none\"/>"}, 5,
              "<ring_contact name=\"c\"> attribute 'exponent' is 3.5; expected a contact exponent in "
              "[1, 3]");
  expectError({head + "static_friction=\"5\" kinetic_friction=\"0.2\"/>"}, 5,
              "<ring_contact name=\"c\"> attribute 'static_friction' is 5; expected a friction "
              "coefficient in [0, 2]");
  expectAccepted({head + "law=\"hertz\" exponent=\"3\" static_friction=\"2\" kinetic_friction=\"0\"/>"});
}

TEST(Ranges, LoneKineticFrictionWithoutFrictionIsUnusedNotWrong) {
  expectAccepted({"<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" "
                  "stiffness=\"1e10\" friction=\"none\" kinetic_friction=\"0.2\"/>"});
}

// Models that together write out every element and every attribute, so
// that each range can be probed by replacing one value: the lumped form, and
// a flexible rotor with each of the exclusive forms of a material and a
// disk. Values are SI without suffix so any number can be substituted.
using Attributes = std::vector<std::pair<std::string, std::string>>;
using FullModel = std::vector<std::pair<std::string, Attributes>>;
const FullModel kLumpedFull = {
    {"gravity", {{"x", "9.81"}, {"y", "0"}}},
    {"station", {{"name", "S"}, {"mass", "1"}, {"polar_inertia", "0.1"}, {"unbalance", "1e-6"},
                 {"shaft_radius", "0.05"}, {"spin", "100"}}},
    {"station", {{"name", "T"}, {"mass", "1"}, {"polar_inertia", "0.1"}, {"shaft_radius", "0.05"}}},
    {"race", {{"name", "R"}, {"mass", "1"}, {"polar_inertia", "0.01"}, {"spin", "0"}}},
    {"shaft", {{"name", "sh"}, {"stations", "S T"}, {"bending_stiffness", "1e7"}, {"bending_damping", "10"},
               {"torsional_stiffness", "1e5"}, {"torsional_damping", "1"}}},
    {"magnetic_bearing", {{"name", "m"}, {"station", "S"}, {"stiffness", "1e7"}, {"damping", "100"}}},
    {"fluid_film_bearing", {{"name", "f"}, {"station", "T"}, {"kxx", "1e8"}, {"kxy", "1e6"}, {"kyx", "-1e6"},
                            {"kyy", "1e8"}, {"cxx", "1e4"}, {"cxy", "10"}, {"cyx", "-10"}, {"cyy", "1e4"}}},
    {"race_support", {{"name", "rs"}, {"race", "R"}, {"stiffness", "1e7"}, {"damping", "200"},
                      {"torsional_damping", "1e-4"}, {"drag_coefficient", "0.002"}, {"drag_radius", "0.05"},
                      {"stop_clearance", "3e-4"}, {"stop_stiffness", "2e9"}, {"stop_damping", "1e4"}}},
    {"race", {{"name", "R2"}, {"mass", "1"}, {"polar_inertia", "0.01"}}},
    {"ball_bearing", {{"name", "bb"}, {"race", "R2"}, {"balls", "14"}, {"ball_diameter", "1e-3"},
                      {"pitch_diameter", "0.1"}, {"clearance", "2e-5"}, {"inner_conformity", "0.52"},
                      {"outer_conformity", "0.53"}, {"ball_youngs_modulus", "2.08e11"},
                      {"ball_poisson_ratio", "0.3"}, {"race_youngs_modulus", "2.08e11"},
                      {"race_poisson_ratio", "0.3"}, {"ball_damping", "200"},
                      {"friction_coefficient", "0.0015"}, {"bore_diameter", "0.08"},
                      {"viscous_friction", "1e-4"}}},
    {"ring_contact", {{"name", "c"}, {"station", "S"}, {"race", "R"}, {"clearance", "2e-4"}, {"stiffness", "1e10"},
                      {"damping", "100"}, {"law", "hertz"}, {"exponent", "1.5"}, {"hunt_crossley_damping", "0"},
                      {"friction", "stick-slip"}, {"static_friction", "0.5"}, {"kinetic_friction", "0.2"},
                      {"stick_stiffness", "1e8"}, {"stick_damping", "3e4"}, {"slip_transition_time", "1e-4"},
                      {"stribeck_velocity", "0.01"}}},
    {"failure", {{"time", "0.05"}, {"elements", "m"}}},
    {"failure", {{"elements", "f"}, {"trigger", "displacement"}, {"station", "T"}, {"above", "1e-3"},
                 {"delay", "1e-3"}}},
    {"failure", {{"elements", "f"}, {"trigger", "channel"}, {"channel", "m.force_x"}, {"above", "1e3"}}},
    {"perturbation", {{"time", "0.06"}, {"body", "T"}, {"dx", "1e-6"}, {"dy", "0"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}, {"integrator", "rk-merson"},
                    {"accuracy", "1e-6"}, {"step", "1e-5"}, {"dissipation_channels", "on"}}},
    {"drive", {{"name", "dr"}, {"station", "S"}, {"torque", "2"}, {"end_torque", "4"}, {"ramp_time", "0.01"},
               {"load_torque", "0.1"}, {"viscous", "1e-4"}, {"windage", "1e-7"}}},
};

const FullModel kFlexibleFull = {
    {"material", {{"name", "steel"}, {"youngs_modulus", "2e11"}, {"poisson_ratio", "0.3"},
                  {"density", "7800"}, {"stiffness_damping", "1e-5"}}},
    {"rotor", {{"name", "r"}, {"spin", "100"}, {"max_element_length", "0.1"}, {"mass", "lumped"},
               {"start", "equilibrium"}, {"reduction", "modal"}, {"modes_below", "2000"}}},
    {"section", {{"name", "s1"}, {"rotor", "r"}, {"length", "1"}, {"outer_diameter", "0.05"},
                 {"inner_diameter", "0.01"}, {"material", "steel"}, {"elements", "2"}}},
    {"disk", {{"name", "d"}, {"rotor", "r"}, {"position", "0.5"}, {"mass", "5"}, {"polar_inertia", "0.02"},
              {"diametral_inertia", "0.01"}, {"unbalance", "1e-5"}, {"unbalance_phase", "0.3"}}},
    {"race", {{"name", "R"}, {"mass", "1"}, {"polar_inertia", "0.01"}}},
    {"magnetic_bearing", {{"name", "m"}, {"rotor", "r"}, {"position", "0.2"}, {"stiffness", "1e7"}}},
    {"fluid_film_bearing", {{"name", "f"}, {"rotor", "r"}, {"position", "0.8"}, {"kxx", "1e8"}, {"kxy", "0"},
                            {"kyx", "0"}, {"kyy", "1e8"}, {"cxx", "1e4"}, {"cxy", "0"}, {"cyx", "0"}, {"cyy", "1e4"}}},
    {"ring_contact", {{"name", "c"}, {"rotor", "r"}, {"position", "0.1"}, {"race", "R"}, {"clearance", "2e-4"},
                      {"stiffness", "1e10"}, {"friction", "none"}}},
    {"perturbation", {{"time", "0.06"}, {"rotor", "r"}, {"position", "0.5"}, {"dx", "1e-6"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}, {"beam_moments", "on"}}},
    {"drive", {{"name", "dr"}, {"rotor", "r"}, {"position", "0.5"}, {"windage", "1e-7"}}},
};

const FullModel kFlexibleGeometryFull = {
    {"material", {{"name", "steel"}, {"youngs_modulus", "2e11"}, {"shear_modulus", "8e10"}, {"density", "7800"}}},
    {"rotor", {{"name", "r"}}},
    {"section", {{"rotor", "r"}, {"length", "1"}, {"outer_diameter", "0.05"}, {"material", "steel"}}},
    {"disk", {{"name", "d"}, {"rotor", "r"}, {"position", "0.5"}, {"width", "0.02"}, {"outer_diameter", "0.2"},
              {"inner_diameter", "0.05"}, {"material", "steel"}}},
    {"magnetic_bearing", {{"name", "m"}, {"rotor", "r"}, {"position", "0.2"}, {"stiffness", "1e7"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}}},
};

// A casing on a mount carrying a bearing, a race support and a fixed ring.
const FullModel kFlexibleHousingFull = {
    {"material", {{"name", "steel"}, {"youngs_modulus", "2e11"}, {"poisson_ratio", "0.3"}, {"density", "7800"}}},
    {"rotor", {{"name", "r"}}},
    {"section", {{"rotor", "r"}, {"length", "1"}, {"outer_diameter", "0.05"}, {"material", "steel"}}},
    {"housing", {{"name", "h"}, {"mass", "50"}, {"diametral_inertia", "3"}, {"position", "0.5"}}},
    {"mount", {{"name", "mt"}, {"housing", "h"}, {"position", "0.1"}, {"stiffness", "1e8"}, {"damping", "1e3"}}},
    {"race", {{"name", "R"}, {"mass", "1"}, {"polar_inertia", "0.01"}}},
    {"magnetic_bearing", {{"name", "m"}, {"rotor", "r"}, {"position", "0.2"}, {"stiffness", "1e7"}, {"housing", "h"}}},
    {"fluid_film_bearing", {{"name", "f"}, {"rotor", "r"}, {"position", "0.8"}, {"kxx", "1e8"}, {"kxy", "0"},
                            {"kyx", "0"}, {"kyy", "1e8"}, {"cxx", "1e4"}, {"cxy", "0"}, {"cyx", "0"}, {"cyy", "1e4"},
                            {"housing", "h"}}},
    {"ring_contact", {{"name", "c"}, {"rotor", "r"}, {"position", "0.1"}, {"race", "R"}, {"clearance", "2e-4"},
                      {"stiffness", "1e10"}, {"friction", "none"}}},
    {"race_support", {{"name", "s"}, {"race", "R"}, {"stiffness", "1e7"}, {"housing", "h"}}},
    {"race", {{"name", "R2"}, {"mass", "1"}, {"polar_inertia", "0.01"}}},
    {"ball_bearing", {{"name", "bb"}, {"race", "R2"}, {"balls", "14"}, {"ball_diameter", "1e-2"},
                      {"pitch_diameter", "0.1"}, {"housing", "h"}}},
    {"ring_contact", {{"name", "b"}, {"rotor", "r"}, {"position", "0.9"}, {"housing", "h"}, {"clearance", "3e-4"},
                      {"stiffness", "1e10"}, {"friction", "none"}}},
    {"failure", {{"elements", "f"}, {"trigger", "displacement"}, {"rotor", "r"}, {"position", "0.3"},
                 {"housing", "h"}, {"above", "1e-3"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}}},
};

// Controlled AMBs in their two forms: linearised on a lumped station,
// nonlinear on a flexible rotor with a non-collocated sensor and a housing.
const FullModel kControlledAmbLumpedFull = {
    {"station", {{"name", "S"}, {"mass", "1"}, {"polar_inertia", "0.1"}, {"shaft_radius", "0.05"}}},
    {"controlled_magnetic_bearing",
     {{"name", "a"}, {"station", "S"}, {"law", "linearised"}, {"current_stiffness", "200"},
      {"position_stiffness", "1e6"}, {"bias_current", "4"}, {"proportional_gain", "1e4"},
      {"integral_gain", "1e5"}, {"derivative_gain", "6"}, {"current_limit", "3"},
      {"amplifier_time_constant", "1e-4"}, {"coil_time_constant", "5e-3"},
      {"slew_rate_limit", "1000"}}},
    {"failure", {{"time", "0.05"}, {"elements", "a"}}},
    // The fault modes, each with its own parameters.
    {"failure",
     {{"time", "0.02"}, {"elements", "a"}, {"mode", "sensor"}, {"axis", "x"}, {"sensor_gain", "1"},
      {"sensor_offset", "1e-5"}}},
    {"failure", {{"time", "0.03"}, {"elements", "a"}, {"mode", "amplifier"}, {"current_limit", "1"}}},
    {"failure", {{"time", "0.04"}, {"elements", "a"}, {"mode", "sensor_stuck"}}},
    // A transfer-function controller.
    {"station", {{"name", "S2"}, {"mass", "1"}, {"polar_inertia", "0.1"}, {"shaft_radius", "0.05"}}},
    {"controlled_magnetic_bearing",
     {{"name", "b"}, {"station", "S2"}, {"current_stiffness", "200"}, {"position_stiffness", "1e6"},
      {"bias_current", "4"}, {"controller", "transfer_function"}, {"numerator", "4e4 5e7"},
      {"denominator", "1 5000"}, {"coil_time_constant", "5e-3"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}}},
};
const FullModel kControlledAmbFlexibleFull = {
    {"material", {{"name", "steel"}, {"youngs_modulus", "2e11"}, {"poisson_ratio", "0.3"}, {"density", "7800"}}},
    {"rotor", {{"name", "r"}}},
    {"section", {{"rotor", "r"}, {"length", "1"}, {"outer_diameter", "0.05"}, {"material", "steel"}}},
    {"housing", {{"name", "h"}, {"mass", "50"}, {"diametral_inertia", "3"}, {"position", "0.5"}}},
    {"mount", {{"name", "mt"}, {"housing", "h"}, {"position", "0.1"}, {"stiffness", "1e8"}}},
    {"controlled_magnetic_bearing",
     {{"name", "a"}, {"rotor", "r"}, {"position", "0.2"}, {"sensor_position", "0.15"}, {"housing", "h"},
      {"law", "nonlinear"}, {"magnet_constant", "4e-6"}, {"air_gap", "5e-4"}, {"bias_current", "6"},
      {"proportional_gain", "7e4"}, {"coil_time_constant", "4e-3"}}},
    {"simulation", {{"end_time", "0.1"}, {"output_interval", "1e-4"}}},
};

// A ball bearing whose outer race is a body on its tolerance ring.
const FullModel kOuterRaceFull = {
    {"station", {{"name", "S"}, {"mass", "1"}, {"polar_inertia", "0.1"}, {"shaft_radius", "0.05"}}},
    {"race", {{"name", "I"}, {"mass", "1"}, {"polar_inertia", "0.01"}}},
    {"race", {{"name", "O"}, {"mass", "0.5"}, {"polar_inertia", "0.01"}}},
    {"race_support", {{"name", "ring"}, {"race", "O"}, {"stiffness", "2e7"}, {"torsional_damping", "0.5"}}},
    {"ball_bearing", {{"name", "bb"}, {"race", "I"}, {"outer_race", "O"}, {"balls", "14"},
                      {"ball_diameter", "1e-2"}, {"pitch_diameter", "0.1"}}},
};

const FullModel* const kEveryAttribute[] = {&kLumpedFull, &kFlexibleFull, &kFlexibleGeometryFull,
                                            &kFlexibleHousingFull, &kControlledAmbLumpedFull,
                                            &kControlledAmbFlexibleFull, &kOuterRaceFull};

/// The full model, with element `element`'s attribute `attribute` set to
/// `value`; that element is on line `kProbedLine`.
constexpr int kProbedLine = 2;
std::string everyAttributeModel(const FullModel& model, std::size_t element,
                                const std::string& attribute, const std::string& value) {
  std::string xml = "<rotordrop format=\"1\">\n";
  // The probed element first, so that its line is known.
  std::vector<std::size_t> order{element};
  for (std::size_t i = 0; i < model.size(); ++i)
    if (i != element) order.push_back(i);
  for (const std::size_t i : order) {
    xml += "<" + model[i].first;
    for (const auto& [name, written] : model[i].second)
      xml += " " + name + "=\"" + (i == element && name == attribute ? value : written) + "\"";
    xml += "/>\n";
  }
  return xml + "</rotordrop>\n";
}

std::string asText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

TEST(Ranges, TheFullModelsAreValidAndWriteEveryAttributeOfTheSchema) {
  for (const FullModel* model : kEveryAttribute)
    EXPECT_NO_THROW(readModelString(everyAttributeModel(*model, 0, "", ""), "full.xml"));
  for (const auto& schema : modelSchema()) {
    if (schema.name == "rotordrop" || schema.name == "include" || schema.name == "set") continue;
    // A kind declared beside its element is held to this by its own test
    // (tests/elements/<Kind>Test.cpp, RegisteredElementsTest).
    if (schema.storage.registered) continue;
    for (const auto& attribute : schema.attributes) {
      bool written = false;
      for (const FullModel* model : kEveryAttribute)
        for (const auto& [element, attributes] : *model)
          for (const auto& [name, value] : attributes)
            written = written || (element == schema.name && name == attribute.name);
      EXPECT_TRUE(written) << schema.name << "." << attribute.name << " is not in the full model";
    }
  }
}

// docs/results-format.md's table of element channels, as groups: each run
// of rows with the same element cell (e.g. the race support's force and
// drag_torque rows), its element tag and its columns in the rows' order.
struct DocumentedGroup {
  std::string element_cell, tag;
  std::vector<std::string> columns;
};

std::vector<DocumentedGroup> documentedChannelGroups() {
  std::ifstream in(std::string(ROTORDROP_SOURCE_DIR) + "/docs/results-format.md");
  std::vector<DocumentedGroup> groups;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| element | columns | unit | meaning |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    const std::size_t second = line.find(" | ", 1), third = line.find(" | ", second + 3);
    const std::string element_cell = line.substr(2, second - 2);
    const std::string columns_cell = line.substr(second + 3, third - second - 3);
    if (groups.empty() || groups.back().element_cell != element_cell) {
      const std::size_t tag_start = element_cell.find("`<") + 2;
      groups.push_back({element_cell, element_cell.substr(tag_start, element_cell.find(">`") - tag_start), {}});
    }
    for (std::size_t open = columns_cell.find('`'); open != std::string::npos;) {
      const std::size_t close = columns_cell.find('`', open + 1);
      groups.back().columns.push_back(columns_cell.substr(open + 1, close - open - 1));
      open = columns_cell.find('`', close + 1);
    }
  }
  return groups;
}

// The full models hold every element kind between them, so their channels
// check the documented order: each element's channels are one documented
// group's columns in its order, and the groups come in the table's order.
TEST(OutputChannels, TheFullModelsChannelsComeInTheDocumentedOrder) {
  const std::vector<DocumentedGroup> groups = documentedChannelGroups();
  ASSERT_GT(groups.size(), 10u) << "docs/results-format.md's channel table not found";
  for (const FullModel* full : kEveryAttribute) {
    const ModelDescription model = readModelString(everyAttributeModel(*full, 0, "", ""), "full.xml");
    std::map<std::string, std::string> tag_of;
    for (const auto& [tag, attributes] : *full)
      for (const auto& [name, value] : attributes)
        if (name == "name") tag_of[value] = tag;
    for (std::size_t r = 0; r < model.rotor_meshes.size(); ++r)
      for (std::size_t e = 0; e < model.rotor_meshes[r].elements.size(); ++e)
        tag_of[beamElementOwner(model.rotors.at(r).name, e, model.rotor_meshes[r].nodes.size())] = "rotor";
    const std::vector<OutputChannel> channels = modelOutputChannels(model);
    std::size_t g = 0;
    for (std::size_t i = 0; i < channels.size();) {
      const std::string owner = channels[i].owner, tag = tag_of[owner];
      while (g < groups.size() &&
             !(groups[g].tag == tag && groups[g].columns.front() == channels[i].quantity))
        ++g;
      ASSERT_LT(g, groups.size()) << owner << "." << channels[i].quantity << " (<" << tag
                                  << ">) is not documented, or not in the documented order";
      for (const std::string& column : groups[g].columns) {
        ASSERT_LT(i, channels.size()) << owner << " lacks " << column;
        EXPECT_EQ(channels[i].owner + "." + channels[i].quantity, owner + "." + column);
        ++i;
      }
    }
  }
}

// Every bound the table declares is enforced by the reader: a value just
// outside is refused at the attribute with the range in the message, the
// bound itself is accepted when inclusive. This fails for an attribute the
// reader reads without its range.
TEST(Ranges, EveryBoundOfTheSchemaTableIsEnforced) {
  using Bound = ValueRange::Bound;
  int probed = 0;
  for (const FullModel* model : kEveryAttribute) {
    for (std::size_t i = 0; i < model->size(); ++i) {
      const ElementSchema& schema = *findElementSchema((*model)[i].first);
      for (const auto& [written_name, written_value] : (*model)[i].second) {
        const AttributeSchema& attribute = *schema.attribute(written_name);
        if (!isNumericKind(attribute.kind)) continue;
        const ValueRange& range = attribute.range;
        std::vector<std::pair<double, bool>> probes;  // value, accepted
        if (range.lower_kind != Bound::None) {
          probes.push_back({range.lower - std::max(1.0, std::fabs(range.lower)) * 0.5, false});
          probes.push_back({range.lower, range.lower_kind == Bound::Inclusive});
        }
        if (range.upper_kind != Bound::None) {
          probes.push_back({range.upper + std::max(1.0, std::fabs(range.upper)) * 0.5, false});
          probes.push_back({range.upper, range.upper_kind == Bound::Inclusive});
        }
        for (const auto& [value, accepted] : probes) {
          const std::string what = schema.name + "." + attribute.name + " = " + asText(value);
          ++probed;
          try {
            readModelString(everyAttributeModel(*model, i, attribute.name, asText(value)), "full.xml");
            EXPECT_TRUE(accepted) << what << " was accepted";
          } catch (const ModelError& error) {
            if (accepted) {
              // An inclusive bound may still break a cross-check (kinetic
              // friction 2 > static 0.5): then the message must not be the range's.
              EXPECT_EQ(error.message().find(range.text()), std::string::npos) << what << ": " << error.what();
              continue;
            }
            EXPECT_EQ(error.line(), kProbedLine) << what;
            EXPECT_NE(error.message().find("attribute '" + attribute.name + "'"), std::string::npos)
                << what << ": " << error.what();
            EXPECT_NE(error.message().find("expected "), std::string::npos) << error.what();
            EXPECT_NE(error.message().find(" " + range.text()), std::string::npos) << what << ": " << error.what();
          }
        }
      }
    }
  }
  EXPECT_GT(probed, 100);
}

TEST(Ranges, RangesARotordynamicistExpects) {
  // Typed from physics, not from the table: a massless body, a zero
  // clearance, negative stiffness or damping, an accuracy of 1, a Hertz
  // exponent below 1 and negative friction are all refused.
  const auto range = [](const std::string& element, const std::string& attribute) {
    return findElementSchema(element)->attribute(attribute)->range.text();
  };
  EXPECT_EQ(range("station", "mass"), "> 0");
  EXPECT_EQ(range("race", "polar_inertia"), "> 0");
  EXPECT_EQ(range("ring_contact", "clearance"), "> 0");
  EXPECT_EQ(range("race_support", "stiffness"), ">= 0");
  EXPECT_EQ(range("shaft", "bending_damping"), ">= 0");
  EXPECT_EQ(range("fluid_film_bearing", "kxy"), "any");
  EXPECT_EQ(range("simulation", "accuracy"), "in (0, 1)");
  EXPECT_EQ(range("simulation", "step"), "> 0");
  EXPECT_EQ(range("simulation", "output_interval"), "> 0");
  EXPECT_EQ(range("simulation", "end_time"), "> 0");
  EXPECT_EQ(range("ring_contact", "exponent"), "in [1, 3]");
  EXPECT_EQ(range("ring_contact", "kinetic_friction"), "in [0, 2]");
  EXPECT_EQ(range("station", "spin"), "any");
  EXPECT_EQ(range("material", "youngs_modulus"), "> 0");
  EXPECT_EQ(range("material", "poisson_ratio"), "in (-1, 0.5)");
  EXPECT_EQ(range("material", "density"), "> 0");
  EXPECT_EQ(range("section", "length"), "> 0");
  EXPECT_EQ(range("section", "inner_diameter"), ">= 0");
  EXPECT_EQ(range("disk", "mass"), "> 0");
  EXPECT_EQ(range("disk", "position"), ">= 0");
}

// --- output size ----------------------------------------------------------

TEST(OutputSize, AnEndTimeOfABillionSecondsIsRefusedBeforeTheRun) {
  // Was std::bad_alloc when the engine reserved 1e13 samples.
  expectError({"<simulation end_time=\"1e9\"/>"}, 5,
              "<simulation> end_time 1e9 s with output_interval 0.0001 s gives 1e13 output "
              "samples; expected at most 5e7 samples; raise output_interval or lower end_time");
}

TEST(OutputSize, ANanosecondOutputIntervalIsRefusedAtTheInterval) {
  // 0.3 s / 1e-9 s: 3e8 samples, which reserved 24 GB for the paper rig.
  expectError({"<simulation", "output_interval=\"1e-9\"/>"}, 6,
              "<simulation> end_time 0.3 s with output_interval 1e-9 s gives 3e8 output samples; "
              "expected at most 5e7 samples; raise output_interval or lower end_time");
}

TEST(OutputSize, MemoryIsLimitedToo) {
  // The inline model's sample: time + 3 doubles for each of 2 stations and
  // 1 race, four vector headers of 3 pointers (stations, races, contacts,
  // channels), two heap blocks with a 16-byte malloc header each; the model
  // has no elements, so no channels.
  const double sample_bytes = 8 * (1 + 3 * 3) + 4 * 24 + 2 * 16;
  ASSERT_EQ(outputSampleBytes(2, 1, 0, 0), sample_bytes);
  // 2e7 + 1 samples (fewer than 5e7) of 208 bytes: 3.87 GiB > 2 GiB.
  expectError({"<simulation end_time=\"1\" output_interval=\"5e-8\"/>"}, 5,
              "<simulation> end_time 1 s with output_interval 5e-8 s gives 2e7 output samples of "
              "about 208 bytes each (stations 2, races 1, ring contacts 0), 3.87 GiB; expected at "
              "most 2 GiB of output; raise output_interval or lower end_time");
  // 1e7 + 1 samples: 1.94 GiB.
  expectAccepted({"<simulation end_time=\"1\" output_interval=\"1e-7\"/>"});
}

TEST(OutputSize, ASetOnTheCommandLineIsReportedThere) {
  try {
    readModelString(inlineModel({}), "inline.xml", {{"simulation.end_time", "1e9"}});
    FAIL() << "accepted";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), "command line");
  }
}

TEST(OutputSize, TheEstimateMatchesWhatATrajectoryAllocates) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer's allocator does not report through mallinfo2; the "
                  "normal build runs this test";
#endif
  // The paper rig's shape: 3 stations, 2 races, 3 contacts; 10 channels
  // (2 magnetic bearings x 2, 2 race supports x 3).
  constexpr int kSamples = 20000;
  const struct mallinfo2 before = mallinfo2();
  std::vector<TrajectorySample> samples(kSamples);
  for (auto& sample : samples) {
    sample.stations.resize(3);
    sample.races.resize(2);
    sample.contacts.resize(3);
    sample.channels.resize(10);
  }
  const struct mallinfo2 after = mallinfo2();
  const double measured = static_cast<double>(after.uordblks + after.hblkhd - before.uordblks - before.hblkhd) / kSamples;
  const double estimated = outputSampleBytes(3, 2, 3, 10);
  EXPECT_NEAR(estimated, measured, 0.1 * measured);
}

}  // namespace
}  // namespace rotordrop
