// The element kinds declared beside their elements
// (rotordrop/model/RegisteredElements.h): the conventions the build's
// generated lists and the shared tests rely on.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <string>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {
namespace {

// magnetic_pull -> MagneticPull: the file stem of a kind's header.
std::string kindStem(const std::string& tag) {
  std::string stem;
  bool upper = true;
  for (const char c : tag) {
    if (c == '_') {
      upper = true;
      continue;
    }
    stem += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return stem;
}

// The full-model tests of the model layer (every attribute written, in
// range, round-tripped) leave the registered kinds to their own test file.
TEST(RegisteredElements, EachKindHasItsHeaderLawsAndOwnTestFile) {
  const std::filesystem::path root(ROTORDROP_SOURCE_DIR);
  std::set<std::string> kinds;
  for (const ElementSchema& element : modelSchema()) {
    if (!element.storage.registered) continue;
    const std::string stem = kindStem(element.name);
    kinds.insert(stem);
    EXPECT_TRUE(std::filesystem::exists(root / "plugin/include/rotordrop/model/elements" / (stem + ".h")))
        << element.name;
    EXPECT_TRUE(std::filesystem::exists(root / "plugin/include/rotordrop/simbody" / (stem + ".h")))
        << element.name;
    EXPECT_TRUE(std::filesystem::exists(root / "plugin/src/direct" / (stem + "Element.cpp")))
        << element.name;
    EXPECT_TRUE(std::filesystem::exists(root / "tests/elements" / (stem + "Test.cpp")))
        << element.name << " has no tests/elements/" << stem << "Test.cpp";
    EXPECT_TRUE(element.storage.declared() && element.named) << element.name;
  }
  // Every header under model/elements/ became a kind of the format.
  for (const auto& entry :
       std::filesystem::directory_iterator(root / "plugin/include/rotordrop/model/elements"))
    EXPECT_TRUE(kinds.count(entry.path().stem().string())) << entry.path();
  EXPECT_FALSE(kinds.empty());
}

// Their channels follow the built-in kinds' dissipation channels and come
// before the beams' and the housings', kind by kind in schema order.
TEST(RegisteredElements, ChannelsComeFromTheDeclarationInSchemaOrder) {
  ModelDescription model;
  model.stations.push_back({});
  model.stations[0].name = "core";
  model.stations[0].mass_kg = 10;
  model.stations[0].polar_inertia_kg_m2 = 0.1;
  model.stations[0].shaft_radius_m = 0.05;
  model.magnetic_bearings.push_back({});
  model.magnetic_bearings[0].name = "amb";
  model.magnetic_bearings[0].station = "core";
  model.magnetic_bearings[0].stiffness_N_m = 1e6;
  std::vector<std::string> expected = {"amb.force_x", "amb.force_y"};
  for (const ElementSchema& element : modelSchema()) {
    if (!element.storage.registered) continue;
    void* item = element.storage.append(model);
    const std::string name = "the_" + element.name;
    // Named through the binding of its name attribute.
    element.attribute("name")->binding.set_word(item, name);
    for (const AttributeSchema& attribute : element.attributes)
      if (attribute.name == "station") attribute.binding.set_word(item, "core");
    for (const ChannelDeclaration& channel : element.channels)
      expected.push_back(name + "." + channel.quantity);
  }
  std::vector<std::string> columns;
  for (const OutputChannel& channel : modelOutputChannels(model)) columns.push_back(channel.column());
  EXPECT_EQ(columns, expected);
  EXPECT_EQ(modelOutputChannelCount(model), expected.size());
  // The Simbody model fills every one of them (it throws on a count mismatch).
  SimbodyRotorModel simbody(model);
  SimTK::State state = simbody.makeInitialState();
  simbody.system().realize(state, SimTK::Stage::Velocity);
  std::vector<double> values;
  simbody.sampleChannels(state, values);
  EXPECT_EQ(values.size(), expected.size());
}

}  // namespace
}  // namespace rotordrop
