// The model writer (ModelWriter.h) against the reader: every shipped model and
// every test model written and read again is the same description, the
// writer is a fixed point of read-then-write, it writes every attribute the
// schema declares, what it writes is valid under models/rotordrop-model.xsd,
// and an edit of a written file reads back as that edit and nothing else.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/ShippedModels.h"
#include "common/FlexibleTestModels.h"
#include "common/LevitatedTestModels.h"
#include "common/TestModels.h"
#include "rotordrop/model/ModelComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/ModelWriter.h"

namespace rotordrop {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = ROTORDROP_SOURCE_DIR;
const fs::path kScratch = fs::path(ROTORDROP_BINARY_DIR) / "tests" / "model_writer_scratch";

using test::shippedModels;

/// A flexible machine that uses every element the lumped test rigs do not:
/// material by Poisson's ratio, a geometry-form disk, housings on mounts,
/// a fixed ring in a housing, a race supported in a housing, perturbations
/// of a rotor position and of a race, and a failure of each force element.
const char* const kFlexibleEverything = R"(<?xml version="1.0"?>
<rotordrop format="1" title="flexible &amp; housed">
  <gravity x="9.81" y="0.5"/>
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810" stiffness_damping="2e-5"/>
  <material name="alu" youngs_modulus="70 GPa" shear_modulus="26 GPa" density="2.7 g/cm^3"/>
  <rotor name="shaft" spin="9000 rpm" max_element_length="60 mm" mass="consistent" start="centred"
         reduction="modal" modes_below="5000 Hz"/>
  <section rotor="shaft" name="left" length="0.2" outer_diameter="60 mm" inner_diameter="20 mm" material="steel" elements="3"/>
  <section rotor="shaft" length="0.3" outer_diameter="80 mm" material="steel"/>
  <disk name="wheel" rotor="shaft" position="0.3" width="30 mm" outer_diameter="200 mm" inner_diameter="80 mm"
        material="alu" unbalance="1e-4" unbalance_phase="30 deg"/>
  <disk name="collar" rotor="shaft" position="0.45" mass="2" polar_inertia="0.004" diametral_inertia="0.003"/>
  <housing name="casing" mass="60" diametral_inertia="2.5" position="0.25"/>
  <mount name="foot1" housing="casing" position="0" stiffness="4e7" damping="100"/>
  <mount name="foot2" housing="casing" position="0.5" stiffness="4e7"/>
  <magnetic_bearing name="amb" rotor="shaft" position="0.1" stiffness="2e7" damping="5000" housing="casing"/>
  <fluid_film_bearing name="jb" rotor="shaft" position="0.4" kxx="1e7" kyy="1.2e7" kxy="-2e6" kyx="3e6"
                      cxx="2000" cyy="2500" cxy="-100" cyx="150" housing="casing"/>
  <race name="race1" mass="1.2" polar_inertia="1.5e-3" spin="10 rad/s"/>
  <race_support name="support1" race="race1" stiffness="5e7" damping="2000" torsional_damping="1e-4"
                drag_coefficient="0.0015" housing="casing" stop_clearance="0.4 mm" stop_stiffness="2e9"
                stop_damping="1e4"/>
  <race name="race2" mass="1.2" polar_inertia="1.5e-3"/>
  <ball_bearing name="bb" race="race2" balls="14" ball_diameter="14.288 mm" pitch_diameter="102.5 mm"
                clearance="25 um" inner_conformity="0.52" outer_conformity="0.53"
                ball_youngs_modulus="208 GPa" ball_poisson_ratio="0.3" race_youngs_modulus="210 GPa"
                race_poisson_ratio="0.29" ball_damping="200" friction_coefficient="0.0015"
                bore_diameter="80.5 mm" viscous_friction="1e-4" housing="casing"/>
  <ring_contact name="touchdown" rotor="shaft" position="0.05" race="race1" clearance="0.25 mm"
                stiffness="1e9" damping="500" law="linear" friction="stick-slip"
                static_friction="0.3" kinetic_friction="0.15"/>
  <ring_contact name="bore" rotor="shaft" position="0.48" housing="casing" clearance="0.3 mm"
                stiffness="5e10" law="hunt-crossley" exponent="1.4" hunt_crossley_damping="0.2"
                friction="stribeck" static_friction="0.2" kinetic_friction="0.1" stribeck_velocity="5 mm/s"/>
  <failure time="0.01" elements="amb jb motor"/>
  <failure time="0.02" elements="support1 touchdown bore foot2"/>
  <failure elements="foot1" trigger="displacement" rotor="shaft" position="0.3" housing="casing" above="0.3e-3" delay="2e-3"/>
  <failure elements="foot1" trigger="channel" channel="amb.force_y" above="1e4"/>
  <perturbation time="0.005" rotor="shaft" position="0.3" dx="1 um" dy="-2 um"/>
  <perturbation time="0.006" body="race1" dx="3e-9"/>
  <drive name="motor" rotor="shaft" position="0.45" torque="2" end_torque="5" ramp_time="0.01"
         load_torque="0.1" viscous="1e-4" windage="1e-7"/>
  <simulation end_time="0.05" output_interval="2e-4" integrator="dormand-prince" accuracy="1e-7" step="2e-6"/>
</rotordrop>
)";

