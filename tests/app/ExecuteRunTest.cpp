// What `rotordrop run` does after parsing, driven with a synthetic engine,
// synthetic validity warnings and failing figures: which files a run leaves,
// and which exit code it returns.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "AppTestSupport.h"
#include "Command.h"
#include "FailureHints.h"
#include "RunCommand.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop::app {
namespace {

using namespace rotordrop::app_test;

class ExecuteRun : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = readModelFile(kCaseC);
    settings_.model_path = kCaseC;
    settings_.quiet = true;
    steps_.simulate = [this] { return restingTrajectory(model_, 0.2); };
    steps_.metrics = [this](const Trajectory& t) {
      seen_run_id_ = t.statistics.run_id;
      DropMetrics metrics = computeDropMetrics(model_, t);
      metrics.warnings = warnings_;
      return metrics;
    };
    steps_.draw_figures = [](const std::string& dir) { writeText(fs::path(dir) / "drop_figure.png", "png"); };
  }

  int execute() { return executeRun(model_, settings_, steps_, out_, err_); }

  ModelDescription model_;
  RunSettings settings_;
  RunSteps steps_;
  std::vector<ValidityWarning> warnings_;
  std::string seen_run_id_;
  std::stringstream out_, err_;
};

TEST_F(ExecuteRun, CompleteRunHasARunIdBeforeAnythingIsWritten) {
  settings_.out_dir = scratch("execute_complete");
  ASSERT_EQ(execute(), kExitSuccess) << err_.str();
  EXPECT_TRUE(std::regex_match(seen_run_id_, std::regex("[0-9a-f]{16}"))) << seen_run_id_;
  EXPECT_EQ(listing(settings_.out_dir), "resolved_model.xml summary.json trajectory.csv ");
  EXPECT_EQ(err_.str(), "");
}

