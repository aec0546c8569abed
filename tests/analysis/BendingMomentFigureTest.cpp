// The bending moment figure (BendingMomentFigure.h): its data file against
// the trajectory it is drawn from, read independently here (trajectory.csv's
// header names, the model's node stations and their positions), and the
// figure drawn only for a run that has moment channels.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rotordrop/analysis/BendingMomentFigure.h"
#include "rotordrop/analysis/GnuplotSupport.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {
namespace {

// A 1 m steel shaft in ten elements on two AMBs, a ring contact at 0.7 m,
// both AMBs failing at 2 ms.
std::string shaftModel(bool beam_moments) {
  return std::string(R"(<rotordrop format="1" title="shaft on two AMBs">
  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810"/>
  <rotor name="shaft" max_element_length="100 mm" spin="100 rad/s"/>
  <section rotor="shaft" length="1 m" outer_diameter="50 mm" material="steel"/>
  <disk name="wheel" rotor="shaft" position="300 mm" mass="20" polar_inertia="0.01" diametral_inertia="0.005"/>
  <magnetic_bearing name="amb_left" rotor="shaft" position="0" stiffness="1e7" damping="1000"/>
  <magnetic_bearing name="amb_right" rotor="shaft" position="1 m" stiffness="1e7" damping="1000"/>
  <ring_contact name="td" rotor="shaft" position="700 mm" clearance="200 um" stiffness="1e8" friction="none"/>
  <failure time="2 ms" elements="amb_left amb_right"/>
  <simulation end_time="6 ms" output_interval="0.5 ms")") +
         (beam_moments ? R"( beam_moments="on")" : "") + "/>\n</rotordrop>";
}

struct CsvTable {
  std::vector<std::string> names;  // header, units stripped
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return static_cast<int>(k);
    return -1;
  }
};

CsvTable readCsv(std::istream& in) {
  CsvTable table;
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
  }
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    table.names.push_back(name.substr(0, name.find(" [")));
  while (std::getline(in, line)) {
    std::stringstream values(line);
    table.rows.emplace_back();
    for (std::string value; std::getline(values, value, ',');) table.rows.back().push_back(std::stod(value));
  }
  return table;
}

struct DataRow {
  double position_mm, peak, peak_time, levitated;
  std::string channel;
};

// The first data set (index 0) of bending_moment_figure.dat.
std::vector<DataRow> readProfile(std::istream& in) {
  std::vector<DataRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (!rows.empty()) break;
      continue;
    }
    if (line[0] == '#') continue;
    std::stringstream values(line);
    DataRow row;
    std::string levitated;
    values >> row.position_mm >> row.peak >> row.peak_time >> levitated >> row.channel;
    row.levitated = levitated == "NaN" ? NAN : std::stod(levitated);
    rows.push_back(row);
  }
  return rows;
}

// Position of the node station "shaft_n<k>", k read from the channel's
// owner "shaft_e<k>" (+1 for end b).
double nodePosition(const ModelDescription& model, const std::string& channel) {
  const std::size_t e = channel.find("_e"), dot = channel.find('.');
  const int element = std::stoi(channel.substr(e + 2, dot - e - 2));
  const bool end_b = channel.substr(dot + 1) == "bending_moment_b";
  const int node = element + (end_b ? 1 : 0);
  for (const auto& station : model.stations) {
    const std::size_t n = station.name.rfind("_n");
    if (station.rotor == "shaft" && n != std::string::npos && std::stoi(station.name.substr(n + 2)) == node)
      return station.position_m;
  }
  ADD_FAILURE() << "no node station " << node;
  return NAN;
}

