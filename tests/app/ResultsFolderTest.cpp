// The results folder as a unit: a run id per run, the default folder name,
// and the private folder that replaces the earlier result whole.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "AppTestSupport.h"
#include "ResultsFolder.h"

namespace rotordrop::app {
namespace {

using namespace rotordrop::app_test;

TEST(RunId, IsSixteenHexDigitsAndDiffersBetweenRuns) {
  std::set<std::string> ids;
  for (int i = 0; i < 1000; ++i) {
    const std::string id = newRunId();
    ASSERT_TRUE(std::regex_match(id, std::regex("[0-9a-f]{16}"))) << id;
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 1000u);
}

TEST(DefaultResultsFolder, NamesTheModelAndTheOverridesInAnyOrder) {
  EXPECT_EQ(defaultResultsFolder("models/cases/C.xml", {}), fs::path("results/C"));
  const fs::path a = defaultResultsFolder("m/C.xml", {{"aux1.stiffness", "5e7"}, {"simulation.step", "1e-5"}});
  const fs::path b = defaultResultsFolder("m/C.xml", {{"simulation.step", "1e-5"}, {"aux1.stiffness", "5e7"}});
  const fs::path c = defaultResultsFolder("m/C.xml", {{"aux1.stiffness", "5e8"}});
  EXPECT_TRUE(std::regex_match(a.string(), std::regex("results/C-[0-9a-f]{8}"))) << a;
  EXPECT_EQ(a, b) << "the same overrides in another order";
  EXPECT_NE(a, c);
  EXPECT_NE(c, fs::path("results/C"));
}

TEST(StagingFolder, LeavesTheEarlierResultUntouchedUntilInstalledThenReplacesItWhole) {
  const fs::path out = scratch("staging_replace") / "OUT";
  writeText(out / "summary.json", "old");
  writeText(out / "drop_figure.png", "figure of an earlier model");
  {
    StagingFolder staging(out);
    EXPECT_EQ(staging.path().parent_path(), fs::absolute(out).parent_path()) << "beside the target";
    writeText(staging.path() / "summary.json", "new");
    writeText(staging.path() / "trajectory.csv", "t [s]\n");
    EXPECT_EQ(readText(out / "summary.json"), "old") << "not yet complete: the earlier result stays";
    staging.install();
  }
  EXPECT_EQ(readText(out / "summary.json"), "new");
  EXPECT_EQ(listing(out), "summary.json trajectory.csv ") << "no stale figure beside the new results";
  EXPECT_EQ(listing(out.parent_path()), "OUT ") << "no temporary or old folder left";
}

TEST(StagingFolder, OfTwoRunsIntoOneFolderTheLastToFinishWinsWhole) {
  const fs::path out = scratch("staging_two_runs") / "OUT";
  StagingFolder first(out), second(out);
  EXPECT_NE(first.path(), second.path()) << "each run has its own private folder";
  writeText(first.path() / "summary.json", "first");
  writeText(first.path() / "first_only.csv", "");
  writeText(second.path() / "summary.json", "second");
  second.install();
  first.install();
  EXPECT_EQ(readText(out / "summary.json"), "first");
  EXPECT_EQ(listing(out), "first_only.csv summary.json ");
  EXPECT_EQ(listing(out.parent_path()), "OUT ");
}

TEST(StagingFolder, IsRemovedWhenTheRunNeverInstallsIt) {
  const fs::path out = scratch("staging_abandoned") / "OUT";
  fs::path private_folder;
  {
    StagingFolder staging(out);
    private_folder = staging.path();
    writeText(staging.path() / "trajectory.csv", "half");
  }
  EXPECT_FALSE(fs::exists(private_folder));
  EXPECT_FALSE(fs::exists(out));
}

TEST(StagingFolder, NeverReplacesAFolderThatHoldsNoResults) {
  const fs::path out = scratch("staging_foreign") / "OUT";
  writeText(out / "thesis.tex", "years of work");
  EXPECT_THROW(checkReplaceable(out), std::runtime_error);
  StagingFolder staging(out);
  writeText(staging.path() / "summary.json", "new");
  EXPECT_THROW(staging.install(), std::runtime_error);
  EXPECT_EQ(readText(out / "thesis.tex"), "years of work");
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  const fs::path file = out.parent_path() / "a_file";
  writeText(file, "x");
  EXPECT_THROW(checkReplaceable(file), std::runtime_error);
  EXPECT_NO_THROW(checkReplaceable(out.parent_path() / "missing"));
}

}  // namespace
}  // namespace rotordrop::app
