// "rotordrop plot" on a synthetic results folder: figures are written, and
// missing gnuplot or missing files give a clear message and a non-zero exit.
// A results folder may come from someone else: no text in it can run a
// command through the gnuplot script, files of two runs or damaged files are
// refused, planted symbolic links are not written through, and figures that
// gnuplot left incomplete (a full disk) are reported.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/FigureDataOf.h"
#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/analysis/TouchdownFigure.h"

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

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string plotCommand(const std::string& dir) {
  return std::string("'") + ROTORDROP_APP + "' plot '" + dir + "'";
}

// A short synthetic drop: M1 and M3 fall at the drop, M1 bouncing on the
// bottom of race1, M3 whirling backward in race3; M2 keeps a small orbit.
void writeResultsFolder(const std::string& dir, bool with_summary, bool with_trajectory,
                        const std::string& summary_run_id = "", const std::string& csv_run_id = "") {
  const auto model = syntheticModel();
  auto trajectory = makeTrajectory(model, 2e-4, 0.3, [](int i, TrajectorySample& sample) {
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
    trajectory.statistics.run_id = csv_run_id;
    std::ofstream csv(trajectoryPath(dir));
    writeTrajectoryCsv(trajectory, csv);
  }
  if (with_summary) {
    trajectory.statistics.run_id = summary_run_id;
    std::ofstream json(summaryPath(dir));
    writeRunSummaryJson(json, model, trajectory, computeDropMetrics(model, trajectory));
  }
}

// Text meant to run a command if it reached gnuplot unquoted: backticks
// (which gnuplot substitutes inside double quotes), $(...), quotes of both
// kinds to break out of a string literal, a newline to start a new command,
// a backslash, a macro and enhanced-text markup.
struct HostileText {
  std::string title = "case `touch PWNED_title` $(touch PWNED_dollar) \\ @title_text {x^2_y} &\n"
                      "system('touch PWNED_newline')";
  std::string parameters = "Kb = `touch PWNED_parameters`";
  std::string engine = "simbody'; system('touch PWNED_engine'); '";
  std::string integrator = "RK\" . system(\"touch PWNED_integrator\") . \"";
  std::string station = "M1`touch PWNED_station`";
  std::string race = "race1'.system('touch PWNED_race').'";
  std::string contact = "aux1\"`touch PWNED_contact`\"";
};

// Puts the hostile text into a results folder's summary.json (title,
// parameters, engine, integrator, M1, race1 and aux1's names) and renames
// the same columns in trajectory.csv, so that the two still match.
void makeFolderHostile(const std::string& dir, const HostileText& hostile) {
  std::ifstream summary_in(summaryPath(dir));
  auto summary = nlohmann::json::parse(summary_in);
  summary_in.close();
  summary["title"] = hostile.title;
  summary["parameters"] = hostile.parameters;
  summary["run"]["engine"] = hostile.engine;
  summary["run"]["integrator"] = hostile.integrator;
  auto& model = summary["model"];
  model["stations"][0]["name"] = hostile.station;
  model["races"][0]["name"] = hostile.race;
  for (auto& contact : model["contacts"]) {
    if (contact["name"] == "aux1") contact["name"] = hostile.contact;
    if (contact["station"] == "M1") contact["station"] = hostile.station;
    if (contact["race"] == "race1") contact["race"] = hostile.race;
  }
  writeText(summaryPath(dir), summary.dump(2));

  std::string csv = readFile(trajectoryPath(dir));
  const auto header_end = csv.find('\n');
  std::string header = csv.substr(0, header_end);
  auto rename = [&](const std::string& from, const std::string& to) {
    for (auto at = header.find(from); at != std::string::npos; at = header.find(from, at + to.size()))
      header.replace(at, from.size(), to);
  };
  rename("M1.", hostile.station + ".");
  rename("race1.", hostile.race + ".");
  rename("aux1.", hostile.contact + ".");
  writeText(trajectoryPath(dir), header + csv.substr(header_end));
}

// Files in dir whose name starts with PWNED.
std::vector<std::string> pwnedFiles(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().rfind("PWNED", 0) == 0)
      found.push_back(entry.path().filename().string());
  return found;
}