// Controlled AMBs in both forms (the writer writes the form of each law),
// with a slew limit and failures of every mode.
const char* const kControlledAmbs = R"(<?xml version="1.0"?>
<rotordrop format="1" title="controlled AMBs">
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810"/>
  <rotor name="shaft" spin="9000 rpm" max_element_length="100 mm"/>
  <section rotor="shaft" length="0.6" outer_diameter="80 mm" material="steel"/>
  <housing name="casing" mass="60" diametral_inertia="2.5" position="0.3"/>
  <mount name="foot" housing="casing" position="0.3" stiffness="4e7"/>
  <controlled_magnetic_bearing name="amb1" rotor="shaft" position="0.1" sensor_position="0.07" housing="casing"
      law="nonlinear" magnet_constant="4e-6" air_gap="0.5 mm" bias_current="6" proportional_gain="7e4"
      integral_gain="3e6" derivative_gain="25" current_limit="5" coil_time_constant="4 ms"/>
  <controlled_magnetic_bearing name="amb2" rotor="shaft" position="0.5" law="linearised"
      current_stiffness="400" position_stiffness="4.8e6" bias_current="6" proportional_gain="7e4"
      amplifier_time_constant="0.2 ms" coil_time_constant="4 ms" slew_rate_limit="2000"/>
  <failure time="0.005" elements="amb2" mode="sensor" axis="x" sensor_gain="1" sensor_offset="20 um"/>
  <failure time="0.008" elements="amb2" mode="amplifier" axis="y" current_limit="1.5"/>
  <failure time="0.01" elements="amb1"/>
  <failure time="0.012" elements="amb2" axis="x"/>
</rotordrop>
)";

const char* const kControlledAmbLumped = R"(<?xml version="1.0"?>
<rotordrop format="1" title="a lumped station on a controlled AMB">
  <station name="m" mass="10" polar_inertia="0.02" shaft_radius="20 mm"/>
  <controlled_magnetic_bearing name="amb" station="m" current_stiffness="200" position_stiffness="1e6"
      bias_current="4" proportional_gain="1e4" integral_gain="1e5" derivative_gain="6" coil_time_constant="5 ms"/>
</rotordrop>
)";

struct RoundTrip {
  std::string written;
  ModelDescription read_back;
};

RoundTrip roundTrip(const ModelDescription& model, const std::string& name) {
  RoundTrip trip;
  trip.written = modelXml(model);
  trip.read_back = readModelString(trip.written, name + " (written)");
  return trip;
}

