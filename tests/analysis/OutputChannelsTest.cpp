// The elements' output channels downstream of the engines: their columns in
// trajectory.csv (written, read back, old files without them), the lookup by
// name, the model's channel list and its count, the comparison of two
// trajectories with different channel sets, the peaks in summary.json and the
// support-load column of the drop figure. Values are synthetic, so every
// expected number follows from how the samples were built.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "FigureDataOf.h"
#include "SyntheticDrop.h"
#include "rotordrop/analysis/ChannelPeaks.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {
namespace {

using testing::makeTrajectory;
using testing::syntheticModel;

// The synthetic model's channels as docs/results-format.md lists them.
const std::vector<OutputChannel> kSyntheticChannels = {
    {"amb1", "force_x", "N"},     {"amb1", "force_y", "N"},     {"amb3", "force_x", "N"},
    {"amb3", "force_y", "N"},     {"support1", "force_x", "N"}, {"support1", "force_y", "N"},
    {"support1", "drag_torque", "N m"}, {"support3", "force_x", "N"},
    {"support3", "force_y", "N"}, {"support3", "drag_torque", "N m"}};

// The synthetic drop with channels: amb1's force (3k, -4k) N before the drop
// at sample 1, support1's load rising as (1, 1) kN * i, its drag torque -0.01 i.
Trajectory withChannels(const ModelDescription& model) {
  Trajectory trajectory = makeTrajectory(model, 1e-3, 0.01, [](int i, TrajectorySample& sample) {
    sample.channels.assign(10, 0.0);
    if (i == 1) {
      sample.channels[0] = 3e3;
      sample.channels[1] = -4e3;
    }
    sample.channels[4] = 1e3 * i;
    sample.channels[5] = 1e3 * i;
    sample.channels[6] = -0.01 * i;
  });
  trajectory.channels = kSyntheticChannels;
  return trajectory;
}

TEST(ModelOutputChannels, ListAndCountFollowTheDocumentedOrder) {
  ModelDescription model = syntheticModel();
  EXPECT_EQ(modelOutputChannels(model), kSyntheticChannels);
  EXPECT_EQ(modelOutputChannelCount(model), 10u);
  // 2 + 3 + 2 + 4 channels for one of each further kind.
  model.fluid_film_bearings.push_back({});
  model.fluid_film_bearings.back().name = "jb";
  model.mounts.push_back({});
  model.mounts.back().name = "front";
  model.housings.push_back({});
  model.housings.back().name = "casing";
  const auto channels = modelOutputChannels(model);
  EXPECT_EQ(modelOutputChannelCount(model), 18u);
  ASSERT_EQ(channels.size(), 18u);
  EXPECT_EQ(channels[4], (OutputChannel{"jb", "force_x", "N"}));
  EXPECT_EQ(channels[12], (OutputChannel{"front", "force_x", "N"}));
  EXPECT_EQ(channels[14], (OutputChannel{"casing", "x", "m"}));
  EXPECT_EQ(channels[17], (OutputChannel{"casing", "tilt_y", "rad"}));
}

TEST(OutputChannelsCsv, ChannelsAreWrittenAfterTheContactsAndReadBack) {
  const auto model = syntheticModel();
  const Trajectory trajectory = withChannels(model);
  std::stringstream csv;
  writeTrajectoryCsv(trajectory, csv);
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("aux3.slip_velocity [m/s],amb1.force_x [N],amb1.force_y [N]"),
            std::string::npos)
      << header;
  EXPECT_NE(header.find(",support3.drag_torque [N m]"), std::string::npos) << header;
  csv.seekg(0);
  const Trajectory read = readTrajectoryCsv(csv, "t.csv", {"race1", "race3"});
  EXPECT_EQ(read.channels, kSyntheticChannels);
  EXPECT_EQ(read.station_names, trajectory.station_names);
  EXPECT_EQ(read.contact_names, trajectory.contact_names);
  ASSERT_EQ(read.samples.size(), trajectory.samples.size());
  EXPECT_EQ(read.samples[1].channels[0], 3e3);
  EXPECT_EQ(read.samples[1].channels[1], -4e3);
  EXPECT_DOUBLE_EQ(read.samples[7].channels[6], -0.07);
  EXPECT_EQ(read.channelIndex("support1.drag_torque"), 6);
  EXPECT_EQ(read.channelIndex("support1.spin"), -1);
}