// A stand-in gnuplot that writes the given PNG and SVG content (and a whole
// PDF) under its script's name and exits 0, as gnuplot does when the disk
// fills up under it.
std::string fakeGnuplot(const std::string& dir, const std::string& png, const std::string& svg) {
  const std::string bin = dir + "/fake_bin";
  std::filesystem::create_directories(bin);
  writeText(bin + "/figure.png", png);
  writeText(bin + "/figure.svg", svg);
  writeText(bin + "/figure.pdf", "%PDF-1.5\n1 0 obj\nendobj\n%%EOF\n");
  writeText(bin + "/gnuplot", "#!/bin/sh\nbase=$(basename \"$1\" .gp)\n"
                              "for f in png svg pdf; do cp '" + bin + "/figure.'$f \"$base.$f\"; done\n"
                              "echo 'fake gnuplot done'\nexit 0\n");
  std::filesystem::permissions(bin + "/gnuplot", std::filesystem::perms::owner_all);
  return bin;
}

// The smallest whole-looking PNG: signature, and the IEND chunk at the end.
const std::string kPngStart("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
const std::string kPngEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
const std::string kGoodPng = kPngStart + std::string(100, 'x') + kPngEnd;
const std::string kGoodSvg = "<?xml version=\"1.0\"?>\n<svg>\n</svg>\n";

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
  // Every figure in every format, whole (figureDefect) and not a blank page.
  for (const char* figure : {"drop_figure", "touchdown_figure"})
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      const std::string path = dir + "/" + figure + extension;
      EXPECT_EQ(figureDefect(path), "") << path;
      EXPECT_GT(fileSize(path), 10000) << path;
    }
  // The touchdown figure has each panel for each contact.
  const std::string touchdown = readFile(dir + "/touchdown_figure.svg");
  for (const char* title : {"aux1: absolute orbit after the drop", "aux1: M1 relative to race1 after the drop",
                            "journal: M2 relative to housing after the drop",
                            "aux3: contact force around the ring [kN]",
                            "aux3: whirl spectrum of the relative orbit", "aux1: first impact at"})
    EXPECT_NE(touchdown.find(title), std::string::npos) << title;
  EXPECT_GT(fileSize(dir + "/touchdown_spectrum.dat"), 10000);
}

TEST(PlotCommand, AShortRunDrawsEveryFigure) {
  // A real drop (case C: AMBs and journal bearing lost), cut short 30 ms
  // after the failure, through `run --plot`: the figures are drawn from what
  // an engine wrote, not from a synthetic folder.
  if (findExecutableOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = freshFolder("short_run") + "/out";
  const auto result = runShell(std::string("'") + ROTORDROP_APP + "' run '" + ROTORDROP_MODELS_DIR +
                               "/cases/C_journal_lost_Kb1e7_Cb1000.xml' --engine direct --end-time 130ms --out '" + dir +
                               "' --plot --quiet");
  ASSERT_EQ(result.exit_status, 0) << result.output;
  for (const char* figure : {"drop_figure", "touchdown_figure"})
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      const std::string path = dir + "/" + figure + extension;
      EXPECT_EQ(figureDefect(path), "") << path;
      EXPECT_GT(fileSize(path), 10000) << path;
    }
  EXPECT_GT(fileSize(dir + "/touchdown_spectrum.dat"), 1000);
  const std::string svg = readFile(dir + "/touchdown_figure.svg");
  // The shaft reaches both races and the bore within 30 ms of the failure.
  for (const char* contact : {"contact1", "contact3", "jb_bore"})
    EXPECT_NE(svg.find(std::string(contact) + ": first impact at"), std::string::npos) << contact;
}

