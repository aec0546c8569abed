// trajectory.csv: what is written reads back, malformed files are located,
// and docs/results-format.md documents every column that is written.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {
namespace {

Trajectory smallTrajectory() {
  Trajectory t;
  t.station_names = {"M1", "M2"};
  t.race_names = {"race1"};
  t.contact_names = {"contact1"};
  for (int k = 0; k < 3; ++k) {
    TrajectorySample s;
    s.time_s = 1e-4 * k;
    s.stations = {{1e-6 * k, -2e-6 * k, 2303.8}, {3e-7, 4e-7, 2303.9 - k}};
    s.races = {{5e-6, 6e-6 * k, 12.5 * k}};
    s.contacts = {{-2.5e-4 + k * 1e-6, 100.0 * k, -20.0 * k, 145.9 - k}};
    t.samples.push_back(s);
  }
  return t;
}

TEST(TrajectoryCsv, WhatIsWrittenReadsBack) {
  const Trajectory written = smallTrajectory();
  std::stringstream csv;
  writeTrajectoryCsv(written, csv);
  const Trajectory read = readTrajectoryCsv(csv, "memory.csv", {"race1"});
  EXPECT_EQ(read.station_names, written.station_names);
  EXPECT_EQ(read.race_names, written.race_names);
  EXPECT_EQ(read.contact_names, written.contact_names);
  ASSERT_EQ(read.samples.size(), written.samples.size());
  for (std::size_t k = 0; k < read.samples.size(); ++k) {
    const auto& a = read.samples[k];
    const auto& b = written.samples[k];
    EXPECT_DOUBLE_EQ(a.time_s, b.time_s);
    EXPECT_DOUBLE_EQ(a.stations[1].spin_rad_s, b.stations[1].spin_rad_s);
    EXPECT_DOUBLE_EQ(a.races[0].y_m, b.races[0].y_m);
    EXPECT_DOUBLE_EQ(a.contacts[0].penetration_m, b.contacts[0].penetration_m);
    EXPECT_DOUBLE_EQ(a.contacts[0].friction_force_N, b.contacts[0].friction_force_N);
    EXPECT_DOUBLE_EQ(a.contacts[0].slip_velocity_m_s, b.contacts[0].slip_velocity_m_s);
  }
}

TEST(TrajectoryCsv, MalformedRowsAreLocated) {
  std::stringstream csv;
  writeTrajectoryCsv(smallTrajectory(), csv);
  std::string text = csv.str();
  text.replace(text.rfind("\n", text.size() - 2) + 1, 1, "x");  // spoil the last row's time
  std::stringstream spoiled(text);
  try {
    readTrajectoryCsv(spoiled, "run/trajectory.csv", {"race1"});
    FAIL() << "a non-number must be rejected";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("run/trajectory.csv:4:"), std::string::npos)
        << error.what();
  }
  std::stringstream short_row("t [s],M1.x [m],M1.y [m],M1.spin [rad/s]\n0,1,2\n");
  EXPECT_THROW(readTrajectoryCsv(short_row, "short.csv", {}), std::runtime_error);
}

TEST(TrajectoryCsv, EveryColumnIsDocumented) {
  std::stringstream csv;
  writeTrajectoryCsv(smallTrajectory(), csv);
  std::string header;
  std::getline(csv, header);
  std::stringstream doc_text;
  doc_text << std::ifstream(std::string(ROTORDROP_SOURCE_DIR) + "/docs/results-format.md").rdbuf();
  const std::string doc = doc_text.str();
  ASSERT_FALSE(doc.empty());
  std::vector<std::string> table_rows;
  std::stringstream doc_lines(doc);
  for (std::string line; std::getline(doc_lines, line);)
    if (line.rfind("| `", 0) == 0) table_rows.push_back(line);
  std::stringstream cells(header);
  for (std::string cell; std::getline(cells, cell, ',');) {
    // "race1.spin [rad/s]" must appear as a table row naming `<race>.spin`
    // with the unit rad/s; "t [s]" as the row `t` with unit s.
    const auto dot = cell.find('.');
    const auto bracket = cell.find(" [");
    const std::string name = dot == std::string::npos
                                 ? "`" + cell.substr(0, bracket) + "`"
                                 : cell.substr(dot, bracket - dot) + "`";
    const std::string unit = "| " + cell.substr(bracket + 2, cell.size() - bracket - 3) + " |";
    bool documented = false;
    for (const auto& row : table_rows)
      documented = documented || (row.find(name) != std::string::npos && row.find(unit) != std::string::npos);
    EXPECT_TRUE(documented) << "column '" << cell << "' is not in docs/results-format.md";
  }
}

}  // namespace
}  // namespace rotordrop
