// Running studies for real (direct engine, case C cut to 0.13 s):
// the table does not depend on the thread count or on an interruption and a
// resume; failed points are recorded with their reason and the rest complete.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "StudyTestSupport.h"
#include "common/TestDirectory.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/study/StudyReader.h"
#include "rotordrop/study/StudyRunner.h"

namespace rotordrop::study {
namespace {
namespace fs = std::filesystem;

// Case C: the journal bearing is lost with the AMBs, so the shaft lands on the races.
const std::string kModel = std::string(ROTORDROP_MODELS_DIR) + "/cases/C_journal_lost_Kb1e7_Cb1000.xml";

std::string studyXml(const std::string& parameters, const std::string& ensemble = "<ensemble runs=\"2\"/>",
                     const std::string& extra_sets = "") {
  return "<study format=\"1\" model=\"" + kModel + "\" seed=\"11\">\n"
         "<set path=\"simulation.end_time\" value=\"0.13\"/>\n" + extra_sets + parameters + ensemble +
         "\n<metrics names=\"contact1.peak_normal_force_N contact1.drop.whirl_class contact1.first_contact_time_s "
         "rotor.speed_loss_fraction\"/>\n</study>\n";
}

const std::string kGrid =
    "<parameter name=\"Kb\" paths=\"aux1.stiffness aux3.stiffness\" values=\"5e6 1e8\"/>\n"
    "<parameter name=\"Cb\" paths=\"aux1.damping aux3.damping\" values=\"200 1000\"/>\n";

using study_test::readText;
using study_test::withoutWallTimes;

long dataRows(const fs::path& table) {
  const std::string text = readText(table);
  return std::count(text.begin(), text.end(), '\n') - 1;
}

class StudyRun : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::freshTestDirectory("study_run"); }

  StudyDescription write(const std::string& xml) {
    std::ofstream(dir_ / "study.xml") << xml;
    return readStudyFile((dir_ / "study.xml").string());
  }

  StudyRunSummary run(const StudyDescription& s, const std::string& out, int threads, long stop_after = 0) {
    StudyRunOptions o;
    o.out_dir = (dir_ / out).string();
    o.threads = threads;
    o.stop_after_runs = stop_after;
    return runStudy(s, o);
  }

  fs::path dir_;
};

TEST_F(StudyRun, TheTableIsTheSameWithOneAndTwoThreads) {
  const auto s = write(studyXml(kGrid));
  const auto one = run(s, "j1", 1), two = run(s, "j2", 2);
  EXPECT_EQ(one.total_runs, 8);
  EXPECT_EQ(one.failed_runs, 0);
  EXPECT_EQ(two.new_runs, 8);
  const std::string a = readText(dir_ / "j1" / "runs.csv"), b = readText(dir_ / "j2" / "runs.csv");
  EXPECT_EQ(dataRows(dir_ / "j1" / "runs.csv"), 8);
  EXPECT_EQ(withoutWallTimes(a), withoutWallTimes(b));
  EXPECT_EQ(readText(dir_ / "j1" / "points.csv"), readText(dir_ / "j2" / "points.csv"));
  EXPECT_EQ(readText(dir_ / "j1" / "points.json"), readText(dir_ / "j2" / "points.json"));
}

TEST_F(StudyRun, TheUnperturbedRunIsThePlainDropOfItsPointAndThePerturbedOnesDiffer) {
  const auto s = write(studyXml("<parameter name=\"Kb\" paths=\"aux1.stiffness aux3.stiffness\" values=\"1e8\"/>\n"
                                "<parameter name=\"Cb\" paths=\"aux1.damping aux3.damping\" values=\"200\"/>\n",
                                "<ensemble runs=\"3\" size=\"1e-6\"/>"));
  run(s, "out", 2);
  const auto records = readRunsTable(s, (dir_ / "out").string());
  ASSERT_EQ(records.size(), 3u);
  // The same drop made by hand from the model with the point's --set values.
  const ModelDescription model =
      readModelFile(kModel, {{"simulation.end_time", "0.13"}, {"aux1.stiffness", "1e8"}, {"aux3.stiffness", "1e8"},
                             {"aux1.damping", "200"}, {"aux3.damping", "200"}});
  const DropMetrics plain = computeDropMetrics(model, simulateDirect(model));
  ASSERT_TRUE(records[0].ok) << records[0].reason;
  EXPECT_EQ(records[0].metrics[0].number, plain.contacts[0].peak_normal_force_N);
  EXPECT_EQ(records[0].metrics[2].number, plain.contacts[0].first_contact_time_s);
  // 1 um at the drop moves the first contact time of the perturbed runs.
  EXPECT_NE(records[1].metrics[2].number, records[0].metrics[2].number);
  EXPECT_NE(records[2].metrics[2].number, records[1].metrics[2].number);
  EXPECT_NE(records[1].seed, records[2].seed);
}

