// `rotordrop compare` end to end: it passes on a paper case; its exit code is
// 3 when a deterministic quantity exceeds the printed tolerance (forced here
// by an absurdly tight contact-time tolerance), and 1 - not 3 - when nothing
// could be compared because the model is invalid or a run failed.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Case B up to 0.112 s: the drop and the first impacts, about a second per engine.
const std::string kCase = std::string(ROTORDROP_MODELS_DIR) + "/cases/B_journal_lost_Kb1e7_Cb200.xml";
const std::string kShort = " --set simulation.end_time=0.112 --windows 0:0.006,0.006:0.012";

TEST(CompareCommand, PassesOnAPaperCaseAndWritesTheReport) {
  ASSERT_TRUE(std::filesystem::exists(ROTORDROP_APP)) << "build rotordrop_app first: " << ROTORDROP_APP;
  const std::string out = std::string(ROTORDROP_BINARY_DIR) + "/test_compare_output";
  std::filesystem::remove_all(out);
  const CommandResult r = runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + kShort + " --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("contact1 first contact time"), std::string::npos);
  EXPECT_NE(r.output.find("simbody / direct: wall time"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/compare.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/simbody.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/direct.csv"));
}

TEST(CompareCommand, ExitsThreeWhenADeterministicQuantityDiffers) {
  ASSERT_TRUE(std::filesystem::exists(ROTORDROP_APP)) << "build rotordrop_app first: " << ROTORDROP_APP;
  // The engines agree on the first contact time to ~1e-12 s; 1e-16 s cannot hold.
  const CommandResult r =
      runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + kShort + " --tol-contact-time 1e-16 --json");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("\"passed\": false"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"verdict\": \"DIFFERS\""), std::string::npos) << r.output;
}

TEST(CompareCommand, RejectsBadUsage) {
  ASSERT_TRUE(std::filesystem::exists(ROTORDROP_APP));
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare").exit_code, 2);
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --windows 0.2:0.1").exit_code, 2);
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --bogus").exit_code, 2);
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --set aux1.stiffness").exit_code, 2);
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --accuracy=0").exit_code, 2);
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --perturbations 2.5").exit_code, 2);
}

TEST(CompareCommand, ExitsOneNotThreeWhenTheModelIsInvalid) {
  const CommandResult r = runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --set aux1.stiffness=-5");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(runCommand(std::string(ROTORDROP_APP) + " compare /nonexistent/model.xml").exit_code, 1);
}

TEST(CompareCommand, ExitsOneNotThreeWhenARunFails) {
  // A 1e-13 s output grid over 0.3 s cannot be held in memory: the first
  // engine fails before anything is compared.
  const CommandResult r = runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + " --output-interval 1e-13");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(r.output.find("PASS"), std::string::npos) << r.output;
}

}  // namespace

// With perturbations, a metric is robust exactly when each engine's ensemble
// (the unperturbed run and the perturbed ones) passes the design study's
// rule (docs/study-format.md): undefined in every run, or defined in every
// run with max - min within the tolerance. Restated here from the values the
// report itself gives, so that compare and study cannot drift apart.
TEST(CompareCommand, CallsAMetricRobustByTheStudyRule) {
  ASSERT_TRUE(std::filesystem::exists(ROTORDROP_APP));
  const int perturbations = 2;
  const CommandResult r = runCommand(std::string(ROTORDROP_APP) + " compare " + kCase + kShort +
                                     " --perturbations " + std::to_string(perturbations) + " --json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  const auto report = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  int robust = 0, sensitive = 0;
  for (const auto& metric : report.at("metrics")) {
    if (!metric.contains("robust")) continue;
    const double tolerance = metric.at("tolerance").get<double>();
    auto engineIsRobust = [&](const char* base_key, const char* ensemble_key) {
      const auto& base = metric.at(base_key);
      const auto& ensemble = metric.at(ensemble_key);
      const int defined = ensemble.at("count").get<int>() + (base.is_null() ? 0 : 1);
      if (defined == 0) return true;
      if (defined != perturbations + 1) return false;
      const double b = base.get<double>();
      return std::max(ensemble.at("max").get<double>(), b) - std::min(ensemble.at("min").get<double>(), b) <=
             tolerance;
    };
    const bool expected = engineIsRobust("simbody", "simbody_perturbed") && engineIsRobust("direct", "direct_perturbed");
    EXPECT_EQ(metric.at("robust").get<bool>(), expected) << metric.dump();
    (expected ? robust : sensitive) += 1;
  }
  EXPECT_GT(robust, 0) << r.output;
  // The elements' outputs are reported for the same interval: every channel
  // both engines write (case B: 3 bearings and 2 supports, 12 channels).
  const auto& channels = report.at("channels_before_first_impact");
  EXPECT_EQ(channels.size(), 12u) << channels.dump();
  bool has_amb1 = false;
  for (const auto& c : channels) has_amb1 = has_amb1 || c.at("channel") == "amb1.force_x";
  EXPECT_TRUE(has_amb1) << channels.dump();
}
