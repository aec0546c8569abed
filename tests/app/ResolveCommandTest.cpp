// rotordrop resolve: the model as the engines see it, written as one file.
// Expected values come from the model files themselves (case B's name and
// its <set>s: Kb 1e7 N/m, Cb 200 N*s/m; the journal bearing failing at 0.1 s)
// and from resolving being a fixed point: the resolved file resolves to itself.

#include <gtest/gtest.h>

#include <string>

#include "AppTestSupport.h"

namespace rotordrop::app_test {
namespace {

const std::string kCaseB = kModels + "/cases/B_journal_lost_Kb1e7_Cb200.xml";

/// The <tag name="name" .../> line of a written model.
std::string elementLine(const std::string& xml, const std::string& tag, const std::string& name) {
  const auto at = xml.find("<" + tag + " name=\"" + name + "\"");
  if (at == std::string::npos) return "";
  return xml.substr(at, xml.find('\n', at) - at);
}

TEST(ResolveCommand, WritesTheCaseWithItsIncludeAndSetsApplied) {
  const Outcome outcome = runApp("resolve " + kCaseB, Streams::StdoutOnly);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const std::string& xml = outcome.output;
  EXPECT_EQ(xml.find("<include"), std::string::npos);
  EXPECT_EQ(xml.find("<set"), std::string::npos);
  EXPECT_NE(xml.find("title=\"Case B: journal bearing lost, Kb 1e7 N/m, Cb 200 N*s/m\""),
            std::string::npos);
  // The base's aux1 with the case's damping, every attribute explicit.
  const std::string aux1 = elementLine(xml, "race_support", "aux1");
  EXPECT_NE(aux1.find("stiffness=\"1e+07 N/m\""), std::string::npos) << aux1;
  EXPECT_NE(aux1.find("damping=\"200 N*s/m\""), std::string::npos) << aux1;
  EXPECT_NE(aux1.find("drag_coefficient="), std::string::npos) << aux1;
  EXPECT_NE(xml.find("<failure time=\"0.1 s\" elements=\""), std::string::npos) << xml;
  // The simulation element with every setting, though the files may leave some out.
  for (const char* attribute : {"end_time=", "output_interval=", "integrator=", "accuracy=", "step="})
    EXPECT_NE(xml.find(attribute), std::string::npos) << attribute;
}

TEST(ResolveCommand, TheResolvedFileResolvesToItself) {
  const fs::path dir = scratch("resolve_fixed_point");
  fs::create_directories(dir);
  const fs::path first = dir / "first.xml";
  const Outcome write = runApp("resolve " + kCaseB + " --set aux1.stiffness=3e7 -o " + first.string());
  ASSERT_EQ(write.exit_code, 0) << write.output;
  EXPECT_NE(write.output.find("resolved model: " + first.string()), std::string::npos) << write.output;
  const std::string text = readText(first);
  EXPECT_NE(elementLine(text, "race_support", "aux1").find("stiffness=\"3e+07 N/m\""),
            std::string::npos)
      << text;
  const Outcome again = runApp("resolve " + first.string(), Streams::StdoutOnly);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  // Only the comment's source file differs.
  const auto body = [](const std::string& xml) { return xml.substr(xml.find("<rotordrop ")); };
  EXPECT_EQ(body(again.output), body(text));
}

TEST(ResolveCommand, TheFlexibleRotorIsWrittenInItsSourceForm) {
  const Outcome outcome =
      runApp("resolve " + kModels + "/compressor/compressor_rotor.xml", Streams::StdoutOnly);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const std::string& xml = outcome.output;
  EXPECT_NE(xml.find("<rotor name=\"rotor\""), std::string::npos);
  EXPECT_NE(xml.find("<section name=\"nde_touchdown_journal\""), std::string::npos);
  EXPECT_EQ(xml.find("<station"), std::string::npos) << "node stations are derived, not written";
  // 145 mm in the file: the AMB at its position on the rotor.
  EXPECT_NE(elementLine(xml, "magnetic_bearing", "amb_nde").find("rotor=\"rotor\" position=\"0.145 m\""),
            std::string::npos)
      << xml;
  // E 211 GPa with nu 0.3: G = E / (2 (1 + nu)) = 81.15 GPa is written.
  EXPECT_NE(elementLine(xml, "material", "steel").find("shear_modulus=\"81153846153.846"),
            std::string::npos)
      << elementLine(xml, "material", "steel");
}

TEST(ResolveCommand, AnInvalidModelOrSetIsAModelError) {
  const Outcome unknown = runApp("resolve " + kCaseB + " --set aux1.stifness=3e7");
  EXPECT_EQ(unknown.exit_code, 1) << unknown.output;
  EXPECT_NE(unknown.output.find("command line: --set 'aux1.stifness=3e7'"), std::string::npos)
      << unknown.output;
  const fs::path dir = scratch("resolve_invalid");
  fs::create_directories(dir);
  writeText(dir / "bad.xml", "<rotordrop format=\"1\">\n  <station name=\"M1\" mass=\"-1\"/>\n</rotordrop>\n");
  const Outcome bad = runApp("resolve " + (dir / "bad.xml").string() + " -o " + (dir / "out.xml").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("bad.xml:2: "), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "out.xml")) << "nothing written for an invalid model";
  // A folder that does not exist: said, with exit status 1.
  const Outcome nowhere = runApp("resolve " + kCaseB + " -o " + (dir / "no" / "such.xml").string());
  EXPECT_EQ(nowhere.exit_code, 1) << nowhere.output;
  EXPECT_NE(nowhere.output.find("its folder does not exist or is not writable"), std::string::npos)
      << nowhere.output;
}

TEST(ResolveCommand, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runApp("resolve").exit_code, 2);
  EXPECT_EQ(runApp("resolve " + kCaseB + " --set aux1").exit_code, 2);
  EXPECT_EQ(runApp("resolve " + kCaseB + " --frobnicate").exit_code, 2);
  const fs::path dir = scratch("resolve_directory");
  fs::create_directories(dir);
  EXPECT_EQ(runApp("resolve " + kCaseB + " -o " + dir.string()).exit_code, 2);
}

TEST(ResolveCommand, HelpSaysWhatItIsFor) {
  const Outcome help = runApp("resolve --help", Streams::StdoutOnly);
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"usage: rotordrop resolve MODEL.xml", "exactly as the engines see it",
                           "every attribute written, defaults included", "--set", "-o,--out",
                           "exit status", "Writing a model back"})
    EXPECT_NE(help.output.find(text), std::string::npos) << text << " in\n" << help.output;
  const Outcome list = runApp("--help", Streams::StdoutOnly);
  EXPECT_NE(list.output.find("resolve"), std::string::npos) << list.output;
}

}  // namespace
}  // namespace rotordrop::app_test
