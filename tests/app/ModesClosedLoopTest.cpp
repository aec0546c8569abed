// rotordrop modes on a machine levitated by controlled AMBs: the closed-loop
// poles instead of the M, C, G, K modes, and what it says it leaves out.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "AppTestSupport.h"

namespace {

using namespace rotordrop::app_test;

TEST(ModesClosedLoop, ControlledAmbCompressorPrintsItsPolesAndWritesThem) {
  const fs::path out = scratch("modes_closed_loop");
  const Outcome run = runApp("modes " + kModels + "/compressor/drop_controlled_ambs.xml --speeds 0:12000:2 --out " +
                                 out.string(),
                             Streams::Both);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text :
       {"2 controlled magnetic bearing(s): amb_nde amb_de", "closed-loop poles at the design speed 12000 rpm",
        "natural freq [Hz]", "damping ratio [-]", "the closed loop is STABLE",
        "not computed for controlled AMBs: the Campbell diagram", "neutral eigenvalues",
        "over the speeds from 0 to 12000 rpm", "closed_loop_poles.csv"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  EXPECT_EQ(run.output.find("UNSTABLE"), std::string::npos) << run.output;

  std::ifstream csv(out / "closed_loop_poles.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "speed [rpm],pole,natural_frequency [Hz],damped_frequency [Hz],damping_ratio,stable,"
            "eigenvalue_real [1/s],eigenvalue_imag [1/s]");
  int rows = 0, at_design = 0;
  for (std::string line; std::getline(csv, line); ++rows) {
    std::stringstream fields(line);
    std::string speed;
    std::getline(fields, speed, ',');
    if (std::stod(speed) == 12000) ++at_design;
  }
  // The design speed and the last of the list: twice the same poles.
  EXPECT_GT(at_design, 10);
  EXPECT_GT(rows, at_design);
  EXPECT_FALSE(fs::exists(out / "campbell.csv"));

  // The margins of the four loops, printed at the design speed and written
  // at every speed.
  for (const char* text : {"stability margins at 12000 rpm", "broken at its controller's output",
                           "gain margin down", "phase margin", "max |S|", "zone (max |S|): A <= 3"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  std::ifstream margins(out / "stability_margins.csv");
  std::getline(margins, header);
  EXPECT_EQ(header,
            "speed [rpm],bearing,axis,closed_loop_stable,gain_reduction_margin [dB],"
            "gain_reduction_frequency [Hz],gain_increase_margin [dB],gain_increase_frequency [Hz],"
            "phase_margin [deg],gain_crossover_frequency [Hz],peak_sensitivity [-],peak_sensitivity [dB],"
            "peak_sensitivity_frequency [Hz],zone");
  int margin_rows = 0;
  for (std::string line; std::getline(margins, line); ++margin_rows) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), 14u) << line;
    const std::string loop = fields[1] + "." + fields[2];
    EXPECT_TRUE(loop == "amb_nde.x" || loop == "amb_nde.y" || loop == "amb_de.x" || loop == "amb_de.y")
        << line;
    EXPECT_EQ(fields[3], "1") << line;
    // An AMB's plant is unstable: its loop has a gain reduction margin
    // (negative dB) and a phase margin.
    EXPECT_LT(std::stod(fields[4]), 0) << line;
    EXPECT_GT(std::stod(fields[8]), 0) << line;
    EXPECT_GE(std::stod(fields[10]), 1) << line;
    EXPECT_TRUE(fields[13] == "A" || fields[13] == "B" || fields[13] == "C" || fields[13] == "D") << line;
  }
  // Four loops at the design speed and at each of the two listed.
  EXPECT_EQ(margin_rows, 12);

  // The sensitivity figure (the default --plot), whole in its three formats.
  EXPECT_NE(run.output.find("sensitivity.{png,svg,pdf}"), std::string::npos) << run.output;
  for (const char* name : {"sensitivity.png", "sensitivity.svg", "sensitivity.pdf", "sensitivity.gp",
                           "sensitivity.dat"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  std::ifstream png(out / "sensitivity.png", std::ios::binary);
  std::string signature(8, '\0');
  png.read(&signature[0], 8);
  EXPECT_EQ(signature, std::string("\x89PNG\r\n\x1a\n", 8));
  std::ifstream pdf(out / "sensitivity.pdf", std::ios::binary);
  std::string pdf_start(5, '\0');
  pdf.read(&pdf_start[0], 5);
  EXPECT_EQ(pdf_start, "%PDF-");
}

TEST(ModesClosedLoop, HelpSaysWhatAControlledAmbModelGetsAndWhatNot) {
  const Outcome help = runApp("modes --help", Streams::StdoutOnly);
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"<controlled_magnetic_bearing>", "closed-loop poles", "central differences",
                           "levitated static equilibrium", "closed_loop_poles.csv", "stable (1/0)",
                           "Not computed for such a model", "With --engine simbody the poles come",
                           "not computed with --engine simbody",
                           "stability_margins.csv", "ISO 14839-3", "gain_reduction_margin [dB]",
                           "S = 1/(1+L)"})
    EXPECT_NE(help.output.find(text), std::string::npos) << text << "\n" << help.output;
}

TEST(ModesClosedLoop, SimbodyEngineWritesThePluginsPolesAndNoMargins) {
  const fs::path out = scratch("modes_closed_loop_simbody");
  const Outcome run = runApp("modes " + kModels + "/compressor/drop_controlled_ambs.xml --engine simbody "
                                 "--speeds 0:12000:2 --out " + out.string(),
                             Streams::Both);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text : {"Simbody plugin linearised about its levitated static equilibrium",
                           "closed-loop poles at the design speed 12000 rpm", "the closed loop is STABLE",
                           "closed_loop_poles.csv (from the Simbody plugin)"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  EXPECT_EQ(run.output.find("stability margins at"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out / "stability_margins.csv"));
  EXPECT_FALSE(fs::exists(out / "sensitivity.png"));

  std::ifstream csv(out / "closed_loop_poles.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "speed [rpm],pole,natural_frequency [Hz],damped_frequency [Hz],damping_ratio,stable,"
            "eigenvalue_real [1/s],eigenvalue_imag [1/s]");
  int at_design = 0, at_rest = 0;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), 8u) << line;
    EXPECT_EQ(fields[5], "1") << line;  // the shipped loop is stable
    (std::stod(fields[0]) == 12000 ? at_design : at_rest) += 1;
  }
  // The design speed twice (first and last of the list), and rest once.
  EXPECT_GT(at_rest, 10);
  EXPECT_GT(at_design, 2 * 10);
}