/// A model built in code as the format says it. The one thing a file cannot
/// say: a race support without a drag radius (0) on a race with a ring
/// contact, for which the reader takes the ring's radius; without drag
/// (drag_coefficient 0) the radius makes no difference to the run.
ModelDescription asTheFormatSaysIt(ModelDescription model) {
  for (auto& support : model.race_supports) {
    if (support.drag_radius_m != 0 || support.drag_coefficient != 0) continue;
    for (const auto& contact : model.ring_contacts)
      if (contact.race == support.race) {
        support.drag_radius_m = model.ringRadius(contact);
        break;
      }
  }
  return model;
}

void expectRoundTrip(const ModelDescription& model, const std::string& name) {
  RoundTrip trip;
  ASSERT_NO_THROW(trip = roundTrip(model, name)) << name << ":\n" << modelXml(model);
  EXPECT_EQ(modelDifference(asTheFormatSaysIt(model), trip.read_back), "") << name << ":\n"
                                                                            << trip.written;
  // The written form of a written model is the same text: nothing is lost
  // or reformatted on a second pass. (The leading comment names the source.)
  const auto body = [](const std::string& xml) { return xml.substr(xml.find("<rotordrop ")); };
  EXPECT_EQ(body(modelXml(trip.read_back)), body(modelXml(asTheFormatSaysIt(model)))) << name;
}

TEST(ModelWriter, EveryShippedModelReadsBackAsTheSameDescription) {
  const std::vector<fs::path> models = shippedModels();
  ASSERT_GE(models.size(), 8u);  // paper rig, five cases, two compressor models
  for (const auto& path : models) {
    SCOPED_TRACE(path.string());
    expectRoundTrip(readModelFile(path.string()), path.filename().string());
  }
}

TEST(ModelWriter, TheTestModelsReadBackAsTheSameDescription) {
  // Built in code, without XML: the struct defaults must be ones the format
  // can say, and the derived parts (mesh, node stations, race planes) must
  // be the reader's.
  expectRoundTrip(test::paperRig(), "paperRig");
  expectRoundTrip(test::paperRig(5e7, 200), "paperRig(5e7, 200)");
  expectRoundTrip(test::allElementsRig(), "allElementsRig");
  expectRoundTrip(test::flexibleRig(), "flexibleRig");
  expectRoundTrip(test::flexibleRig(3, 5e7), "flexibleRig(3, 5e7)");
  // The levitated test machine is XML already: read -> write -> read.
  for (const char* mass : {"lumped", "consistent"})
    expectRoundTrip(readModelString(test::stiffRotorOnAmbs(mass, 2e7, 300), "stiff.xml"),
                    std::string("stiffRotorOnAmbs(") + mass + ")");
}

TEST(ModelWriter, TheFuzzInputsThatReadRoundTripToo) {
  // Found by the fuzzer or aimed at the reader's limits (tests/model/fuzz):
  // those that are models at all are written back as the same model.
  int models = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "tests" / "model" / "fuzz")) {
    if (entry.path().extension() != ".xml") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ModelDescription model;
    try {
      model = readModelString(text, entry.path().filename().string());
    } catch (const ModelError&) {
      continue;
    }
    ++models;
    SCOPED_TRACE(entry.path().string());
    expectRoundTrip(model, entry.path().filename().string());
  }
  EXPECT_GE(models, 1) << "long_name_list.xml is a model";
}

TEST(ModelWriter, ControlledAmbsReadBackAsTheSameDescription) {
  const ModelDescription model = readModelString(kControlledAmbs, "ambs.xml");
  ASSERT_EQ(model.controlled_magnetic_bearings.size(), 2u);
  EXPECT_NE(model.controlled_magnetic_bearings[0].sensor_station,
            model.controlled_magnetic_bearings[0].station);
  expectRoundTrip(model, "ambs.xml");
}

TEST(ModelWriter, ALumpedControlledAmbReadsBackAsTheSameDescription) {
  const ModelDescription model = readModelString(kControlledAmbLumped, "amb.xml");
  ASSERT_EQ(model.controlled_magnetic_bearings.size(), 1u);
  EXPECT_EQ(model.controlled_magnetic_bearings[0].sensor_station, "m");
  expectRoundTrip(model, "amb.xml");
}

