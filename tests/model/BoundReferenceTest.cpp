// References declared once (ModelSchema.h, ReferenceBinding): a reference
// attribute's declaration binds the member it fills and says what it may
// name, and from there the reader resolves and checks it, the writer writes
// it back and the comparison compares it under the attribute's name. The
// expected values are the model format's (docs/model-format.md: the
// attribute names, what each may name, the attachment's two forms), not the
// code's output.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "common/TestModels.h"
#include "rotordrop/model/ModelComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/ModelWriter.h"

namespace rotordrop {
namespace {

/// A flexible rotor in a housing on a mount, with every form of reference:
/// an attachment by position, housing= on a bearing, a race support and a
/// fixed ring, a ring formed by a race, and a perturbation of a race.
const char* const kHoused = R"(<?xml version="1.0"?>
<rotordrop format="1">
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810"/>
  <rotor name="shaft" max_element_length="100 mm"/>
  <section rotor="shaft" length="0.5" outer_diameter="60 mm" material="steel"/>
  <housing name="casing" mass="60" diametral_inertia="2.5" position="0.25"/>
  <mount name="foot" housing="casing" position="0.25" stiffness="4e7"/>
  <magnetic_bearing name="amb" rotor="shaft" position="0.1" stiffness="2e7" housing="casing"/>
  <race name="race1" mass="1.2" polar_inertia="1.5e-3"/>
  <race_support name="support1" race="race1" stiffness="5e7" housing="casing"/>
  <ring_contact name="touchdown" rotor="shaft" position="0.05" race="race1" clearance="0.25 mm"
                stiffness="1e9" friction="none"/>
  <ring_contact name="bore" rotor="shaft" position="0.45" housing="casing" clearance="0.3 mm"
                stiffness="1e9" friction="none"/>
  <perturbation time="0.005" body="race1" dx="1 um"/>
</rotordrop>
)";

/// The line of the written element `<tag name="name"`.
std::string writtenLine(const std::string& xml, const std::string& tag, const std::string& name) {
  const auto at = xml.find("<" + tag + " name=\"" + name + "\"");
  if (at == std::string::npos) return "";
  return xml.substr(at, xml.find('\n', at) - at);
}

TEST(BoundReference, EveryReferenceIsBoundOrListedHere) {
  // The references the reader still resolves by hand: the rotor's parts,
  // the rotor= of an attachment (the station attribute carries the
  // binding) and a failure's trigger, which is attached only when it
  // watches a station.
  const std::set<std::pair<std::string, std::string>> by_hand = {
      {"section", "rotor"}, {"section", "material"}, {"disk", "rotor"},      {"disk", "material"},
      {"failure", "station"}, {"failure", "rotor"},  {"failure", "housing"}};
  int bound = 0;
  for (const auto& element : modelSchema())
    for (const auto& attribute : element.attributes) {
      if (attribute.kind != QuantityKind::Reference) continue;
      const bool attachment_rotor = element.attachable() && attribute.name == "rotor";
      if (by_hand.count({element.name, attribute.name}) || attachment_rotor) {
        EXPECT_FALSE(attribute.binding.isReference()) << element.name << "." << attribute.name;
        continue;
      }
      EXPECT_TRUE(attribute.binding.bound() && attribute.binding.isReference())
          << "<" << element.name << "> " << attribute.name
          << " is a reference without a binding; bind it or list it here";
      EXPECT_FALSE(attribute.binding.reference.tags.empty()) << element.name << "." << attribute.name;
      // The count below is of the built-in kinds; a registered kind's
      // references are held to the same rules above.
      if (!element.storage.registered) ++bound;
    }
  // magnetic, fluid film, controlled AMB: station and housing; race support:
  // race and housing; ring contact: station, race and housing; mount:
  // housing; perturbation: body; drive: station; ball bearing: race, housing
  // and outer_race.
  EXPECT_EQ(bound, 17);
}

TEST(BoundReference, TheDeclarationsSayWhatEachMayName) {
  const auto binding = [](const std::string& tag, const std::string& name) {
    return findElementSchema(tag)->attribute(name)->binding.reference;
  };
  // An attachable element's station: a station, or rotor= with position=.
  EXPECT_EQ(binding("magnetic_bearing", "station").form, ReferenceForm::Attachment);
  EXPECT_EQ(binding("magnetic_bearing", "station").tags, std::vector<std::string>{"station"});
  // A perturbation moves a station or a race.
  EXPECT_EQ(binding("perturbation", "body").form, ReferenceForm::Attachment);
  EXPECT_EQ(binding("perturbation", "body").tags, (std::vector<std::string>{"station", "race"}));
  EXPECT_EQ(binding("mount", "housing").form, ReferenceForm::Housing);
  EXPECT_EQ(binding("ring_contact", "housing").form, ReferenceForm::Housing);
  EXPECT_EQ(binding("race_support", "race").form, ReferenceForm::Plain);
  EXPECT_EQ(binding("ball_bearing", "outer_race").tags, std::vector<std::string>{"race"});
}

TEST(BoundReference, TheReaderResolvesThemThroughTheDeclaration) {
  const ModelDescription model = readModelString(kHoused, "housed.xml");
  // The bearing acts on the mesh node at its position.
  ASSERT_EQ(model.magnetic_bearings.size(), 1u);
  const int node = model.stationIndex(model.magnetic_bearings[0].station);
  ASSERT_GE(node, 0) << model.magnetic_bearings[0].station;
  EXPECT_EQ(model.stations[static_cast<std::size_t>(node)].rotor, "shaft");
  EXPECT_NEAR(model.stations[static_cast<std::size_t>(node)].position_m, 0.1, 1e-12);
  EXPECT_EQ(model.magnetic_bearings[0].housing, "casing");
  EXPECT_EQ(model.mounts.at(0).housing, "casing");
  EXPECT_EQ(model.race_supports.at(0).race, "race1");
  EXPECT_EQ(model.race_supports.at(0).housing, "casing");
  EXPECT_EQ(model.ring_contacts.at(0).race, "race1");
  EXPECT_EQ(model.ring_contacts.at(0).housing, "");
  EXPECT_EQ(model.ring_contacts.at(1).race, "");
  EXPECT_EQ(model.ring_contacts.at(1).housing, "casing");
  EXPECT_EQ(model.perturbations.at(0).body, "race1");
  // Where each element was read: its line in the file.
  EXPECT_EQ(model.mounts.at(0).source_line, 7);
  EXPECT_EQ(model.perturbations.at(0).source_line, 15);
}

TEST(BoundReference, TheReaderChecksThemWithTheFormatsMessages) {
  const auto message = [](const std::string& xml) {
    try {
      readModelString(xml, "m.xml");
    } catch (const ModelError& error) {
      return std::string(error.what());
    }
    return std::string("(read without an error)");
  };
  const std::string lumped = R"(<rotordrop format="1">
  <station name="rotor" mass="5" polar_inertia="0.01" shaft_radius="0.02"/>
  <race name="inner" mass="1" polar_inertia="1e-3"/>
)";
  EXPECT_EQ(message(lumped + R"(  <race_support name="s" race="outer" stiffness="5e7"/>
</rotordrop>)"),
            "m.xml:4: <race_support name=\"s\"> attribute 'race' names unknown race 'outer'; "
            "expected the name of a race (one of: inner)");
  EXPECT_EQ(message(lumped + R"(  <race_support name="s" race="rotor" stiffness="5e7"/>
</rotordrop>)"),
            "m.xml:4: <race_support name=\"s\"> attribute 'race' names 'rotor', which is a "
            "<station>, not a race; expected the name of a race (one of: inner)");
  EXPECT_EQ(message(lumped + R"(  <ball_bearing name="bb" race="inner" outer_race="outer" balls="14"
      ball_diameter="14.288 mm" pitch_diameter="102.5 mm"/>
</rotordrop>)"),
            "m.xml:4: <ball_bearing name=\"bb\"> attribute 'outer_race' names unknown race "
            "'outer'; expected the name of a race (one of: inner)");
  // housing= only with a flexible rotor, also on a mount, where it is required.
  EXPECT_EQ(message(lumped + R"(  <housing name="casing" mass="60" diametral_inertia="2.5" position="0"/>
  <mount name="foot" housing="casing" position="0" stiffness="4e7"/>
</rotordrop>)"),
            "m.xml:5: <mount name=\"foot\"> attribute 'housing' names 'casing', but the model has "
            "no flexible <rotor>; expected a housing only with a <rotor> (its elements act at "
            "axial positions)");
  EXPECT_EQ(message(lumped + R"(  <magnetic_bearing name="amb" station="inner" stiffness="1e6"/>
</rotordrop>)"),
            "m.xml:4: <magnetic_bearing name=\"amb\"> attribute 'station' names 'inner', which is "
            "a <race>, not a station; expected the name of a station (one of: rotor)");
  EXPECT_EQ(message(lumped + R"(  <perturbation time="0" body="nobody"/>
</rotordrop>)"),
            "m.xml:4: <perturbation> attribute 'body' names unknown station or race 'nobody'; "
            "expected the name of a station or race (one of: inner, rotor)");
}