TEST_F(StudyRun, AnEnsembleOfATriggeredDropSaysItHasNoTimeToPerturbAt) {
  // The only failure is an overload trip: when the machine drops is known
  // only in the run, so the perturbed members cannot be placed at the drop.
  std::ofstream(dir_ / "trip.xml") << R"(<rotordrop format="1">
  <gravity x="9.81" y="0"/>
  <station name="m" mass="1" polar_inertia="0.01" shaft_radius="0.02" spin="100"/>
  <magnetic_bearing name="amb" station="m" stiffness="1e4" damping="0"/>
  <failure elements="amb" trigger="channel" channel="amb.force_x" above="4.905" delay="0.002"/>
  <simulation end_time="0.02" output_interval="1e-4" integrator="dormand-prince" accuracy="1e-8"/>
</rotordrop>
)";
  const auto s = write("<study format=\"1\" model=\"" + (dir_ / "trip.xml").string() +
                       "\" seed=\"3\">\n<parameter name=\"k\" paths=\"amb.stiffness\" values=\"1e4\"/>\n"
                       "<ensemble runs=\"2\" body=\"m\"/>\n"
                       "<metrics names=\"rotor.speed_loss_fraction\"/>\n</study>\n");
  const auto summary = run(s, "out", 1);
  EXPECT_EQ(summary.total_runs, 2);
  const auto r = readRunsTable(s, (dir_ / "out").string());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].ok) << r[0].reason;
  EXPECT_FALSE(r[1].ok);
  EXPECT_NE(r[1].reason.find("set off by a <failure trigger=...>"), std::string::npos) << r[1].reason;
}

TEST_F(StudyRun, InvalidAndDivergingPointsAreRecordedWithTheirReasonAndTheOthersComplete) {
  const auto s = write(studyXml(
      "<parameter name=\"step\" paths=\"simulation.step\" values=\"1e-5 1e-3\"/>\n"
      "<parameter name=\"Kb\" paths=\"aux1.stiffness\" values=\"1e7 -1\"/>\n",
      "<ensemble runs=\"1\"/>", "<set path=\"simulation.integrator\" value=\"rk4\"/>\n"));
  const auto summary = run(s, "out", 2);
  EXPECT_EQ(summary.total_runs, 4);
  EXPECT_EQ(summary.failed_runs, 3);
  const auto r = readRunsTable(s, (dir_ / "out").string());
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].ok) << r[0].reason;
  EXPECT_GT(r[0].metrics[0].number, 0);
  for (int i : {1, 3}) {
    EXPECT_FALSE(r[i].ok);
    EXPECT_NE(r[i].reason.find("invalid model at this point's values: <race_support name=\"aux1\"> attribute 'stiffness' is -1"),
              std::string::npos)
        << r[i].reason;
  }
  EXPECT_FALSE(r[2].ok);
  EXPECT_NE(r[2].reason.find("simulation failed"), std::string::npos) << r[2].reason;
  EXPECT_NE(r[2].reason.find("non-finite"), std::string::npos) << r[2].reason;
  // The statistics say so per point.
  const std::string points = readText(dir_ / "out" / "points.csv");
  EXPECT_NE(points.find("\n0,1e-05,10000000,1,0,"), std::string::npos) << points;
  EXPECT_NE(points.find("\n2,0.001,10000000,1,1,"), std::string::npos) << points;
}

TEST_F(StudyRun, AResumeAfterAnInterruptionEndsWithTheSameTable) {
  const auto s = write(studyXml(kGrid));
  run(s, "whole", 2);
  const auto first = run(s, "cut", 2, 3);
  EXPECT_EQ(first.new_runs, 3);
  EXPECT_FALSE(fs::exists(dir_ / "cut" / "points.csv"));  // not before the table is complete
  // A power cut in the middle of writing a row leaves half of it.
  std::ofstream(dir_ / "cut" / "runs.csv", std::ios::app) << "3,1,1234,5e6,10";
  const auto second = run(s, "cut", 1);
  EXPECT_EQ(second.resumed_runs, 3);
  EXPECT_EQ(second.new_runs, 5);
  EXPECT_EQ(withoutWallTimes(readText(dir_ / "cut" / "runs.csv")), withoutWallTimes(readText(dir_ / "whole" / "runs.csv")));
  EXPECT_EQ(readText(dir_ / "cut" / "points.csv"), readText(dir_ / "whole" / "points.csv"));
}

TEST_F(StudyRun, ATableOfAnotherStudyIsNotResumed) {
  const auto s = write(studyXml(kGrid));
  run(s, "out", 2, 2);
  const auto other = write(studyXml(
      "<parameter name=\"Kb\" paths=\"aux1.stiffness aux3.stiffness\" values=\"4e6 1e8\"/>\n"
      "<parameter name=\"Cb\" paths=\"aux1.damping aux3.damping\" values=\"200 1000\"/>\n"));
  try {
    run(other, "out", 1);
    ADD_FAILURE() << "resumed a table of other parameter values";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("runs.csv:"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("the study file changed"), std::string::npos) << error.what();
  }
}

TEST_F(StudyRun, ASetTheModelRejectsIsAnErrorAtItsLineOfTheStudy) {
  // Line 3 of the file: the <set> after the end time.
  const auto s = write(studyXml(kGrid, "<ensemble runs=\"1\"/>", "<set path=\"aux1.stifness\" value=\"1e7\"/>\n"));
  try {
    run(s, "out", 1);
    ADD_FAILURE() << "accepted a <set> of an attribute the model does not have";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), (dir_ / "study.xml").string());
    EXPECT_EQ(error.line(), 3) << error.what();
    EXPECT_NE(std::string(error.what()).find("stifness"), std::string::npos) << error.what();
  }
}

TEST_F(StudyRun, AnUnknownMetricIsAnErrorAtTheMetricsLine) {
  std::string xml = studyXml(kGrid);
  xml.replace(xml.find("rotor.speed_loss_fraction"), 25, "contact1.whirl_class");
  const auto s = write(xml);
  try {
    run(s, "out", 1);
    ADD_FAILURE() << "accepted an unknown metric";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.line(), s.metrics_line);
    EXPECT_NE(std::string(error.what()).find("contact1.drop.whirl_class"), std::string::npos) << error.what();
  }
}

TEST_F(StudyRun, KillingTheProgramMidStudyAndStartingItAgainEndsWithTheSameTable) {
  const std::string values = "<parameter name=\"Kb\" paths=\"aux1.stiffness aux3.stiffness\" values=\"5e6 1e7 2e7 5e7 1e8\"/>\n"
                             "<parameter name=\"Cb\" paths=\"aux1.damping aux3.damping\" values=\"200 1000\"/>\n";
  const auto s = write(studyXml(values, "<ensemble runs=\"3\"/>"));
  run(s, "reference", 2);
  const fs::path out = dir_ / "killed";
  const std::string study_file = (dir_ / "study.xml").string(), out_dir = out.string();
  auto start = [&] {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl(ROTORDROP_APP, ROTORDROP_APP, "study", study_file.c_str(), "--out", out_dir.c_str(), "-j", "1",
              "--no-plot", "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  };
  const pid_t pid = start();
  ASSERT_GT(pid, 0);
  // Kill it once a few rows are in: 30 runs of about 25 ms each leave time.
  for (int i = 0; i < 20000 && (!fs::exists(out / "runs.csv") || dataRows(out / "runs.csv") < 4); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it was killed";
  const long rows_at_kill = dataRows(out / "runs.csv");
  EXPECT_GE(rows_at_kill, 4);
  EXPECT_LT(rows_at_kill, 30);
  EXPECT_FALSE(fs::exists(out / "points.csv"));

  const pid_t again = start();
  ASSERT_GT(again, 0);
  ::waitpid(again, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(withoutWallTimes(readText(out / "runs.csv")), withoutWallTimes(readText(dir_ / "reference" / "runs.csv")));
  EXPECT_EQ(readText(out / "points.csv"), readText(dir_ / "reference" / "points.csv"));
}

}  // namespace
}  // namespace rotordrop::study