TEST(PlotCommand, PanelsAreWrittenOnePerFileForEachContact) {
  if (findExecutableOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = freshFolder("panels");
  writeResultsFolder(dir, true, true);
  const auto result = runShell(plotCommand(dir) + " --panel orbit-relative --panel whirl-spectrum");
  ASSERT_EQ(result.exit_status, 0) << result.output;
  for (const char* panel : {"orbit-relative", "whirl-spectrum"})
    for (const char* contact : {"aux1", "journal", "aux3"})
      for (const char* extension : {".png", ".svg", ".pdf"}) {
        const std::string path = dir + "/" + panel + "_" + contact + extension;
        EXPECT_EQ(figureDefect(path), "") << path;
        EXPECT_GT(fileSize(path), 5000) << path;
        EXPECT_NE(result.output.find(path), std::string::npos) << result.output;
      }
  EXPECT_EQ(fileSize(dir + "/force-polar_aux1.png"), -1) << "only the panels asked for";
  // Every panel name the help lists is accepted; another is a usage error.
  const auto help = runShell(std::string("'") + ROTORDROP_APP + "' plot --help");
  for (const auto& panel : touchdownPanels())
    EXPECT_NE(help.output.find("  " + panel.name + " "), std::string::npos) << help.output;
  const auto unknown = runShell(plotCommand(dir) + " --panel orbit-sideways");
  EXPECT_EQ(unknown.exit_status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("orbit-sideways"), std::string::npos) << unknown.output;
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
  const test::FigureData figure = test::figureDataOf(model, trajectory, "figure_data_test");
  const std::string& header = figure.header;
  EXPECT_NE(header.find("2 M1.x [um], 3 M1.y [um], 4 M1.spin [rpm]"), std::string::npos) << header;
  EXPECT_NE(header.find("16 race3.spin [rpm]"), std::string::npos) << header;
  EXPECT_NE(header.find("21 aux3.normal_force [kN], 22 aux3.penetration [um]"), std::string::npos)
      << header;
  const std::vector<double>& columns = figure.rows.at(0);
  ASSERT_EQ(columns.size(), 22u);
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

TEST(PlotCommand, HostileTextInTheFolderRunsNoCommand) {
  if (findExecutableOnPath("gnuplot").empty())
    GTEST_SKIP() << "gnuplot is not installed: the script is checked by "
                    "FigureScript.UserTextStaysInsideSingleQuotes only";
  const std::string dir = freshFolder("hostile");
  writeResultsFolder(dir, true, true);
  const HostileText hostile;
  makeFolderHostile(dir, hostile);
  const auto result = runShell("cd '" + dir + "' && " + plotCommand(dir) + " --panel force-polar");
  EXPECT_EQ(pwnedFiles(dir), std::vector<std::string>{}) << result.output;
  ASSERT_EQ(result.exit_status, 0) << result.output;
  EXPECT_GT(fileSize(dir + "/drop_figure.png"), 10000);
  EXPECT_GT(fileSize(dir + "/touchdown_figure.png"), 10000);
  // The panel's file name keeps only harmless characters of the contact's name.
  EXPECT_GT(fileSize(dir + "/force-polar_aux1__touch_PWNED_contact__.png"), 5000) << result.output;
  EXPECT_NE(readFile(dir + "/touchdown_figure.svg").find("M1`touch PWNED_station` relative to race1"),
            std::string::npos);
  // The text is drawn as it is (the SVG escapes only XML's own characters).
  const std::string svg = readFile(dir + "/drop_figure.svg");
  EXPECT_NE(svg.find("M1`touch PWNED_station` orbit before the drop"), std::string::npos);
  EXPECT_NE(svg.find("Kb = `touch PWNED_parameters`"), std::string::npos);
}

// Where a script's text lies: outside strings, in '...' or in "...".
enum class Where { Outside, Single, Double };
std::vector<Where> classify(const std::string& script) {
  std::vector<Where> where(script.size(), Where::Outside);
  Where state = Where::Outside;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    if (state == Where::Outside) {
      if (c == '\'') state = Where::Single;
      else if (c == '"') state = Where::Double;
      else if (c == '#') while (i + 1 < script.size() && script[i + 1] != '\n') ++i;
      continue;  // the quote itself counts as outside
    }
    where[i] = state;
    if (state == Where::Single && c == '\'') {
      if (i + 1 < script.size() && script[i + 1] == '\'') where[++i] = state;  // '' is a quote
      else where[i] = Where::Outside, state = Where::Outside;
    } else if (state == Where::Double && c == '\\' && i + 1 < script.size()) {
      where[++i] = state;
    } else if (state == Where::Double && c == '"') {
      where[i] = Where::Outside, state = Where::Outside;
    }
  }
  return where;
}

TEST(FigureScript, UserTextStaysInsideSingleQuotes) {
  const HostileText hostile;
  ResultsInfo info;
  info.title = hostile.title;
  info.parameters = hostile.parameters;
  info.engine = hostile.engine;
  info.integrator = hostile.integrator;
  info.gravity_x_m_s2 = 9.81;
  info.drop_time_s = 0.1;
  info.end_time_s = 0.2;
  info.station_names = {hostile.station};
  info.race_names = {hostile.race};
  info.contacts = {{hostile.contact, hostile.station, hostile.race, 200e-6, 0.06}};
  Trajectory trajectory;
  trajectory.station_names = info.station_names;
  trajectory.race_names = info.race_names;
  trajectory.contact_names = {hostile.contact};
  for (int k = 0; k < 3; ++k) {
    TrajectorySample sample;
    sample.time_s = 0.1 * k;
    sample.stations = {{1e-5 * k, 0, 100}};
    sample.races = {{0, 0, 0}};
    sample.contacts = {{-1e-4, 0, 0, 0}};
    trajectory.samples.push_back(sample);
  }
  std::ostringstream out;
  writeFigureScript(out, info, trajectory, "it's `data`.dat");
  const std::string script = out.str();
  const auto where = classify(script);
  // Every backtick and every piece of the hostile text is in a single-quoted
  // string, where gnuplot substitutes nothing.
  for (std::size_t i = 0; i < script.size(); ++i)
    if (script[i] == '`')
      EXPECT_EQ(where[i], Where::Single) << "backtick at " << i << " in:\n" << script;
  std::size_t pieces = 0;
  for (auto at = script.find("PWNED"); at != std::string::npos; at = script.find("PWNED", at + 1), ++pieces)
    EXPECT_EQ(where[at], Where::Single) << "at " << at << " in:\n" << script;
  EXPECT_GE(pieces, 8u);  // title, newline, parameters, engine, integrator, names
  // The title's newline did not start a line of its own.
  EXPECT_EQ(script.find("\nsystem("), std::string::npos) << script;
  EXPECT_NE(script.find("'it''s `data`.dat'"), std::string::npos);
  // The data file's comment lines stay comment lines.
  std::ostringstream data;
  writeFigureData(data, info, trajectory);
  std::istringstream lines(data.str());
  std::string first, second, third;
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  EXPECT_EQ(first.rfind("# rotordrop figure data: case `touch PWNED_title`", 0), 0u) << first;
  EXPECT_NE(first.find("system('touch PWNED_newline')"), std::string::npos) << first;
  EXPECT_EQ(second.rfind("# columns:", 0), 0u) << second;
  EXPECT_EQ(third.rfind("0 ", 0), 0u) << third;
}

TEST(PlotCommand, FilesOfTwoRunsAreRefused) {
  const std::string dir = freshFolder("two_runs");
  writeResultsFolder(dir, true, true, "run-A", "run-B");
  const auto result = runShell(plotCommand(dir));
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("trajectory.csv and " + dir + "/summary.json are from different runs "
                               "(run id 'run-B' there, 'run-A' here)"),
            std::string::npos)
      << result.output;
  EXPECT_EQ(fileSize(dir + "/drop_figure.gp"), -1) << "nothing is drawn";
}