TEST(ModelWriter, TheFlexibleEverythingModelReadsBackAsTheSameDescription) {
  const ModelDescription model = readModelString(kFlexibleEverything, "everything.xml");
  expectRoundTrip(model, "everything.xml");
}

TEST(ModelWriter, OverridesAreWrittenAsValues) {
  const fs::path path = kSource / "models" / "cases" / "B_journal_lost_Kb1e7_Cb200.xml";
  const ModelDescription model =
      readModelFile(path.string(), {{"aux1.stiffness", "3e7"}, {"simulation.end_time", "20 ms"}});
  const std::string written = modelXml(model);
  EXPECT_NE(written.find("stiffness=\"3e+07 N/m\""), std::string::npos) << written;
  EXPECT_NE(written.find("end_time=\"0.02 s\""), std::string::npos) << written;
  EXPECT_EQ(written.find("<include"), std::string::npos);
  EXPECT_EQ(written.find("<set"), std::string::npos);
  EXPECT_EQ(modelDifference(model, readModelString(written, "written")), "");
}

/// (element, attribute) pairs of every element in a written model.
std::set<std::pair<std::string, std::string>> writtenAttributes(const std::string& xml) {
  std::set<std::pair<std::string, std::string>> found;
  const std::regex element_pattern("<([a-z_]+)((\\s+[A-Za-z_:]+=\"[^\"]*\")*)\\s*/?>");
  const std::regex attribute_pattern("([A-Za-z_:]+)=\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element_pattern);
       it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1];
    const std::string attributes = (*it)[2];
    for (auto a = std::sregex_iterator(attributes.begin(), attributes.end(), attribute_pattern);
         a != std::sregex_iterator(); ++a)
      found.insert({tag, (*a)[1]});
  }
  return found;
}

