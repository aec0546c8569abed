// The summary JSON carries the metrics and what the plots need; the printed
// summary has a verdict line per bearing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "analysis/SyntheticDrop.h"
#include "rotordrop/analysis/JsonReader.h"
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

JsonValue summaryOf(const ModelDescription& model, const Trajectory& trajectory) {
  std::ostringstream out;
  writeRunSummaryJson(out, model, trajectory, computeDropMetrics(model, trajectory));
  return parseJson(out.str(), "summary");
}

TEST(RunSummaryJson, CarriesMetricsRunCostAndFinalState) {
  const auto model = syntheticModel();
  const auto summary = summaryOf(model, whirlTrajectory(model));
  EXPECT_EQ(summary.at("format").asString(), "rotordrop-summary-1");
  EXPECT_EQ(summary.at("title").asString(), "synthetic drop");
  EXPECT_DOUBLE_EQ(summary.at("run").at("wall_time_s").asNumber(), 1.25);
  EXPECT_DOUBLE_EQ(summary.at("run").at("steps_taken").asNumber(), 30000);

  const auto& aux1 = summary.at("contacts").asArray().at(0);
  EXPECT_EQ(aux1.at("name").asString(), "aux1");
  EXPECT_NEAR(aux1.at("first_contact_time_s").asNumber(), 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(aux1.at("peak_normal_force_N").asNumber(), 80e3);
  EXPECT_NEAR(aux1.at("peak_penetration_m").asNumber(), 0.2e-6, 1e-12);
  EXPECT_DOUBLE_EQ(aux1.at("impact_count").asNumber(), 1);
  const auto& windows = aux1.at("windows").asArray();
  ASSERT_EQ(windows.size(), 3u);
  EXPECT_EQ(windows[0].at("motion").asString(), "no_contact");
  EXPECT_EQ(windows[1].at("motion").asString(), "rest_at_bottom");
  EXPECT_EQ(windows[2].at("motion").asString(), "backward_whirl");
  EXPECT_NEAR(windows[2].at("whirl_frequency_Hz").asNumber(), -60, 1e-6);
  EXPECT_NE(aux1.at("verdict").asString().find("backward whirl at 60 Hz"), std::string::npos)
      << aux1.at("verdict").asString();

  // Never touched: first contact time is null, which reads as NaN.
  const auto& journal = summary.at("contacts").asArray().at(1);
  EXPECT_TRUE(journal.at("first_contact_time_s").isNull());
  EXPECT_TRUE(std::isnan(journal.at("first_contact_time_s").asNumber()));

  const auto& final_races = summary.at("final_state").at("races").asArray();
  EXPECT_EQ(final_races.at(0).at("name").asString(), "race1");
  EXPECT_DOUBLE_EQ(final_races.at(0).at("spin_rad_s").asNumber(), 500);
  EXPECT_DOUBLE_EQ(summary.at("rotor").at("final_spin_rad_s").asNumber(), 2303.8);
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
  std::remove(path.c_str());
}

TEST(RunSummaryJson, ReadingSomethingElseFailsWithTheFileName) {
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
}

TEST(JsonReader, ParsesTheWritersOutputAndRejectsGarbage) {
  const auto value = parseJson(
      R"({"a": [1, -2.5e3, true, null, "x\"y\u00e9"], "b": {}, "c": []})", "inline");
  const auto& a = value.at("a").asArray();
  ASSERT_EQ(a.size(), 5u);
  EXPECT_DOUBLE_EQ(a[1].asNumber(), -2500);
  EXPECT_TRUE(a[2].asBool());
  EXPECT_TRUE(a[3].isNull());
  EXPECT_EQ(a[4].asString(), "x\"y\xc3\xa9");
  EXPECT_FALSE(value.has("d"));
  EXPECT_THROW(value.at("d"), std::runtime_error);
  EXPECT_THROW(parseJson("{\"a\": }", "inline"), std::runtime_error);
  EXPECT_THROW(parseJson("[1, 2", "inline"), std::runtime_error);
  EXPECT_THROW(parseJson("{} x", "inline"), std::runtime_error);
}

}  // namespace
}  // namespace rotordrop