TEST(BoundReference, TheWriterWritesThemFromTheDeclaration) {
  const std::string lumped = modelXml(test::paperRig());
  EXPECT_NE(writtenLine(lumped, "race_support", "aux1").find(" race=\"race1\""), std::string::npos)
      << lumped;
  EXPECT_NE(writtenLine(lumped, "magnetic_bearing", "amb1").find(" station=\"M1\""),
            std::string::npos)
      << lumped;
  EXPECT_NE(writtenLine(lumped, "ring_contact", "contact1").find(" race=\"race1\""),
            std::string::npos)
      << lumped;
  // No race: the fixed ring's absent race= (and no housing= without a housing).
  const std::string bore = writtenLine(lumped, "ring_contact", "jb_bore");
  ASSERT_FALSE(bore.empty()) << lumped;
  EXPECT_EQ(bore.find(" race="), std::string::npos) << bore;
  EXPECT_EQ(bore.find(" housing="), std::string::npos) << bore;

  const std::string housed = modelXml(readModelString(kHoused, "housed.xml"));
  // An element on a flexible rotor is written by its place on it.
  const std::string amb = writtenLine(housed, "magnetic_bearing", "amb");
  EXPECT_NE(amb.find(" rotor=\"shaft\" position=\"0.1 m\""), std::string::npos) << amb;
  EXPECT_EQ(amb.find(" station="), std::string::npos) << amb;
  EXPECT_NE(amb.find(" housing=\"casing\""), std::string::npos) << amb;
  EXPECT_NE(writtenLine(housed, "mount", "foot").find(" housing=\"casing\""), std::string::npos)
      << housed;
  EXPECT_NE(housed.find("<perturbation time=\"0.005 s\" body=\"race1\""), std::string::npos)
      << housed;
  // And what is written reads back as the same model.
  EXPECT_EQ(modelDifference(readModelString(kHoused, "housed.xml"),
                            readModelString(housed, "written.xml")),
            "");
}