TEST(PlotCommand, AMissingRunIdIsNoted) {
  struct Case {
    std::string summary_id, csv_id, note;
  };
  for (const Case& c : {Case{"", "", "neither "}, Case{"run-A", "", "trajectory.csv has no run id"},
                        Case{"", "run-A", "summary.json has no run id"}, Case{"run-A", "run-A", ""}}) {
    const std::string dir = freshFolder("run_id_note");
    writeResultsFolder(dir, true, true, c.summary_id, c.csv_id);
    std::ostringstream notes;
    FigureFiles files;
    try {
      files = drawDropFigures(dir, notes);
    } catch (const FigureError& error) {
      // Without gnuplot the notes are written all the same.
      EXPECT_NE(std::string(error.what()).find("gnuplot"), std::string::npos) << error.what();
    }
    if (c.note.empty()) {
      EXPECT_EQ(notes.str(), "");
    } else {
      EXPECT_EQ(notes.str().rfind("note: ", 0), 0u) << notes.str();
      EXPECT_NE(notes.str().find(c.note), std::string::npos) << notes.str();
      EXPECT_NE(notes.str().find("cannot be checked"), std::string::npos) << notes.str();
    }
  }
}

TEST(PlotCommand, DamagedTrajectoryIsRefusedWithFileAndLine) {
  const std::string dir = freshFolder("damaged");
  writeResultsFolder(dir, true, true, "r", "r");
  const std::string good = readFile(trajectoryPath(dir));
  // Cut off in the last row (comment, header, 1501 rows: the last is line 1503).
  writeText(trajectoryPath(dir), good.substr(0, good.size() - 7));
  const auto truncated = runShell(plotCommand(dir));
  EXPECT_EQ(truncated.exit_status, 1) << truncated.output;
  EXPECT_NE(truncated.output.find("trajectory.csv:1503: the last row has no line end"),
            std::string::npos)
      << truncated.output;
  // Two rows swapped.
  std::vector<std::string> lines;
  std::istringstream split(good);
  for (std::string line; std::getline(split, line);) lines.push_back(line);
  std::swap(lines[10], lines[11]);
  std::string shuffled;
  for (const auto& line : lines) shuffled += line + "\n";
  writeText(trajectoryPath(dir), shuffled);
  const auto reordered = runShell(plotCommand(dir));
  EXPECT_EQ(reordered.exit_status, 1) << reordered.output;
  EXPECT_NE(reordered.output.find("trajectory.csv:12: time"), std::string::npos) << reordered.output;
  // A value that is not finite: the last cell of the last row.
  writeText(trajectoryPath(dir), good.substr(0, good.rfind(',') + 1) + "nan\n");
  const auto not_finite = runShell(plotCommand(dir));
  EXPECT_EQ(not_finite.exit_status, 1) << not_finite.output;
  EXPECT_NE(not_finite.output.find("trajectory.csv:1503: column 'aux3.slip_velocity [m/s]' is not finite"),
            std::string::npos)
      << not_finite.output;
}