TEST(BendingMomentFigure, DataAreTheChannelsPeaksAtTheNodePositions) {
  const ModelDescription model = readModelString(shaftModel(true), "shaft.xml");
  // A made-up history with sign changes, so that the peak is of |M|.
  Trajectory trajectory;
  trajectory.station_names.clear();
  for (const auto& s : model.stations) trajectory.station_names.push_back(s.name);
  for (const auto& r : model.races) trajectory.race_names.push_back(r.name);
  for (const auto& c : model.ring_contacts) trajectory.contact_names.push_back(c.name);
  trajectory.channels = modelOutputChannels(model);
  const double drop_s = 2.2e-3;
  for (int k = 0; k < 12; ++k) {
    TrajectorySample sample;
    sample.time_s = 0.5e-3 * k;
    sample.stations.assign(model.stations.size(), BodySample{});
    sample.races.assign(model.races.size(), BodySample{});
    sample.contacts.assign(model.ring_contacts.size(), ContactSample{});
    for (std::size_t j = 0; j < trajectory.channels.size(); ++j)
      sample.channels.push_back(100 * std::sin(0.7 * k + 1.3 * j) * (1 + 0.1 * j));
    trajectory.samples.push_back(sample);
  }
  std::stringstream csv;
  writeTrajectoryCsv(trajectory, csv);
  const std::string csv_text = csv.str();
  std::istringstream csv_in(csv_text);
  const Trajectory read_back = readTrajectoryCsv(csv_in, "trajectory.csv", trajectory.race_names);
  std::istringstream table_in(csv_text);
  const CsvTable table = readCsv(table_in);

  ResultsInfo info;
  info.title = model.title;
  info.drop_time_s = drop_s;
  const RotorMomentLayout layout = rotorMomentLayout(model);
  std::stringstream data;
  writeBendingMomentData(data, info, layout, bendingMomentProfile(layout, read_back, drop_s));
  const std::vector<DataRow> rows = readProfile(data);

  ASSERT_EQ(model.rotor_meshes.size(), 1u);
  const std::size_t elements = model.rotor_meshes[0].elements.size();
  ASSERT_GE(elements, 10u);
  ASSERT_EQ(rows.size(), 2 * elements);
  const int t_column = table.column("t");
  ASSERT_EQ(t_column, 0);
  for (const auto& row : rows) {
    SCOPED_TRACE(row.channel);
    const int column = table.column(row.channel);
    ASSERT_GT(column, 0);
    double peak = 0, peak_time = 0, levitated = NAN;
    for (const auto& values : table.rows) {
      const double m = std::abs(values[column]);
      if (m > peak) peak = m, peak_time = values[t_column];
      if (values[t_column] <= drop_s) levitated = m;
    }
    EXPECT_NEAR(row.peak, peak, 1e-8 * peak);
    EXPECT_NEAR(row.peak_time, peak_time, 1e-12);
    EXPECT_NEAR(row.levitated, levitated, 1e-8 * peak);
    EXPECT_NEAR(row.position_mm, 1e3 * nodePosition(model, row.channel), 1e-6);
  }
  // The supports: the two AMBs at the ends and the contact at 0.7 m.
  std::string text = data.str();
  EXPECT_NE(text.find("\n0 AMB amb_left\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n1000 AMB amb_right\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n700 contact td\n"), std::string::npos) << text;
}

TEST(BendingMomentFigure, NoMomentChannelsNoProfile) {
  const ModelDescription model = readModelString(shaftModel(false), "shaft.xml");
  Trajectory trajectory;
  trajectory.channels = modelOutputChannels(model);
  TrajectorySample sample;
  sample.channels.assign(trajectory.channels.size(), 1.0);
  trajectory.samples.push_back(sample);
  EXPECT_FALSE(hasBendingMomentChannels(trajectory));
  EXPECT_TRUE(bendingMomentProfile(rotorMomentLayout(model), trajectory, 0.1).empty());
}

int runShell(const std::string& command_line) {
  const int status = std::system((command_line + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A real run through the app with --plot: the figure is drawn when the run
// has moment channels, its envelope is trajectory.csv's column maximum; with
// beam_moments off no file of it is written.
TEST(BendingMomentFigure, RunPlotDrawsItOnlyWithMomentChannels) {
  if (findExecutableOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "beam_moments on" : "beam_moments off");
    const std::string base = std::string(ROTORDROP_BINARY_DIR) + "/test_moment_figure_" + (on ? "on" : "off");
    const std::string model_path = base + ".xml", out = base + "_results";
    { std::ofstream(model_path) << shaftModel(on); }
    runShell("rm -rf '" + out + "'");
    ASSERT_EQ(runShell(std::string("'") + ROTORDROP_APP + "' run '" + model_path + "' --engine direct --out '" +
                       out + "' --plot --quiet"),
              0);
    EXPECT_TRUE(isRegularFile(out + "/drop_figure.png"));
    for (const char* extension : {".png", ".svg", ".pdf", ".gp", ".dat"})
      EXPECT_EQ(isRegularFile(out + "/bending_moment_figure" + extension), on) << extension;
    if (!on) continue;
    for (const char* extension : {".png", ".svg", ".pdf"})
      EXPECT_EQ(figureDefect(out + "/bending_moment_figure" + extension), "");
    std::ifstream csv(out + "/trajectory.csv"), data(out + "/bending_moment_figure.dat");
    const CsvTable table = readCsv(csv);
    const auto rows = readProfile(data);
    const ModelDescription model = readModelFile(model_path);
    ASSERT_EQ(rows.size(), 2 * model.rotor_meshes.at(0).elements.size());
    double largest = 0;
    for (const auto& row : rows) {
      SCOPED_TRACE(row.channel);
      const int column = table.column(row.channel);
      ASSERT_GT(column, 0);
      double peak = 0;
      for (const auto& values : table.rows) peak = std::max(peak, std::abs(values[column]));
      // The data file carries 9 significant digits.
      EXPECT_NEAR(row.peak, peak, 1e-8 * peak + 1e-12);
      EXPECT_NEAR(row.position_mm, 1e3 * nodePosition(model, row.channel), 1e-6);
      largest = std::max(largest, peak);
    }
    EXPECT_GT(largest, 0);
    // `rotordrop plot` on the same folder draws it again, the model read
    // from summary.json's source_file.
    runShell("rm -f '" + out + "'/bending_moment_figure.*");
    ASSERT_EQ(runShell(std::string("'") + ROTORDROP_APP + "' plot '" + out + "'"), 0);
    EXPECT_EQ(figureDefect(out + "/bending_moment_figure.png"), "");
  }
}

}  // namespace
}  // namespace rotordrop
