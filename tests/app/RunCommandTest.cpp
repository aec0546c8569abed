// The rotordrop command as a user meets it: exit codes, messages, and what it
// writes (or, for bad input, does not write).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

Outcome runApp(const std::string& arguments) {
  const std::string command = std::string(ROTORDROP_APP) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ROTORDROP_BINARY_DIR) / "tests" / "app_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

const std::string kModels = ROTORDROP_MODELS_DIR;

TEST(RunCommand, HelpExplainsEveryOption) {
  const Outcome help = runApp("run --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--out", "--engine", "--set", "--integrator", "--accuracy", "--step",
                             "--end-time", "--output-interval", "--plot", "--quiet"})
    EXPECT_NE(help.output.find(option), std::string::npos) << option;
}

TEST(RunCommand, InvalidModelFailsWithFileAndLineAndWritesNothing) {
  const fs::path dir = scratch("invalid");
  fs::create_directories(dir);
  const fs::path model = dir / "bad.xml";
  std::ofstream(model) << "<rotordrop format=\"1\">\n"
                          "  <station name=\"M1\" mass=\"-1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n"
                          "</rotordrop>\n";
  const fs::path out = dir / "results";
  const Outcome run = runApp("run " + model.string() + " --out " + out.string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("bad.xml:2:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("mass"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "no partial output for an invalid model";
}

TEST(RunCommand, BadCommandLineIsAUsageError) {
  EXPECT_EQ(runApp("run").exit_code, 2);
  EXPECT_EQ(runApp("run " + kModels + "/paper_rig.xml --engine abaqus").exit_code, 2);
  EXPECT_EQ(runApp("run " + kModels + "/paper_rig.xml --frobnicate").exit_code, 2);
  const Outcome bad_set = runApp("run " + kModels + "/paper_rig.xml --set aux1.stifness=5e7 --quiet");
  EXPECT_EQ(bad_set.exit_code, 1);
  EXPECT_NE(bad_set.output.find("stifness"), std::string::npos) << bad_set.output;
}

TEST(RunCommand, ShortRunWritesTrajectoryWithUnitsAndSummary) {
  const fs::path out = scratch("short_run");
  for (const char* engine : {"simbody", "direct"}) {
    SCOPED_TRACE(engine);
    const Outcome run = runApp("run " + kModels + "/cases/C_journal_lost_Kb1e7_Cb1000.xml --engine " +
                               engine + " --end-time 0.12 --output-interval 1e-3 --out " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::ifstream csv(out / "trajectory.csv");
    std::string header;
    std::getline(csv, header);
    for (const char* column : {"t [s]", "M1.x [m]", "M2.spin [rad/s]", "race1.y [m]",
                               "contact1.normal_force [N]", "jb_bore.slip_velocity [m/s]"})
      EXPECT_NE(header.find(column), std::string::npos) << column;
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, 121);  // 0 .. 0.12 s every 1 ms
    std::stringstream summary;
    summary << std::ifstream(out / "summary.json").rdbuf();
    EXPECT_NE(summary.str().find(std::string("\"engine\": \"") + engine + "\""), std::string::npos);
    EXPECT_FALSE(fs::exists(out / "trajectory.csv.partial"));
  }
}

}  // namespace