TEST(PlotCommand, DeeplyNestedSummaryIsAClearErrorNotACrash) {
  const std::string dir = freshFolder("deep");
  writeResultsFolder(dir, true, true);
  writeText(summaryPath(dir), std::string(1000000, '['));
  const auto result = runShell(plotCommand(dir));
  EXPECT_EQ(result.exit_status, 1) << result.output.substr(0, 300);
  EXPECT_NE(result.output.find("summary.json: JSON nested deeper than 64 levels"), std::string::npos)
      << result.output.substr(0, 300);
}

TEST(PlotCommand, SummaryThatIsNotARegularFileIsRefused) {
  const std::string dir = freshFolder("fifo_summary");
  writeResultsFolder(dir, false, true);
  ASSERT_EQ(::mkfifo(summaryPath(dir).c_str(), 0600), 0);
  const auto result = runShell(plotCommand(dir));  // would hang reading the FIFO
  EXPECT_EQ(result.exit_status, 1) << result.output;
  EXPECT_NE(result.output.find("summary.json: not a regular file"), std::string::npos) << result.output;
}

TEST(PlotCommand, IncompleteFiguresAreReported) {
  struct Case {
    std::string png, svg, complaint;
  };
  for (const Case& c :
       {Case{"", kGoodSvg, "drop_figure.png completely: it is empty"},
        Case{kGoodPng.substr(0, 60), kGoodSvg, "drop_figure.png completely: it is cut off"},
        Case{kGoodPng, "<?xml version=\"1.0\"?>\n<svg>\n<text>rotor spi", "drop_figure.svg completely: it does not end with </svg>"}}) {
    const std::string dir = freshFolder("incomplete_figures");
    writeResultsFolder(dir, true, true);
    const std::string bin = fakeGnuplot(dir, c.png, c.svg);
    const auto result = runShell("PATH='" + bin + ":/usr/bin:/bin' " + plotCommand(dir));
    EXPECT_EQ(result.exit_status, 1) << result.output;
    EXPECT_NE(result.output.find("gnuplot did not write " + dir + "/" + c.complaint), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("disk full"), std::string::npos) << result.output;
  }
  // The stand-in's whole files pass, so the checks above are about the files.
  const std::string dir = freshFolder("complete_fake_figures");
  writeResultsFolder(dir, true, true);
  const std::string bin = fakeGnuplot(dir, kGoodPng, kGoodSvg);
  const auto result = runShell("PATH='" + bin + ":/usr/bin:/bin' " + plotCommand(dir));
  EXPECT_EQ(result.exit_status, 0) << result.output;
}