// The two engines reach the closed loop by independent routes; paired one to
// one their poles agree to about 1e-9 (SimbodyClosedLoopPolesTest), far
// inside the default tolerance and far outside 1e-14, which the finite
// differences of the plugin's linearisation cannot meet.
TEST(ModesClosedLoop, BothEnginesComparesThePolesAndSaysWhetherTheyAgree) {
  const std::string command = "modes " + kModels + "/compressor/drop_controlled_ambs.xml --engine both --no-plot";
  const Outcome run = runApp(command + " --out " + scratch("modes_closed_loop_both").string(), Streams::Both);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text : {"engines at the design speed 12000 rpm: direct (spin angles and rates held",
                           "relative difference", "the engines agree", "stability margins at 12000 rpm",
                           "closed_loop_poles.csv,stability_margins.csv"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  const std::string marker = "largest relative difference of the poles: ";
  const auto at = run.output.find(marker);
  ASSERT_NE(at, std::string::npos) << run.output;
  const double largest = std::stod(run.output.substr(at + marker.size()));
  EXPECT_GT(largest, 0);
  EXPECT_LT(largest, 1e-6);

  const Outcome strict = runApp(command + " --tolerance 1e-14 --out " +
                                    scratch("modes_closed_loop_both_strict").string(),
                                Streams::Both);
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  EXPECT_NE(strict.output.find("the engines DISAGREE"), std::string::npos) << strict.output;
}

}  // namespace
