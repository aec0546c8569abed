#pragma once
// Helpers shared by the app suite: running the rotordrop executable, scratch
// folders, and synthetic trajectories for the in-process tests.

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::app_test {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;  // what was captured (see runApp's streams)
};

enum class Streams { Both, StdoutOnly, StderrOnly };

/// Runs a shell command line, capturing the chosen streams.
inline Outcome runShell(const std::string& command_line, Streams streams = Streams::Both) {
  const char* redirect = streams == Streams::Both         ? " 2>&1"
                         : streams == Streams::StdoutOnly ? " 2>/dev/null"
                                                          : " 2>&1 >/dev/null";
  const std::string command = "{ " + command_line + "; }" + redirect;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline Outcome runApp(const std::string& arguments, Streams streams = Streams::Both) {
  return runShell(std::string(ROTORDROP_APP) + " " + arguments, streams);
}

/// An empty scratch path under the build tree (removed if it exists).
inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ROTORDROP_BINARY_DIR) / "tests" / "app_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

inline std::string readText(const fs::path& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

inline void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const std::string kModels = ROTORDROP_MODELS_DIR;
const std::string kCaseC = kModels + "/cases/C_journal_lost_Kb1e7_Cb1000.xml";

/// The model's bodies and contacts, at rest at their centres, sampled every
/// millisecond up to end_s: enough for the metrics and the writers.
inline Trajectory restingTrajectory(const ModelDescription& model, double end_s) {
  Trajectory t;
  for (const auto& s : model.stations) t.station_names.push_back(s.name);
  for (const auto& r : model.races) t.race_names.push_back(r.name);
  for (const auto& c : model.ring_contacts) t.contact_names.push_back(c.name);
  for (int k = 0; k * 1e-3 <= end_s + 1e-12; ++k) {
    TrajectorySample sample;
    sample.time_s = k * 1e-3;
    sample.stations.resize(model.stations.size());
    sample.races.resize(model.races.size());
    sample.contacts.resize(model.ring_contacts.size());
    for (auto& c : sample.contacts) c.penetration_m = -1e-4;
    t.samples.push_back(sample);
  }
  t.statistics.engine = "synthetic";
  t.statistics.integrator = "none";
  return t;
}

/// Files in dir (names only), sorted.
inline std::string listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const auto& n : names) text += n + " ";
  return text;
}

}  // namespace rotordrop::app_test
