// The summary JSON carries the metrics, the run's identity, its warnings and
// what the plots need; reading it back refuses what this writer never wrote
// (deep nesting, wrong types, non-files, huge files). The printed summary has
// a verdict line per bearing and a line per warning.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/RunSummary.h"

namespace rotordrop {
namespace {
using namespace rotordrop::testing;

// M1 sits on the bottom of race1 from the drop on and whirls backward at
// 60 Hz from 0.2 s; aux1 carries 150 N, with one 80 kN spike at 0.15 s.
Trajectory whirlTrajectory(const ModelDescription& model) {
  auto trajectory = makeTrajectory(model, 1e-4, 0.3, [](int i, TrajectorySample& sample) {
    const double t = i * 1e-4;
    if (t < kDropTime_s) return;
    const double psi = t < 0.2 ? 0.0 : -2 * kPi * 60 * (t - 0.2);
    sample.stations[0].x_m = 1.001 * kAuxClearance_m * std::cos(psi);
    sample.stations[0].y_m = 1.001 * kAuxClearance_m * std::sin(psi);
    sample.contacts[0].normal_force_N = i == 1500 ? 80e3 : 150;
    sample.contacts[0].penetration_m = 0.001 * kAuxClearance_m;
    sample.races[0].spin_rad_s = 500;
  });
  trajectory.statistics.wall_time_s = 1.25;
  trajectory.statistics.steps_taken = 30000;
  trajectory.statistics.rhs_evaluations = 120000;
  return trajectory;
}

std::string summaryText(const ModelDescription& model, const Trajectory& trajectory,
                        const DropMetrics& metrics) {
  std::ostringstream out;
  writeRunSummaryJson(out, model, trajectory, metrics);
  return out.str();
}

// Parsed by nlohmann-json directly, not by the reader under test.
nlohmann::json summaryOf(const ModelDescription& model, const Trajectory& trajectory) {
  return nlohmann::json::parse(summaryText(model, trajectory, computeDropMetrics(model, trajectory)));
}

// The project version as CMake's project() command states it.
std::string projectVersion() {
  std::ifstream in(std::string(ROTORDROP_SOURCE_DIR) + "/CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  std::smatch match;
  if (!std::regex_search(content, match, std::regex(R"(project\(rotordrop VERSION ([0-9.]+))")))
    return "?";
  return match[1];
}

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = std::string(ROTORDROP_BINARY_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// What readResultsInfo throws for path, or "" if it reads.
std::string readError(const std::string& path) {
  try {
    readResultsInfo(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

std::string validSummaryText() {
  const auto model = syntheticModel();
  const auto trajectory = whirlTrajectory(model);
  return summaryText(model, trajectory, computeDropMetrics(model, trajectory));
}

TEST(RunSummaryJson, CarriesMetricsRunCostAndFinalState) {
  const auto model = syntheticModel();
  const auto summary = summaryOf(model, whirlTrajectory(model));
  EXPECT_EQ(summary.at("format"), "rotordrop-summary-2");
  EXPECT_EQ(summary.at("title"), "synthetic drop");
  EXPECT_DOUBLE_EQ(summary.at("run").at("wall_time_s").get<double>(), 1.25);
  EXPECT_EQ(summary.at("run").at("steps_taken"), 30000);

  const auto& aux1 = summary.at("contacts").at(0);
  EXPECT_EQ(aux1.at("name"), "aux1");
  EXPECT_NEAR(aux1.at("first_contact_time_s").get<double>(), 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(aux1.at("peak_normal_force_N").get<double>(), 80e3);
  EXPECT_NEAR(aux1.at("peak_penetration_m").get<double>(), 0.2e-6, 1e-12);
  EXPECT_EQ(aux1.at("impact_count"), 1);
  const auto& windows = aux1.at("windows");
  ASSERT_EQ(windows.size(), 3u);
  EXPECT_EQ(windows[0].at("motion"), "no_contact");
  EXPECT_EQ(windows[1].at("motion"), "rest_at_bottom");
  EXPECT_EQ(windows[2].at("motion"), "backward_whirl");
  EXPECT_NEAR(windows[2].at("whirl_frequency_Hz").get<double>(), -60, 1e-6);
  const std::string verdict = aux1.at("verdict");
  EXPECT_NE(verdict.find("backward whirl at 60 Hz"), std::string::npos) << verdict;

  // Never touched: first contact time is NaN, written as null.
  const auto& journal = summary.at("contacts").at(1);
  EXPECT_TRUE(journal.at("first_contact_time_s").is_null());

  const auto& final_races = summary.at("final_state").at("races");
  EXPECT_EQ(final_races.at(0).at("name"), "race1");
  EXPECT_DOUBLE_EQ(final_races.at(0).at("spin_rad_s").get<double>(), 500);
  EXPECT_DOUBLE_EQ(summary.at("rotor").at("final_spin_rad_s").get<double>(), 2303.8);
}

TEST(RunSummaryJson, NamesTheRunTheVersionAndItsWarnings) {
  const auto model = syntheticModel();
  auto trajectory = whirlTrajectory(model);
  trajectory.statistics.run_id = "20261215T115033Z-4f2a";
  auto metrics = computeDropMetrics(model, trajectory);
  metrics.warnings = {
      {"penetration_beyond_limit", "aux1", 0.15, "penetration 12 um exceeds 10 um"},
      {"energy_drift", "", std::numeric_limits<double>::quiet_NaN(), "energy grew by 3 %"}};
  const auto summary = nlohmann::json::parse(summaryText(model, trajectory, metrics));
  EXPECT_EQ(summary.at("run_id"), "20261215T115033Z-4f2a");
  EXPECT_EQ(summary.at("rotordrop_version"), projectVersion());
  // The build's revision, or null outside a checkout (never "unknown" or
  // empty); RunCommand.SummaryNamesTheVersionAndRevisionThatVersionPrints
  // checks that it is the one `rotordrop --version` prints.
  const auto& revision = summary.at("git_revision");
  EXPECT_TRUE(revision.is_null() || (revision.is_string() && !revision.get<std::string>().empty() &&
                                     revision != "unknown"))
      << revision;
  const auto& warnings = summary.at("warnings");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].at("code"), "penetration_beyond_limit");
  EXPECT_EQ(warnings[0].at("element"), "aux1");
  EXPECT_DOUBLE_EQ(warnings[0].at("time_s").get<double>(), 0.15);
  EXPECT_EQ(warnings[0].at("message"), "penetration 12 um exceeds 10 um");
  EXPECT_EQ(warnings[1].at("element"), "");
  EXPECT_TRUE(warnings[1].at("time_s").is_null());

  // Without a run id (a library user's run): null, and no warnings: [].
  const auto plain = summaryOf(model, whirlTrajectory(model));
  EXPECT_TRUE(plain.at("run_id").is_null());
  EXPECT_TRUE(plain.at("warnings").is_array());
  EXPECT_TRUE(plain.at("warnings").empty());
}

TEST(RunSummaryJson, StringsAreEscapedAndNonFiniteNumbersAreNull) {
  auto model = syntheticModel();
  model.title = "quote \" backslash \\ newline \n tab \t bell \x07 \xc3\xa9";
  model.race_supports[0].damping_N_s_m = std::numeric_limits<double>::infinity();
  model.stations[0].mass_kg = std::numeric_limits<double>::quiet_NaN();
  const std::string text = summaryText(model, whirlTrajectory(model),
                                       computeDropMetrics(model, whirlTrajectory(model)));
  // nlohmann-json refuses NaN and Infinity tokens: parsing proves they are not there.
  const auto summary = nlohmann::json::parse(text);
  EXPECT_EQ(summary.at("title"), model.title);
  EXPECT_TRUE(summary.at("model").at("race_supports").at(0).at("damping_N_s_m").is_null());
  EXPECT_TRUE(summary.at("model").at("stations").at(0).at("mass_kg").is_null());
  // A title that is not UTF-8 must not lose the run's summary.
  model.title = "latin-1 \xe9t\xe9";
  const auto replaced = nlohmann::json::parse(summaryText(model, whirlTrajectory(model),
                                              computeDropMetrics(model, whirlTrajectory(model))));
  EXPECT_EQ(replaced.at("title").get<std::string>().rfind("latin-1 ", 0), 0u);
}

TEST(RunSummaryJson, ReadsBackWhatThePlotsNeed) {
  const auto model = syntheticModel();
  const auto trajectory = whirlTrajectory(model);
  const std::string path = std::string(ROTORDROP_BINARY_DIR) + "/run_summary_test.json";
  {
    std::ofstream out(path);
    writeRunSummaryJson(out, model, trajectory, computeDropMetrics(model, trajectory));
  }
  const auto info = readResultsInfo(path);
  EXPECT_EQ(info.title, "synthetic drop");
  EXPECT_DOUBLE_EQ(info.drop_time_s, kDropTime_s);
  EXPECT_DOUBLE_EQ(info.gravity_x_m_s2, 9.81);
  EXPECT_EQ(info.station_names, (std::vector<std::string>{"M1", "M2", "M3"}));
  EXPECT_EQ(info.race_names, (std::vector<std::string>{"race1", "race3"}));
  ASSERT_EQ(info.contacts.size(), 3u);
  EXPECT_EQ(info.contacts[1].station, "M2");
  EXPECT_EQ(info.contacts[1].race, "");
  EXPECT_DOUBLE_EQ(info.contacts[1].radial_clearance_m, kJournalClearance_m);
  EXPECT_NE(info.parameters.find("Kb = 1e+07 N/m, Cb = 1000 N s/m"), std::string::npos)
      << info.parameters;
  EXPECT_EQ(info.run_id, "");  // the trajectory had none
  EXPECT_EQ(info.rotordrop_version, projectVersion());
  std::remove(path.c_str());
}

TEST(RunSummaryJson, ReadsBackTheRunIdAndNoDropAsNaN) {
  auto model = syntheticModel();
  model.failures.clear();  // nothing fails: drop time NaN, written as null
  auto trajectory = whirlTrajectory(model);
  trajectory.statistics.run_id = "run-7";
  const auto path = writeFile("run_summary_id.json",
                              summaryText(model, trajectory, computeDropMetrics(model, trajectory)));
  const auto info = readResultsInfo(path);
  EXPECT_EQ(info.run_id, "run-7");
  EXPECT_EQ(info.format, "rotordrop-summary-2");
  EXPECT_TRUE(std::isnan(info.drop_time_s));
  std::remove(path.c_str());
}

TEST(RunSummaryJson, ReadsFormatOneSummaries) {
  // What rotordrop wrote before run ids, cut to what the figures read.
  const auto path = writeFile("format1_summary.json", R"({
  "format": "rotordrop-summary-1", "title": "old run", "source_file": "m.xml",
  "parameters": "Kb = 1e+07 N/m",
  "run": {"engine": "simbody", "integrator": "RK", "wall_time_s": 1, "steps_taken": 2,
          "rhs_evaluations": 3, "samples": 4, "end_time_s": 0.3},
  "model": {"gravity_m_s2": [9.81, 0, 0], "drop_time_s": 0.1,
            "stations": [{"name": "M1"}], "races": [{"name": "race1"}],
            "contacts": [{"name": "aux1", "station": "M1", "race": "race1",
                          "radial_clearance_m": 0.0002, "shaft_radius_m": 0.0635}]}
})");
  const auto info = readResultsInfo(path);
  EXPECT_EQ(info.format, "rotordrop-summary-1");
  EXPECT_EQ(info.run_id, "");
  EXPECT_EQ(info.title, "old run");
  EXPECT_DOUBLE_EQ(info.end_time_s, 0.3);
  ASSERT_EQ(info.contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(info.contacts[0].radial_clearance_m, 0.0002);
  std::remove(path.c_str());
}

TEST(RunSummaryJson, DeepNestingIsRefusedWithoutExhaustingTheStack) {
  // A recursive parser, or any recursive walk of the document, overflows the
  // stack long before a million levels.
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  const auto bare = writeFile("deep_bare.json", deep);
  const std::string bare_error = readError(bare);
  EXPECT_NE(bare_error.find("deep_bare.json: JSON nested deeper than 64 levels"), std::string::npos)
      << bare_error.substr(0, 300);
  // Inside an otherwise valid summary, in a member the reader never looks at.
  std::string text = validSummaryText();
  text.insert(text.find("\"title\""), "\"extra\": " + std::string(100000, '[') + std::string(100000, ']') + ", ");
  const auto nested = writeFile("deep_member.json", text);
  const std::string nested_error = readError(nested);
  EXPECT_NE(nested_error.find("nested deeper than 64 levels"), std::string::npos)
      << nested_error.substr(0, 300);
  // 64 levels are fine (a summary has 5).
  std::string shallow = validSummaryText();
  shallow.insert(shallow.find("\"title\""), "\"extra\": " + std::string(63, '[') + std::string(63, ']') + ", ");
  const auto ok = writeFile("shallow_member.json", shallow);
  EXPECT_EQ(readError(ok), "");
  for (const auto& path : {bare, nested, ok}) std::remove(path.c_str());
}

TEST(RunSummaryJson, WrongTypesAndNonFiniteNumbersNameTheMember) {
  auto spoiled = nlohmann::json::parse(validSummaryText());
  spoiled["model"]["contacts"][1]["race"] = 5;
  const auto wrong_type = writeFile("wrong_type.json", spoiled.dump());
  EXPECT_NE(readError(wrong_type).find("wrong_type.json: model.contacts[1].race: expected a string, found number"),
            std::string::npos)
      << readError(wrong_type);
  // 1e999 is beyond double: it must not reach the gnuplot script as "inf",
  // nor escape as an exception the plot command does not expect.
  std::string huge = validSummaryText();
  const auto at = huge.find("\"end_time_s\": ");
  ASSERT_NE(at, std::string::npos);
  huge.replace(at, huge.find(',', at) - at, "\"end_time_s\": 1e999");
  const auto infinite = writeFile("infinite.json", huge);
  EXPECT_NE(readError(infinite).find("infinite.json: not valid JSON"), std::string::npos)
      << readError(infinite);
  EXPECT_NE(readError(infinite).find("1e999"), std::string::npos) << readError(infinite);
  auto missing = nlohmann::json::parse(validSummaryText());
  missing["run"].erase("engine");
  const auto no_engine = writeFile("no_engine.json", missing.dump());
  EXPECT_NE(readError(no_engine).find("missing member 'run.engine'"), std::string::npos)
      << readError(no_engine);
  for (const auto& path : {wrong_type, infinite, no_engine}) std::remove(path.c_str());
}

TEST(RunSummaryJson, RefusesWhatIsNotARegularFileOfSaneSize) {
  const std::filesystem::path dir = std::filesystem::path(ROTORDROP_BINARY_DIR) / "test_summary_files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "directory.json");
  EXPECT_NE(readError((dir / "directory.json").string()).find("not a regular file"), std::string::npos);
  // Opening a FIFO for reading would wait for a writer forever.
  const auto fifo = dir / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(readError(fifo.string()).find("not a regular file"), std::string::npos);
  // Sparse, so it takes no disk space; refused before it is read.
  const auto huge = dir / "huge.json";
  { std::ofstream(huge) << validSummaryText(); }
  std::filesystem::resize_file(huge, kMaxSummaryJsonBytes + 1);
  EXPECT_NE(readError(huge.string()).find("bytes, more than the"), std::string::npos)
      << readError(huge.string());
  std::filesystem::remove_all(dir);
}

TEST(RunSummaryJson, ReadingSomethingElseFailsWithTheFileName) {
  const auto garbage = writeFile("garbage_summary.json", "{\"format\": ");
  const std::string garbage_error = readError(garbage);
  EXPECT_NE(garbage_error.find("garbage_summary.json: not valid JSON"), std::string::npos) << garbage_error;
  std::remove(garbage.c_str());
  const std::string path = std::string(ROTORDROP_BINARY_DIR) + "/not_a_summary.json";
  { std::ofstream(path) << "{\"format\": \"other\"}"; }
  try {
    readResultsInfo(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("not_a_summary.json"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("not a rotordrop summary"), std::string::npos);
  }
  std::remove(path.c_str());
  EXPECT_THROW(readResultsInfo(path), std::runtime_error);  // now missing
}

TEST(RunSummaryPrint, OneVerdictLinePerBearing) {
  const auto model = syntheticModel();
  const auto trajectory = whirlTrajectory(model);
  std::ostringstream out;
  printRunSummary(out, model, trajectory, computeDropMetrics(model, trajectory));
  const std::string text = out.str();
  EXPECT_NE(text.find("aux1 (M1 in race1, c = 200 um): 0.1-0.2 s rolling at rest at the bottom "
                      "(in contact 100 %, up to 0 deg from the bottom)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(", 0.2-0.3 s backward whirl at 60 Hz (in contact 100 %"), std::string::npos)
      << text;
  EXPECT_NE(text.find("1 impact,"), std::string::npos) << text;
  EXPECT_NE(text.find("journal (M2 in fixed ring, c = 300 um): no contact"), std::string::npos)
      << text;
  EXPECT_NE(text.find("aux3 (M3 in race3"), std::string::npos) << text;
  EXPECT_NE(text.find("30000 steps"), std::string::npos) << text;
  EXPECT_EQ(text.find("warning"), std::string::npos) << text;
}

TEST(RunSummaryPrint, OneLinePerWarning) {
  const auto model = syntheticModel();
  const auto trajectory = whirlTrajectory(model);
  auto metrics = computeDropMetrics(model, trajectory);
  metrics.warnings = {
      {"penetration_beyond_limit", "aux1", 0.15, "penetration 12 um exceeds 10 um"},
      {"energy_drift", "", std::numeric_limits<double>::quiet_NaN(), "energy grew\nby 3 %"}};
  std::ostringstream out;
  printRunSummary(out, model, trajectory, metrics);
  const std::string text = out.str();
  EXPECT_NE(text.find("\n  warning [penetration_beyond_limit] aux1 at t = 0.15 s: "
                      "penetration 12 um exceeds 10 um\n"),
            std::string::npos)
      << text;
  // No element, no time; the message kept on one line.
  EXPECT_NE(text.find("\n  warning [energy_drift]: energy grew by 3 %\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace rotordrop
