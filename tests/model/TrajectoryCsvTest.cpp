// trajectory.csv: what is written reads back with its run id, malformed,
// truncated or reordered files are located, non-files are refused, and
// docs/results-format.md documents every column that is written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <regex>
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

std::string csvText(const Trajectory& trajectory) {
  std::stringstream csv;
  writeTrajectoryCsv(trajectory, csv);
  return csv.str();
}

// The error readTrajectoryCsv throws for text, or "" if it reads.
std::string readError(const std::string& text, const std::string& source = "run/trajectory.csv") {
  std::stringstream in(text);
  try {
    readTrajectoryCsv(in, source, {"race1"});
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

// The project version as CMake's project() command states it.
std::string projectVersion() {
  std::ifstream in(std::string(ROTORDROP_SOURCE_DIR) + "/CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string content = text.str();
  if (!std::regex_search(content, match, std::regex(R"(project\(rotordrop VERSION ([0-9.]+))")))
    return "?";
  return match[1];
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
  EXPECT_EQ(read.statistics.run_id, "");
}

TEST(TrajectoryCsv, RunIdComesFirstAsACommentAndReadsBack) {
  Trajectory written = smallTrajectory();
  // Spaces, '=', '%', '#', a comma and a newline would all break the line
  // if written as they are.
  written.statistics.run_id = "2026-12-15 run=7, 100% #b\nx";
  const std::string text = csvText(written);
  std::stringstream lines(text);
  std::string comment, header;
  std::getline(lines, comment);
  std::getline(lines, header);
  // gnuplot and pandas (comment="#") skip it; the header row follows.
  EXPECT_EQ(comment.rfind("# rotordrop trajectory run_id=", 0), 0u) << comment;
  EXPECT_EQ(comment.find(','), std::string::npos) << comment;
  EXPECT_NE(comment.find(" version=" + projectVersion()), std::string::npos) << comment;
  EXPECT_EQ(header.rfind("t [s],M1.x [m]", 0), 0u) << header;
  std::stringstream in(text);
  const Trajectory read = readTrajectoryCsv(in, "memory.csv", {"race1"});
  EXPECT_EQ(read.statistics.run_id, written.statistics.run_id);
  EXPECT_EQ(read.samples.size(), 3u);
  EXPECT_EQ(read.station_names, written.station_names);
}

TEST(TrajectoryCsv, FilesWithoutRunIdStillRead) {
  // As rotordrop wrote it before run ids: the header row first.
  const std::string old_file =
      "t [s],M1.x [m],M1.y [m],M1.spin [rad/s]\n0,1e-6,0,100\n0.001,2e-6,0,99\n";
  std::stringstream in(old_file);
  const Trajectory read = readTrajectoryCsv(in, "old.csv", {});
  EXPECT_EQ(read.statistics.run_id, "");
  ASSERT_EQ(read.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(read.samples[1].stations[0].x_m, 2e-6);
  // A trajectory without a run id is written as before.
  EXPECT_EQ(csvText(smallTrajectory()).rfind("t [s],", 0), 0u);
}

TEST(TrajectoryCsv, TruncatedFileIsRejectedWithItsLastLine) {
  Trajectory trajectory = smallTrajectory();
  trajectory.statistics.run_id = "r1";
  const std::string text = csvText(trajectory);  // comment, header, rows on lines 3-5
  // Cut in the middle of the last row: too few cells and no newline.
  const std::string cut = text.substr(0, text.size() - 12);
  const std::string cut_error = readError(cut);
  EXPECT_NE(cut_error.find("run/trajectory.csv:5:"), std::string::npos) << cut_error;
  EXPECT_NE(cut_error.find("truncated"), std::string::npos) << cut_error;
  // Cut inside the last number: every cell is there, but it lost digits.
  const std::string digits_lost = text.substr(0, text.size() - 2);
  const std::string lost_error = readError(digits_lost);
  EXPECT_NE(lost_error.find("run/trajectory.csv:5:"), std::string::npos) << lost_error;
  EXPECT_NE(lost_error.find("truncated"), std::string::npos) << lost_error;
  EXPECT_EQ(readError(text), "");
}

TEST(TrajectoryCsv, NonFiniteValuesAreRejected) {
  const std::string text = csvText(smallTrajectory());  // header, rows on lines 2-4
  for (const std::string bad : {"nan", "-nan", "inf", "-inf", "infinity", "1e999"}) {
    std::string spoiled = text;
    // The second row's M2.spin (2302.9) becomes the bad value.
    const auto at = spoiled.find("2302.9");
    ASSERT_NE(at, std::string::npos);
    spoiled.replace(at, 6, bad);
    const std::string error = readError(spoiled);
    EXPECT_NE(error.find("run/trajectory.csv:3:"), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("M2.spin [rad/s]"), std::string::npos) << bad << ": " << error;
  }
}

TEST(TrajectoryCsv, SubnormalValuesRead) {
  // Tiny forces and gaps can be subnormal doubles; std::stod would refuse them.
  std::stringstream in("t [s],M1.x [m],M1.y [m],M1.spin [rad/s]\n0,4.9e-324,-1e-310,0\n");
  const Trajectory read = readTrajectoryCsv(in, "tiny.csv", {});
  ASSERT_EQ(read.samples.size(), 1u);
  EXPECT_GT(read.samples[0].stations[0].x_m, 0.0);
  EXPECT_LT(read.samples[0].stations[0].y_m, 0.0);
}

TEST(TrajectoryCsv, TimeMustIncrease) {
  const std::string text = csvText(smallTrajectory());
  std::vector<std::string> lines;
  std::stringstream split(text);
  for (std::string line; std::getline(split, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  auto join = [](const std::vector<std::string>& rows) {
    std::string out;
    for (const auto& row : rows) out += row + "\n";
    return out;
  };
  std::vector<std::string> shuffled = lines;
  std::swap(shuffled[2], shuffled[3]);
  const std::string shuffled_error = readError(join(shuffled));
  EXPECT_NE(shuffled_error.find("run/trajectory.csv:4: time 0.0001 s does not come after"),
            std::string::npos)
      << shuffled_error;
  std::vector<std::string> repeated = lines;
  repeated[3] = repeated[2];
  const std::string repeated_error = readError(join(repeated));
  EXPECT_NE(repeated_error.find("run/trajectory.csv:4:"), std::string::npos) << repeated_error;
}

TEST(TrajectoryCsv, CloseLastSamplesStayInOrder) {
  // The last output sample can lie within 1e-14 s of the one before it.
  Trajectory trajectory = smallTrajectory();
  trajectory.samples[1].time_s = 0.3 - 2e-14;
  trajectory.samples[2].time_s = 0.3;
  trajectory.samples[0].time_s = 0.1;
  EXPECT_EQ(readError(csvText(trajectory)), "");
}

TEST(TrajectoryCsv, FileReaderRefusesWhatIsNotARegularFileOfSaneSize) {
  const std::filesystem::path dir = std::filesystem::path(ROTORDROP_BINARY_DIR) / "test_csv_files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "a_directory.csv");
  auto errorOf = [](const std::filesystem::path& path) -> std::string {
    try {
      readTrajectoryCsvFile(path.string(), {"race1"});
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "";
  };
  const std::string dir_error = errorOf(dir / "a_directory.csv");
  EXPECT_NE(dir_error.find("not a regular file"), std::string::npos) << dir_error;
  // Opening a FIFO for reading would wait for a writer forever.
  const auto fifo = dir / "fifo.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string fifo_error = errorOf(fifo);
  EXPECT_NE(fifo_error.find("not a regular file"), std::string::npos) << fifo_error;
  // A sparse file one byte over the limit: refused before it is read.
  const auto huge = dir / "huge.csv";
  { std::ofstream(huge) << "t [s]\n"; }
  std::filesystem::resize_file(huge, kMaxTrajectoryCsvBytes + 1);
  const std::string huge_error = errorOf(huge);
  EXPECT_NE(huge_error.find("bytes, more than the"), std::string::npos) << huge_error;
  EXPECT_NE(errorOf(dir / "absent.csv").find("absent.csv: cannot open"), std::string::npos);
  // A real file reads.
  const auto good = dir / "good.csv";
  { std::ofstream(good) << csvText(smallTrajectory()); }
  EXPECT_EQ(errorOf(good), "");
  std::filesystem::remove_all(dir);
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
  Trajectory trajectory = smallTrajectory();
  trajectory.statistics.run_id = "documented";
  std::stringstream csv;
  writeTrajectoryCsv(trajectory, csv);
  std::string comment, header;
  std::getline(csv, comment);
  std::getline(csv, header);
  std::stringstream doc_text;
  doc_text << std::ifstream(std::string(ROTORDROP_SOURCE_DIR) + "/docs/results-format.md").rdbuf();
  const std::string doc = doc_text.str();
  ASSERT_FALSE(doc.empty());
  // The comment line, as the format says it.
  EXPECT_NE(doc.find("`# rotordrop trajectory run_id=ID version=VERSION`"), std::string::npos);
  EXPECT_EQ(comment.rfind("# rotordrop trajectory run_id=documented version=", 0), 0u) << comment;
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
