#pragma once
// What `rotordrop run` does after the command line is parsed, split out so
// that tests can drive it with a synthetic engine, metrics and figures.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::app {

struct RunSettings {
  std::string model_path;           // as given, for messages and FAILED.txt
  std::filesystem::path out_dir;    // the results folder
  bool plot = false;
  bool quiet = false;
  bool strict = false;
};

/// The stages of a run; the command uses the engines, computeDropMetrics and
/// drawDropFigures.
struct RunSteps {
  /// Throws SimulationFailed with the partial trajectory if the run breaks off.
  std::function<Trajectory()> simulate;
  std::function<DropMetrics(const Trajectory&)> metrics;
  /// Draws into the given folder; throws (FigureError) if it cannot.
  std::function<void(const std::string& dir)> draw_figures;
};

/// Runs the steps and installs the results folder as a unit (ResultsFolder.h):
///   complete run: trajectory.csv, summary.json (+ figures with plot);
///   SimulationFailed: trajectory.partial.csv and FAILED.txt, no summary.json.
/// Assigns a new run id to the trajectory before anything is written.
/// Returns the exit code: kExitSuccess; kExitFailure if the simulation
/// failed or (strict) there are validity warnings; kExitFiguresFailed if the
/// figures could not be drawn (the numeric results are installed all the same).
/// Other exceptions propagate, and nothing is installed.
int executeRun(const ModelDescription& model, const RunSettings& settings, const RunSteps& steps,
               std::ostream& out, std::ostream& err);

/// Prints every warning (code, element, time, message) to err, as errors
/// with strict; returns kExitFailure if strict and there are any, else
/// kExitSuccess.
int reportValidityWarnings(const std::vector<ValidityWarning>& warnings, bool strict,
                           std::ostream& err, const std::string& context = "");

}  // namespace rotordrop::app