TEST(PlotCommand, PlantedSymlinksAreReplacedNotWrittenThrough) {
  const std::string dir = freshFolder("symlinks");
  writeResultsFolder(dir, true, true);
  const std::string bin = fakeGnuplot(dir, kGoodPng, kGoodSvg);
  std::vector<std::string> victims;
  for (const char* name : {"drop_figure.gp", "drop_figure.dat", "gnuplot.log", "drop_figure.png",
                           "touchdown_figure.gp", "touchdown_spectrum.dat", "touchdown_figure.pdf"}) {
    const std::string victim = dir + "/victim_" + name;
    writeText(victim, "precious\n");
    std::filesystem::create_symlink(victim, dir + "/" + name);
    victims.push_back(victim);
  }
  const auto result = runShell("PATH='" + bin + ":/usr/bin:/bin' " + plotCommand(dir));
  EXPECT_EQ(result.exit_status, 0) << result.output;
  for (const auto& victim : victims) EXPECT_EQ(readFile(victim), "precious\n") << victim;
  EXPECT_FALSE(std::filesystem::is_symlink(dir + "/drop_figure.gp"));
  EXPECT_GT(fileSize(dir + "/drop_figure.gp"), 1000);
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

namespace rotordrop {
namespace {

// A flexible rotor has a station per mesh node; the figure gives a row only
// to the nodes inside a ring, while a lumped rotor's stations all get one.
TEST(FigureScript, FlexibleRotorRowsAreTheNodesInsideRings) {
  for (const std::size_t node_count : {3u, 9u}) {
    ResultsInfo info;
    info.title = "rotor";
    info.engine = "direct";
    info.gravity_x_m_s2 = 9.81;
    info.drop_time_s = 0.1;
    info.end_time_s = 0.2;
    for (std::size_t k = 0; k < node_count; ++k) info.station_names.push_back("rotor_n" + std::to_string(k));
    info.race_names = {"race_a"};
    info.contacts = {{"td_a", "rotor_n1", "race_a", 200e-6, 0.06},
                     {"bore", info.station_names.back(), "", 300e-6, 0.06}};
    Trajectory trajectory;
    trajectory.station_names = info.station_names;
    trajectory.race_names = info.race_names;
    trajectory.contact_names = {"td_a", "bore"};
    for (int k = 0; k < 3; ++k) {
      TrajectorySample sample;
      sample.time_s = 0.1 * k;
      sample.stations.assign(node_count, BodySample{1e-5 * k, 0, 100});
      sample.races = {{0, 0, 0}};
      sample.contacts = {{-1e-4, 0, 0, 0}, {-1e-4, 0, 0, 0}};
      trajectory.samples.push_back(sample);
    }
    std::ostringstream out;
    writeFigureScript(out, info, trajectory, "drop_figure.dat");
    const std::string script = out.str();
    std::size_t rows = 0;
    for (auto at = script.find("\n  # ---- "); at != std::string::npos; at = script.find("\n  # ---- ", at + 1))
      ++rows;
    // The station rows plus the spin row's header.
    const std::size_t expected_station_rows = node_count > 6 ? 2 : node_count;
    EXPECT_EQ(rows, expected_station_rows + 1) << node_count << " nodes:\n" << script;
    EXPECT_NE(script.find("rotor_n1"), std::string::npos);
    if (node_count > 6) EXPECT_EQ(script.find("rotor_n4"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotordrop
