// "rotordrop plot" on a synthetic results folder: figures are written, and
// missing gnuplot or missing files give a clear message and a non-zero exit.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"

namespace rotordrop {
namespace {
using namespace rotordrop::testing;

long fileSize(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0 ? static_cast<long>(status.st_size) : -1;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CommandResult {
  int exit_status = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command line, capturing both streams.
CommandResult runShell(const std::string& command_line) {
  CommandResult result;
  FILE* pipe = ::popen((command_line + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  const int status = ::pclose(pipe);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A fresh folder under the build tree.
std::string freshFolder(const std::string& name) {
  const std::string dir = std::string(ROTORDROP_BINARY_DIR) + "/test_plot_" + name;
  runShell("rm -rf '" + dir + "' && mkdir -p '" + dir + "'");
  return dir;
}

// A short synthetic drop: M1 and M3 fall at the drop, M1 bouncing on the
// bottom of race1, M3 whirling backward in race3; M2 keeps a small orbit.
void writeResultsFolder(const std::string& dir, bool with_summary, bool with_trajectory) {
  const auto model = syntheticModel();
  const auto trajectory = makeTrajectory(model, 2e-4, 0.3, [](int i, TrajectorySample& sample) {
    const double t = i * 2e-4;
    const double unbalance = 2e-6;
    sample.stations[1].x_m = 5e-6 + unbalance * std::cos(2303.8 * t);
    sample.stations[1].y_m = unbalance * std::sin(2303.8 * t);
    if (t < kDropTime_s) return;
    const double after = t - kDropTime_s;
    const double bounce = std::abs(std::cos(2 * kPi * 15 * after));
    sample.stations[0].x_m = kAuxClearance_m * (0.6 + 0.45 * bounce);
    sample.stations[0].y_m = 20e-6 * std::sin(2 * kPi * 7 * after);
    const double penetration = std::hypot(sample.stations[0].x_m, sample.stations[0].y_m) -
                               kAuxClearance_m;
    sample.contacts[0].penetration_m = penetration;
    sample.contacts[0].normal_force_N = penetration > 0 ? 5e8 * penetration : 0.0;
    const double psi = -2 * kPi * 40 * after;
    sample.stations[2].x_m = 1.0002 * kAuxClearance_m * std::cos(psi);
    sample.stations[2].y_m = 1.0002 * kAuxClearance_m * std::sin(psi);
    sample.contacts[2].penetration_m = 0.0002 * kAuxClearance_m;
    sample.contacts[2].normal_force_N = 20e3;
    sample.races[0].spin_rad_s = 3000 * (1 - std::exp(-after / 0.02));
    sample.races[1].spin_rad_s = 1500 * (1 - std::exp(-after / 0.05));
    for (auto& station : sample.stations) station.spin_rad_s -= 300 * after;
  });
  if (with_trajectory) {
    std::ofstream csv(trajectoryPath(dir));
    writeTrajectoryCsv(trajectory, csv);
  }
  if (with_summary) {
    std::ofstream json(summaryPath(dir));
    writeRunSummaryJson(json, model, trajectory, computeDropMetrics(model, trajectory));
  }
}

TEST(PlotCommand, WritesNonEmptyPngAndSvgAndKeepsTheScript) {
  if (findExecutableOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = freshFolder("complete");
  writeResultsFolder(dir, true, true);
  const auto result = runShell(std::string("'") + ROTORDROP_APP + "' plot '" + dir + "'");
  ASSERT_EQ(result.exit_status, 0) << result.output;
  EXPECT_GT(fileSize(dir + "/drop_figure.png"), 10000) << result.output;
  EXPECT_GT(fileSize(dir + "/drop_figure.svg"), 10000) << result.output;
  const std::string script = readFile(dir + "/drop_figure.gp");
  // The script names the case and its parameters and draws the clearance circle.
  EXPECT_NE(script.find("synthetic drop"), std::string::npos);
  EXPECT_NE(script.find("Kb = 1e+07 N/m"), std::string::npos);
  EXPECT_NE(script.find("clearance 200 µm"), std::string::npos);
  EXPECT_NE(script.find("M3 normal contact force"), std::string::npos);
  // The SVG is a real drawing with the panel titles in it.
  const std::string svg = readFile(dir + "/drop_figure.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("race spin"), std::string::npos);
}

TEST(PlotCommand, MissingGnuplotIsAClearErrorNotACrash) {
  const std::string dir = freshFolder("no_gnuplot");
  writeResultsFolder(dir, true, true);
  // An empty PATH directory: the app is called by its full path, gnuplot is
  // not found.
  const std::string empty_bin = dir + "/empty_bin";
  runShell("mkdir -p '" + empty_bin + "'");
  const auto result = runShell("PATH='" + empty_bin + "' '" + ROTORDROP_APP + "' plot '" + dir + "'");
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("gnuplot was not found on PATH"), std::string::npos)
      << result.output;
  // The script and data are there for a later run.
  EXPECT_GT(fileSize(dir + "/drop_figure.gp"), 0);
  EXPECT_GT(fileSize(dir + "/drop_figure.dat"), 0);
}

TEST(PlotCommand, FailingGnuplotIsReportedWithItsOutput) {
  const std::string dir = freshFolder("gnuplot_fails");
  writeResultsFolder(dir, true, true);
  // A stand-in gnuplot that complains and fails.
  const std::string bin = dir + "/fake_bin";
  runShell("mkdir -p '" + bin + "' && printf '#!/bin/sh\\necho \"line 7: no such terminal\" >&2\\nexit 3\\n' > '" +
           bin + "/gnuplot' && chmod +x '" + bin + "/gnuplot'");
  const auto result = runShell("PATH='" + bin + ":/usr/bin:/bin' '" + ROTORDROP_APP + "' plot '" + dir + "'");
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("gnuplot failed (exit status 3)"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("line 7: no such terminal"), std::string::npos) << result.output;
}

TEST(FigureData, ColumnsInPlotUnits) {
  // One sample with known SI values: the data row must carry them in um, rpm
  // and kN, in the columns the header names.
  const auto model = syntheticModel();
  const auto trajectory = makeTrajectory(model, 1e-3, 0.0, [](int, TrajectorySample& sample) {
    sample.stations[0].x_m = 100e-6;
    sample.stations[0].y_m = -20e-6;
    sample.stations[0].spin_rad_s = 2 * kPi * 100;  // 6000 rpm
    sample.races[1].spin_rad_s = 2 * kPi * 10;      // 600 rpm
    sample.contacts[2].normal_force_N = 80e3;
    sample.contacts[2].penetration_m = 160e-6;
  });
  std::ostringstream summary;
  writeRunSummaryJson(summary, model, trajectory, computeDropMetrics(model, trajectory));
  const std::string path = std::string(ROTORDROP_BINARY_DIR) + "/figure_data_test.json";
  { std::ofstream(path) << summary.str(); }
  const auto info = readResultsInfo(path);
  std::remove(path.c_str());
  std::ostringstream data;
  writeFigureData(data, info, trajectory);
  std::istringstream lines(data.str());
  std::string header, comment, row;
  std::getline(lines, comment);
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_NE(header.find("2 M1.x [um], 3 M1.y [um], 4 M1.spin [rpm]"), std::string::npos) << header;
  EXPECT_NE(header.find("16 race3.spin [rpm]"), std::string::npos) << header;
  EXPECT_NE(header.find("21 aux3.normal_force [kN], 22 aux3.penetration [um]"), std::string::npos)
      << header;
  std::istringstream values(row);
  std::vector<double> columns;
  for (double v; values >> v;) columns.push_back(v);
  ASSERT_EQ(columns.size(), 22u) << row;
  EXPECT_DOUBLE_EQ(columns[0], 0.0);
  EXPECT_NEAR(columns[1], 100.0, 1e-9);
  EXPECT_NEAR(columns[2], -20.0, 1e-9);
  EXPECT_NEAR(columns[3], 6000.0, 1e-6);
  EXPECT_NEAR(columns[15], 600.0, 1e-6);
  EXPECT_NEAR(columns[20], 80.0, 1e-9);
  EXPECT_NEAR(columns[21], 160.0, 1e-9);
}

TEST(PlotCommand, IncompleteFolderNamesTheMissingFile) {
  const std::string dir = freshFolder("incomplete");
  writeResultsFolder(dir, true, false);
  const auto result = runShell(std::string("'") + ROTORDROP_APP + "' plot '" + dir + "'");
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("is incomplete"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("trajectory.csv is missing"), std::string::npos) << result.output;

  const std::string no_summary = freshFolder("no_summary");
  writeResultsFolder(no_summary, false, true);
  const auto second = runShell(std::string("'") + ROTORDROP_APP + "' plot '" + no_summary + "'");
  EXPECT_EQ(second.exit_status, 1) << second.output;
  EXPECT_NE(second.output.find("summary.json is missing"), std::string::npos) << second.output;

  const auto absent = runShell(std::string("'") + ROTORDROP_APP + "' plot '" + dir + "/nowhere'");
  EXPECT_EQ(absent.exit_status, 1) << absent.output;
  EXPECT_NE(absent.output.find("does not exist"), std::string::npos) << absent.output;
}

TEST(PlotCommand, CorruptSummaryIsReportedWithTheFileName) {
  const std::string dir = freshFolder("corrupt");
  writeResultsFolder(dir, true, true);
  { std::ofstream(summaryPath(dir)) << "{\"format\": \"rotordrop-summary-1\", \"title\": "; }
  const auto result = runShell(std::string("'") + ROTORDROP_APP + "' plot '" + dir + "'");
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("summary.json"), std::string::npos) << result.output;
}

TEST(PlotCommand, BadUsageExitsWithTwo) {
  const auto none = runShell(std::string("'") + ROTORDROP_APP + "' plot");
  EXPECT_EQ(none.exit_status, 2) << none.output;
  EXPECT_NE(none.output.find("missing RESULTS_DIR"), std::string::npos) << none.output;
  const auto option = runShell(std::string("'") + ROTORDROP_APP + "' plot --colour dir");
  EXPECT_EQ(option.exit_status, 2) << option.output;
  const auto help = runShell(std::string("'") + ROTORDROP_APP + "' plot --help");
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_NE(help.output.find("usage: rotordrop plot RESULTS_DIR"), std::string::npos);
}

}  // namespace
}  // namespace rotordrop