TEST(ModelWriter, WritesEveryAttributeOfTheSchema) {
  const std::string lumped = modelXml(test::allElementsRig());
  const std::string flexible = modelXml(readModelString(kFlexibleEverything, "everything.xml"));
  std::set<std::pair<std::string, std::string>> written = writtenAttributes(lumped);
  for (const auto& pair : writtenAttributes(flexible)) written.insert(pair);
  for (const auto& pair : writtenAttributes(modelXml(readModelString(kControlledAmbs, "ambs.xml"))))
    written.insert(pair);
  for (const auto& pair : writtenAttributes(modelXml(readModelString(kControlledAmbLumped, "amb.xml"))))
    written.insert(pair);
  // A drive by station, on a lumped rotor.
  const std::string lumped_drive = modelXml(readModelString(R"(<rotordrop format="1">
  <station name="rotor" mass="5" polar_inertia="0.01" shaft_radius="0.02"/>
  <drive name="windage" station="rotor" windage="1e-6"/>
</rotordrop>)", "drive.xml"));
  for (const auto& pair : writtenAttributes(lumped_drive)) written.insert(pair);
  // A ball bearing with an outer race body on its tolerance ring.
  const std::string outer_race = modelXml(readModelString(R"(<rotordrop format="1">
  <station name="rotor" mass="5" polar_inertia="0.01" shaft_radius="0.02"/>
  <race name="inner" mass="1" polar_inertia="1e-3"/>
  <race name="outer" mass="0.5" polar_inertia="1e-3"/>
  <race_support name="ring" race="outer" stiffness="5e7" torsional_damping="0.5"/>
  <ball_bearing name="bb" race="inner" outer_race="outer" balls="14" ball_diameter="14.288 mm"
                pitch_diameter="102.5 mm"/>
</rotordrop>)", "outer_race.xml"));
  for (const auto& pair : writtenAttributes(outer_race)) written.insert(pair);
  // A displacement trigger by station, on a lumped rotor.
  const std::string lumped_trip = modelXml(readModelString(R"(<rotordrop format="1">
  <station name="rotor" mass="5" polar_inertia="0.01" shaft_radius="0.02"/>
  <magnetic_bearing name="amb" station="rotor" stiffness="1e6"/>
  <failure elements="amb" trigger="displacement" station="rotor" above="1e-4"/>
</rotordrop>)", "trip.xml"));
  for (const auto& pair : writtenAttributes(lumped_trip)) written.insert(pair);
  // A controlled AMB with a transfer-function controller.
  const std::string transfer_function = modelXml(readModelString(R"(<rotordrop format="1">
  <station name="rotor" mass="5" polar_inertia="0.01" shaft_radius="0.02"/>
  <controlled_magnetic_bearing name="amb" station="rotor" current_stiffness="200" position_stiffness="1e6"
      bias_current="4" coil_time_constant="5 ms" controller="transfer_function" numerator="4e4 5e7"
      denominator="1 5000"/>
</rotordrop>)", "tf.xml"));
  for (const auto& pair : writtenAttributes(transfer_function)) written.insert(pair);

  // What the writer leaves out on purpose: the resolved model has no
  // includes or sets, XML Schema markup is for editors, and of two
  // equivalent forms the writer writes one (G, not nu; a disk's mass and
  // inertias, not its geometry).
  const std::set<std::pair<std::string, std::string>> alternatives = {
      {"material", "poisson_ratio"}, {"disk", "width"},    {"disk", "outer_diameter"},
      {"disk", "inner_diameter"},    {"disk", "material"},
  };
  for (const auto& element : modelSchema()) {
    if (element.name == "include" || element.name == "set") continue;
    // A kind declared beside its element round-trips in its own test
    // (tests/elements/<Kind>Test.cpp, RegisteredElementsTest).
    if (element.storage.registered) continue;
    for (const auto& attribute : element.attributes) {
      if (attribute.xml_markup || alternatives.count({element.name, attribute.name})) continue;
      EXPECT_TRUE(written.count({element.name, attribute.name}))
          << "<" << element.name << "> attribute '" << attribute.name << "' is never written";
    }
  }
  // The list of alternatives names attributes that exist.
  for (const auto& [tag, name] : alternatives) {
    ASSERT_NE(findElementSchema(tag), nullptr) << tag;
    EXPECT_NE(findElementSchema(tag)->attribute(name), nullptr) << tag << "." << name;
  }
}

TEST(ModelWriter, EveryWrittenAttributeCarriesItsSiUnit) {
  const std::string xml = modelXml(readModelString(kFlexibleEverything, "everything.xml"));
  // A few, against the unit table's SI suffixes as docs/model-format.md
  // lists them; the shortest form of each number (fixed or exponent,
  // whichever is shorter).
  for (const char* expected :
       {"youngs_modulus=\"2.11e+11 Pa\"", "density=\"2700 kg/m^3\"", "clearance=\"0.00025 m\"",
        "spin=\"10 rad/s\"", "unbalance=\"1e-04 kg*m\"", "end_time=\"0.05 s\"", "accuracy=\"1e-07\"",
        "stiffness=\"5e+10\"", "stribeck_velocity=\"0.005 m/s\"", "dx=\"3e-09 m\""})
    EXPECT_NE(xml.find(expected), std::string::npos) << expected << " in\n" << xml;
}

TEST(ModelWriter, AHandChangedWrittenFileReadsBackWithTheChange) {
  const fs::path path = kSource / "models" / "compressor" / "compressor_rotor.xml";
  const ModelDescription model = readModelFile(path.string());
  std::string written = modelXml(model);
  // The DE bearing's stiffness, 2.5e7 N/m in the file, as an editor would change it.
  const auto line = written.find("<magnetic_bearing name=\"amb_de\"");
  ASSERT_NE(line, std::string::npos) << written;
  const std::string before = "stiffness=\"2.5e+07 N/m\"";
  const auto at = written.find(before, line);
  ASSERT_LT(at, written.find('\n', line)) << written;
  written.replace(at, before.size(), "stiffness=\"3e7 N/m\"");
  fs::create_directories(kScratch);
  const fs::path edited = kScratch / "edited.xml";
  std::ofstream(edited) << written;
  const ModelDescription read_back = readModelFile(edited.string());
  EXPECT_EQ(modelDifference(model, read_back),
            "magnetic_bearings[1] (amb_de).stiffness: 2.5e+07 != 3e+07");
  ModelDescription expected = model;
  expected.magnetic_bearings[1].stiffness_N_m = 3e7;
  EXPECT_EQ(modelDifference(expected, read_back), "");
}

TEST(ModelComparison, NamesTheFirstDifference) {
  const ModelDescription a = test::allElementsRig();
  EXPECT_EQ(modelDifference(a, a), "");
  ModelDescription b = a;
  b.ring_contacts[1].stick_stiffness_N_m = 2e8;
  b.simulation.end_time_s = 1;
  EXPECT_EQ(modelDifference(a, b), "ring_contacts[1] (" + a.ring_contacts[1].name +
                                       ").stick_stiffness: 1e+08 != 2e+08");
  b = a;
  b.stations.pop_back();
  EXPECT_EQ(modelDifference(a, b), "stations.size(): " + std::to_string(a.stations.size()) +
                                       " != " + std::to_string(a.stations.size() - 1));
  b = a;
  b.ring_contacts[2].friction_law = FrictionLaw::None;
  EXPECT_EQ(modelDifference(a, b), "ring_contacts[2] (" + a.ring_contacts[2].name +
                                       ").friction: stribeck != none");
  b = a;
  b.failures[0].elements.push_back("x");
  EXPECT_NE(modelDifference(a, b).find("failures[0].elements: '"), std::string::npos);
  // Compared through its declaration; the hand-written comparison had missed it.
  b = a;
  b.simulation.dissipation_channels = !a.simulation.dissipation_channels;
  EXPECT_NE(modelDifference(a, b).find("simulation.dissipation_channels: "), std::string::npos)
      << modelDifference(a, b);
  // Unbound members are still compared by hand, under their member names.
  b = a;
  b.ring_contacts[0].kinetic_friction += 0.01;
  EXPECT_NE(modelDifference(a, b).find(").kinetic_friction: "), std::string::npos);
  // Where a value came from is not part of the model.
  b = a;
  b.source_file = "elsewhere.xml";
  b.stations[0].source_line = 99;
  EXPECT_EQ(modelDifference(a, b), "");
}

bool haveXmllint() { return std::system("command -v xmllint >/dev/null 2>&1") == 0; }

TEST(ModelWriter, WrittenFilesAreValidUnderTheShippedXsd) {
  if (!haveXmllint()) GTEST_SKIP() << "xmllint is not installed (Debian: libxml2-utils)";
  fs::create_directories(kScratch);
  std::vector<std::pair<std::string, ModelDescription>> models;
  for (const auto& path : shippedModels())
    models.emplace_back(path.filename().string(), readModelFile(path.string()));
  models.emplace_back("allElementsRig.xml", test::allElementsRig());
  models.emplace_back("flexibleRig.xml", test::flexibleRig());
  models.emplace_back("everything.xml", readModelString(kFlexibleEverything, "everything.xml"));
  for (const auto& [name, model] : models) {
    const fs::path file = kScratch / ("written_" + name);
    std::ofstream(file) << modelXml(model);
    const std::string command = "xmllint --noout --schema '" +
                                (kSource / "models" / "rotordrop-model.xsd").string() + "' '" +
                                file.string() + "' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    const int status = ::pclose(pipe);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n" << output;
  }
}

TEST(ModelWriter, RefusesWhatTheFormatCannotSay) {
  // A lumped station in a flexible model: the format places everything on
  // a flexible rotor by position.
  ModelDescription model = test::flexibleRig();
  StationDescription lumped = test::paperRig().stations[0];
  model.stations.push_back(lumped);
  model.magnetic_bearings[0].station = lumped.name;
  EXPECT_THROW(modelXml(model), std::invalid_argument);
  ModelDescription infinite = test::paperRig();
  infinite.simulation.end_time_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(modelXml(infinite), std::invalid_argument);
}

}  // namespace
}  // namespace rotordrop