TEST(OutputChannelsCsv, AFileWithoutChannelsReadsWithNone) {
  std::istringstream csv(
      "t [s],M1.x [m],M1.y [m],M1.spin [rad/s],c.penetration [m],c.normal_force [N],"
      "c.friction_force [N],c.slip_velocity [m/s]\n0,1,2,3,4,5,6,7\n");
  const Trajectory read = readTrajectoryCsv(csv, "old.csv", {});
  EXPECT_TRUE(read.channels.empty());
  ASSERT_EQ(read.samples.size(), 1u);
  EXPECT_TRUE(read.samples[0].channels.empty());
  EXPECT_EQ(read.samples[0].contacts[0].slip_velocity_m_s, 7);
  EXPECT_EQ(read.channelIndex("M1.x"), -1);  // a body's column is no channel
}

TEST(OutputChannelsCsv, AHousingsXAndYAreChannelsNotABody) {
  std::istringstream csv(
      "t [s],M1.x [m],M1.y [m],M1.spin [rad/s],casing.x [m],casing.y [m],casing.tilt_x [rad],"
      "casing.tilt_y [rad]\n0,1,2,3,4,5,6,7\n");
  const Trajectory read = readTrajectoryCsv(csv, "h.csv", {});
  EXPECT_EQ(read.station_names, std::vector<std::string>{"M1"});
  ASSERT_EQ(read.channels.size(), 4u);
  EXPECT_EQ(read.channels[2], (OutputChannel{"casing", "tilt_x", "rad"}));
  EXPECT_EQ(read.samples[0].channels, (std::vector<double>{4, 5, 6, 7}));
}