TEST(BoundReference, TheComparisonComparesThemUnderTheAttributeName) {
  const ModelDescription a = test::paperRig();
  ModelDescription b = a;
  b.race_supports[0].race = "race3";
  EXPECT_EQ(modelDifference(a, b), "race_supports[0] (aux1).race: 'race1' != 'race3'");
  b = a;
  b.ring_contacts[2].race = "race1";
  EXPECT_EQ(modelDifference(a, b), "ring_contacts[2] (jb_bore).race: '' != 'race1'");
  b = a;
  b.magnetic_bearings[1].station = "M2";
  EXPECT_EQ(modelDifference(a, b), "magnetic_bearings[1] (amb3).station: 'M3' != 'M2'");
  b = a;
  b.fluid_film_bearings[0].housing = "casing";
  EXPECT_EQ(modelDifference(a, b), "fluid_film_bearings[0] (jb).housing: '' != 'casing'");

  ModelDescription c = readModelString(kHoused, "housed.xml");
  ModelDescription d = c;
  d.mounts[0].housing = "other";
  EXPECT_EQ(modelDifference(c, d), "mounts[0] (foot).housing: 'casing' != 'other'");
  d = c;
  d.perturbations[0].body = "shaft_n0";
  EXPECT_EQ(modelDifference(c, d), "perturbations[0].body: 'race1' != 'shaft_n0'");
  // Where an element was read is not part of the model, for every kind.
  d = c;
  d.mounts[0].source_line = 99;
  d.housings[0].source_line = 99;
  d.perturbations[0].source_line = 99;
  d.ring_contacts[1].source_line = 99;
  d.materials[0].source_line = 99;
  d.rotors[0].sections[0].source_line = 99;
  d.simulation.source_line = 99;
  EXPECT_EQ(modelDifference(c, d), "");
}

}  // namespace
}  // namespace rotordrop