TEST_F(ExecuteRun, FailedSimulationLeavesThePartialTrajectoryAndTheMessageInsteadOfAnEarlierResult) {
  settings_.out_dir = scratch("execute_failed");
  writeText(settings_.out_dir / "summary.json", "{\"title\": \"an earlier, complete run\"}");
  writeText(settings_.out_dir / "drop_figure.png", "earlier figure");
  steps_.simulate = [this]() -> Trajectory {
    Trajectory partial = restingTrajectory(model_, 0.05);  // 51 samples
    throw SimulationFailed("state is not finite at t = 0.0512 s (M1.x); reduce simulation.step", 0.0512,
                           partial);
  };
  EXPECT_EQ(execute(), kExitFailure);
  EXPECT_EQ(listing(settings_.out_dir), "FAILED.txt resolved_model.xml trajectory.partial.csv ")
      << "no summary.json and no figure of the earlier run beside a failed one";
  std::ifstream csv(settings_.out_dir / "trajectory.partial.csv");
  std::vector<std::string> races;
  for (const auto& race : model_.races) races.push_back(race.name);
  const Trajectory read_back = readTrajectoryCsv(csv, "trajectory.partial.csv", races);
  EXPECT_EQ(read_back.samples.size(), 51u);
  const std::string failed = readText(settings_.out_dir / "FAILED.txt");
  EXPECT_NE(failed.find("state is not finite at t = 0.0512 s"), std::string::npos) << failed;
  EXPECT_NE(failed.find(kCaseC), std::string::npos) << failed;
  EXPECT_NE(err_.str().find("state is not finite"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("trajectory.partial.csv"), std::string::npos) << err_.str();
}

TEST_F(ExecuteRun, OtherRunFailuresInstallNothing) {
  settings_.out_dir = scratch("execute_throws") / "OUT";
  writeText(settings_.out_dir / "summary.json", "earlier");
  steps_.simulate = []() -> Trajectory { throw std::bad_alloc(); };
  EXPECT_THROW(execute(), std::bad_alloc);
  EXPECT_EQ(readText(settings_.out_dir / "summary.json"), "earlier");
  EXPECT_EQ(listing(settings_.out_dir.parent_path()), "OUT ") << "no private folder left";
}

TEST_F(ExecuteRun, WarningsArePrintedAndFailTheRunOnlyWithStrict) {
  warnings_ = {{"penetration_beyond_limit", "contact1", 0.1034, "penetration 31 um exceeds 10 % of c"},
               {"energy_drift", "", std::nan(""), "energy grew by 3 %"}};
  settings_.out_dir = scratch("execute_warnings");
  EXPECT_EQ(execute(), kExitSuccess);
  EXPECT_NE(err_.str().find("warning: penetration_beyond_limit (contact1, t = 0.1034 s): penetration 31 um"),
            std::string::npos)
      << err_.str();
  EXPECT_NE(err_.str().find("warning: energy_drift: energy grew by 3 %"), std::string::npos) << err_.str();

  err_.str("");
  settings_.strict = true;
  EXPECT_EQ(execute(), kExitFailure);
  EXPECT_NE(err_.str().find("error (--strict): penetration_beyond_limit (contact1, t = 0.1034 s)"),
            std::string::npos)
      << err_.str();
  EXPECT_EQ(listing(settings_.out_dir), "resolved_model.xml summary.json trajectory.csv ") << "results written all the same";
}

TEST(ReportValidityWarnings, NoWarningsPassEvenWithStrict) {
  std::stringstream err;
  EXPECT_EQ(reportValidityWarnings({}, true, err), kExitSuccess);
  EXPECT_EQ(err.str(), "");
}

TEST_F(ExecuteRun, FiguresAreDrawnIntoTheUnitBeforeItIsInstalled) {
  settings_.out_dir = scratch("execute_figures");
  settings_.plot = true;
  bool target_existed_while_drawing = true;
  steps_.draw_figures = [&](const std::string& dir) {
    target_existed_while_drawing = fs::exists(settings_.out_dir);
    EXPECT_TRUE(fs::exists(fs::path(dir) / "summary.json")) << "figures read the new summary";
    writeText(fs::path(dir) / "drop_figure.png", "png");
  };
  EXPECT_EQ(execute(), kExitSuccess) << err_.str();
  EXPECT_FALSE(target_existed_while_drawing);
  EXPECT_EQ(listing(settings_.out_dir), "drop_figure.png resolved_model.xml summary.json trajectory.csv ");
}

TEST_F(ExecuteRun, FailedFiguresStillInstallTheNumericResultsAndExitFour) {
  settings_.out_dir = scratch("execute_no_figures");
  settings_.plot = true;
  steps_.draw_figures = [](const std::string& dir) {
    throw FigureError("gnuplot is not on PATH; script and data are in " + dir);
  };
  EXPECT_EQ(execute(), kExitFiguresFailed);
  EXPECT_EQ(listing(settings_.out_dir), "resolved_model.xml summary.json trajectory.csv ");
  EXPECT_NE(err_.str().find("gnuplot is not on PATH; script and data are in " + fs::absolute(settings_.out_dir).string()),
            std::string::npos)
      << "the message names the installed folder, not the private one: " << err_.str();
  EXPECT_EQ(err_.str().find(".tmp-"), std::string::npos) << err_.str();

  warnings_ = {{"penetration_beyond_limit", "contact1", 0.1, "too deep"}};
  settings_.strict = true;
  EXPECT_EQ(execute(), kExitFailure) << "invalid results rank above missing figures";
}

TEST_F(ExecuteRun, RefusesToReplaceAFolderThatHoldsNoResultsBeforeSimulating) {
  settings_.out_dir = scratch("execute_foreign");
  writeText(settings_.out_dir / "notes.txt", "mine");
  bool simulated = false;
  steps_.simulate = [&] {
    simulated = true;
    return restingTrajectory(model_, 0.2);
  };
  EXPECT_THROW(execute(), std::runtime_error);
  EXPECT_FALSE(simulated);
  EXPECT_EQ(listing(settings_.out_dir), "notes.txt ");
}

TEST(ParseOverrideArgument, SyntaxErrorsAreUsageErrors) {
  for (const char* text : {"aux1.stiffness", "=5e7", " =5e7", "aux1=5e7", ".stiffness=1", "aux1.=1", "aux1.stiffness="})
    EXPECT_THROW(parseOverrideArgument(text), UsageError) << text;
  const ParameterOverride o = parseOverrideArgument("aux1.stiffness=5e7");
  EXPECT_EQ(o.path, "aux1.stiffness");
  EXPECT_EQ(o.value, "5e7");
  EXPECT_EQ(parseOverrideArgument("gravity.y=-9.81").value, "-9.81");
}

TEST(FailureHints, NameTheSettingsLikelyAtFault) {
  const std::string advance =
      failureHint(std::runtime_error("SimTK Exception thrown at TimeStepper.cpp:123:\n  Unable to advance time past 0."));
  EXPECT_NE(advance.find("simulation.accuracy"), std::string::npos) << advance;
  EXPECT_NE(advance.find("simulation.step"), std::string::npos) << advance;
  EXPECT_NE(advance.find("contact stiffness"), std::string::npos) << advance;
  const std::string underflow = failureHint(std::runtime_error("CPodes: step size underflow at t = 0.1"));
  EXPECT_NE(underflow.find("simulation.accuracy"), std::string::npos) << underflow;
  const std::string memory = failureHint(std::bad_alloc());
  EXPECT_NE(memory.find("simulation.output_interval"), std::string::npos) << memory;
  EXPECT_NE(failureMessage(std::bad_alloc()).find("std::bad_alloc"), std::string::npos)
      << "the original message is kept";
  EXPECT_EQ(failureHint(std::runtime_error("cannot write results/x/summary.json")), "");
}

}  // namespace
}  // namespace rotordrop::app