std::string readError(const std::string& text) {
  std::istringstream csv(text);
  try {
    readTrajectoryCsv(csv, "bad.csv", {});
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "accepted";
}

TEST(OutputChannelsCsv, AMalformedChannelHeaderIsAnErrorAtItsLine) {
  const std::string bodies = "t [s],M1.x [m],M1.y [m],M1.spin [rad/s],";
  for (const std::string bad : {"amb1.force_x", "force_x [N]", "amb1. [N]", "amb1.force_x []",
                                "amb1.force_x [N"}) {
    const std::string message = readError("# a comment\n" + bodies + bad + "\n0,1,2,3,4\n");
    EXPECT_EQ(message.rfind("bad.csv:2: column 5 '" + bad + "'", 0), 0u) << message;
    EXPECT_NE(message.find("'owner.quantity [unit]'"), std::string::npos) << message;
  }
  EXPECT_EQ(readError(bodies + "a.f [N],a.f [N]\n0,1,2,3,4,5\n"),
            "bad.csv:1: channel 'a.f' appears twice");
}

TEST(OutputChannelsCsv, ASampleWithTheWrongNumberOfChannelValuesIsNotWritten) {
  Trajectory trajectory = withChannels(syntheticModel());
  trajectory.samples[3].channels.pop_back();
  std::ostringstream csv;
  EXPECT_THROW(writeTrajectoryCsv(trajectory, csv), std::invalid_argument);
}

TEST(OutputChannelsComparison, OnlyTheChannelsBothTrajectoriesHaveAreCompared) {
  const auto model = syntheticModel();
  const Trajectory with = withChannels(model);
  const Trajectory without = makeTrajectory(model, 1e-3, 0.01, [](int, TrajectorySample&) {});
  EXPECT_TRUE(largestChannelDifferences(with, without, 1).empty());
  EXPECT_TRUE(largestChannelDifferences(without, with, 1).empty());
  EXPECT_EQ(largestStationSeparation(with, without, 1), (std::vector<double>{0, 0, 0}));

  // Another set: only support1's force, in the other order, offset by 50 N in y.
  Trajectory other = makeTrajectory(model, 1e-3, 0.01, [](int i, TrajectorySample& sample) {
    sample.channels = {1e3 * i + 50, 1e3 * i, 42};
  });
  other.channels = {{"support1", "force_y", "N"}, {"support1", "force_x", "N"}, {"extra", "q", "1"}};
  const auto differences = largestChannelDifferences(with, other, 0.0055);
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_EQ(differences[0].column, "support1.force_x");
  EXPECT_EQ(differences[0].largest_difference, 0.0);
  EXPECT_EQ(differences[1].column, "support1.force_y");
  EXPECT_DOUBLE_EQ(differences[1].largest_difference, 50);
  EXPECT_DOUBLE_EQ(differences[1].largest_magnitude, 5050);  // sample 5, t = 5 ms < 5.5 ms

  other.channels[1].unit = "kN";
  EXPECT_THROW(largestChannelDifferences(with, other, 1), std::invalid_argument);
}

TEST(OutputChannelsPeaks, VectorsArePairedAndScalarsTakeTheirLargestMagnitude) {
  const auto peaks = channelPeaks(withChannels(syntheticModel()));
  ASSERT_EQ(peaks.size(), 6u);
  EXPECT_EQ(peaks[0].owner, "amb1");
  EXPECT_EQ(peaks[0].quantity, "force");
  EXPECT_EQ(peaks[0].unit, "N");
  EXPECT_DOUBLE_EQ(peaks[0].peak_magnitude, 5e3);  // |(3, -4)| kN
  EXPECT_DOUBLE_EQ(peaks[0].peak_time_s, 1e-3);
  EXPECT_EQ(peaks[1].owner, "amb3");
  EXPECT_EQ(peaks[1].peak_magnitude, 0.0);
  EXPECT_DOUBLE_EQ(peaks[2].peak_magnitude, 1e4 * std::sqrt(2.0));  // last sample, i = 10
  EXPECT_DOUBLE_EQ(peaks[2].peak_time_s, 0.01);
  EXPECT_EQ(peaks[3].quantity, "drag_torque");
  EXPECT_EQ(peaks[3].unit, "N m");
  EXPECT_DOUBLE_EQ(peaks[3].peak_magnitude, 0.1);

  Trajectory housing;
  housing.channels = {{"casing", "x", "m"}, {"casing", "y", "m"}, {"casing", "tilt_x", "rad"},
                      {"casing", "tilt_y", "rad"}};
  housing.samples.resize(2);
  housing.samples[0].channels = {0, 0, 0, 0};
  housing.samples[1].time_s = 1;
  housing.samples[1].channels = {-6e-6, 8e-6, 5e-4, -12e-4};
  const auto housing_peaks = channelPeaks(housing);
  ASSERT_EQ(housing_peaks.size(), 2u);
  EXPECT_EQ(housing_peaks[0].quantity, "displacement");
  EXPECT_DOUBLE_EQ(housing_peaks[0].peak_magnitude, 1e-5);
  EXPECT_EQ(housing_peaks[1].quantity, "tilt");
  EXPECT_DOUBLE_EQ(housing_peaks[1].peak_magnitude, 13e-4);
  EXPECT_TRUE(channelPeaks(Trajectory{}).empty());
}

nlohmann::json summaryOf(const ModelDescription& model, const Trajectory& trajectory) {
  std::ostringstream out;
  writeRunSummaryJson(out, model, trajectory, computeDropMetrics(model, trajectory));
  return nlohmann::json::parse(out.str());
}

TEST(OutputChannelsSummary, SummaryJsonListsEachPeakAndNoneWithoutChannels) {
  const auto model = syntheticModel();
  const auto json = summaryOf(model, withChannels(model));
  const auto& peaks = json.at("channel_peaks");
  ASSERT_EQ(peaks.size(), 6u);
  EXPECT_EQ(peaks[0].at("owner"), "amb1");
  EXPECT_EQ(peaks[0].at("quantity"), "force");
  EXPECT_EQ(peaks[0].at("unit"), "N");
  EXPECT_DOUBLE_EQ(peaks[0].at("peak_magnitude").get<double>(), 5e3);
  EXPECT_DOUBLE_EQ(peaks[0].at("peak_time_s").get<double>(), 1e-3);
  EXPECT_EQ(peaks[3].at("quantity"), "drag_torque");
  const auto without = summaryOf(model, makeTrajectory(model, 1e-3, 0.01, [](int, TrajectorySample&) {}));
  EXPECT_TRUE(without.at("channel_peaks").empty());
}

TEST(OutputChannelsFigure, TheDropFigureDrawsAHousingStopsForceBesideTheSupportLoads) {
  const auto model = syntheticModel();
  Trajectory trajectory = withChannels(model);
  trajectory.channels.push_back({"support3", "stop_force", "N"});
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i)
    trajectory.samples[i].channels.push_back(250.0 * static_cast<double>(i));
  const test::FigureData figure = test::figureDataOf(model, trajectory, "output_channels_stop_figure");
  const ResultsInfo& info = figure.info;
  // After the two supports' |F|, the stop's force in kN (sample 2).
  EXPECT_NE(figure.header.find("24 support3.load [kN], 25 support3 stop.load [kN]"), std::string::npos)
      << figure.header;
  const std::vector<double>& columns = figure.rows.at(2);
  ASSERT_EQ(columns.size(), 25u);
  EXPECT_DOUBLE_EQ(columns[24], 0.5);
  std::ostringstream script;
  writeFigureScript(script, info, trajectory, "drop_figure.dat");
  EXPECT_NE(script.str().find("data using 1:25 with lines title 'support3 stop'"), std::string::npos)
      << script.str();
}

TEST(OutputChannelsFigure, TheDropFigureDrawsEachSupportsLoadFromItsChannels) {
  const auto model = syntheticModel();
  const Trajectory trajectory = withChannels(model);
  const test::FigureData figure = test::figureDataOf(model, trajectory, "output_channels_figure");
  const ResultsInfo& info = figure.info;
  EXPECT_EQ(info.race_support_names, (std::vector<std::string>{"support1", "support3"}));
  // 22 columns as without channels, then |F| in kN of each support (sample 3).
  EXPECT_NE(figure.header.find("23 support1.load [kN], 24 support3.load [kN]"), std::string::npos)
      << figure.header;
  const std::vector<double>& columns = figure.rows.at(3);
  ASSERT_EQ(columns.size(), 24u);
  EXPECT_NEAR(columns[22], 3 * std::sqrt(2.0), 1e-8);
  EXPECT_EQ(columns[23], 0.0);
  std::ostringstream script;
  writeFigureScript(script, info, trajectory, "drop_figure.dat");
  EXPECT_NE(script.str().find("touchdown bearing load |F| (race supports, ball bearings, housing stops)"),
            std::string::npos);
  EXPECT_NE(script.str().find("data using 1:23 with lines title 'support1'"), std::string::npos)
      << script.str();

  // A trajectory without channels: the panel says so instead.
  const Trajectory plain = makeTrajectory(model, 1e-3, 0.01, [](int, TrajectorySample&) {});
  std::ostringstream plain_script;
  writeFigureScript(plain_script, info, plain, "drop_figure.dat");
  EXPECT_NE(plain_script.str().find("no support load channels"), std::string::npos);
}

}  // namespace
}  // namespace rotordrop
