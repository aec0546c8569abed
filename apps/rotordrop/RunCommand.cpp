// rotordrop run: one model through one engine, results into a folder.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "Command.h"
#include "ProgressBar.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop::app {
namespace {

const char* const kRunHelp = R"(usage: rotordrop run MODEL.xml [options]

Simulates the rotor drop described by MODEL.xml from rest to the model's end
time and writes the results into a folder:
  trajectory.csv  time series, one row per output interval; the header names
                  each column with its unit: t [s]; per station and race
                  x [m], y [m], spin [rad/s]; per contact penetration [m]
                  (negative = open gap), normal_force [N], friction_force [N]
                  (on the shaft, along the spin direction), slip_velocity [m/s]
  summary.json    first contact, impacts, peak forces and penetration, whirl
                  per window, spins at the end, wall time and steps taken
  figures         with --plot: drop_figure.png, drop_figure.svg and the gnuplot
                  script drop_figure.gp with its data drop_figure.dat
A short summary with a verdict per bearing is printed to stdout. Nothing is
written if the model is invalid; files appear only once complete.

options:
  --out DIR             results folder (default: results/<model file name>)
  --engine NAME         simbody (default): the Simbody plugin;
                        direct: the independent state-space formulation
  --set PATH=VALUE      override a model value, e.g. --set aux1.stiffness=5e7,
                        --set simulation.end_time=150ms (PATH is element name
                        or 'simulation'/'gravity', a dot, an attribute; VALUE
                        as in the XML, unit suffix allowed). Repeatable.
  --integrator NAME     same as --set simulation.integrator=NAME:
                          rk-merson        Simbody Runge-Kutta-Merson, adaptive
                          rk3              Simbody Runge-Kutta 3, fixed step
                          rk-merson-fixed  Simbody Runge-Kutta-Merson, fixed step
                          cpodes           Simbody CPodes (BDF), adaptive
                          rk4              direct engine classical RK4, fixed step
                          dormand-prince   direct engine Dormand-Prince 5(4), adaptive
                        An integrator of the other engine falls back to that
                        engine's default (rk-merson / dormand-prince).
  --accuracy X          relative accuracy of adaptive integrators
                        (simulation.accuracy; lengths relative to the smallest
                        clearance)
  --step H              step of fixed-step integrators, s (simulation.step)
  --end-time T          simulated time, s (simulation.end_time)
  --output-interval DT  sampling interval of trajectory.csv, s
                        (simulation.output_interval)
  --plot                also draw the figures (needs gnuplot on PATH)
  --quiet               print nothing but errors
  --help                this text

exit status: 0 success, 1 invalid model or failed run, 2 bad command line.
examples:
  rotordrop run models/cases/C_journal_lost_Kb1e7_Cb1000.xml --out results/C --plot
  rotordrop run models/paper_rig.xml --set aux1.stiffness=5e7 --set aux3.stiffness=5e7
)";

struct RunOptions {
  std::string model_path;
  std::string out_dir;
  std::string engine = "simbody";
  std::vector<ParameterOverride> overrides;
  bool plot = false;
  bool quiet = false;
};

RunOptions parseRunOptions(const std::vector<std::string>& args) {
  RunOptions options;
  const std::vector<std::pair<std::string, std::string>> simulation_shorthands = {
      {"--integrator", "integrator"}, {"--accuracy", "accuracy"}, {"--step", "step"},
      {"--end-time", "end_time"}, {"--output-interval", "output_interval"}};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError("option " + arg + " needs a value");
      return args[++i];
    };
    bool shorthand = false;
    for (const auto& [flag, attribute] : simulation_shorthands)
      if (arg == flag) {
        options.overrides.push_back({"simulation." + attribute, value()});
        shorthand = true;
      }
    if (shorthand) continue;
    if (arg == "--out") {
      options.out_dir = value();
    } else if (arg == "--engine") {
      options.engine = value();
      if (options.engine != "simbody" && options.engine != "direct")
        throw UsageError("--engine must be 'simbody' or 'direct', not '" + options.engine + "'");
    } else if (arg == "--set") {
      options.overrides.push_back(parseParameterOverride(value()));
    } else if (arg == "--plot") {
      options.plot = true;
    } else if (arg == "--quiet") {
      options.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("unknown option '" + arg + "'");
    } else if (options.model_path.empty()) {
      options.model_path = arg;
    } else {
      throw UsageError("only one MODEL.xml is accepted (got '" + options.model_path +
                       "' and '" + arg + "')");
    }
  }
  if (options.model_path.empty()) throw UsageError("missing MODEL.xml");
  if (options.out_dir.empty())
    options.out_dir = "results/" + std::filesystem::path(options.model_path).stem().string();
  return options;
}

// Writes through a temporary name and renames, so that a results folder never
// holds a truncated file under its final name.
template <class Writer>
void writeAtomically(const std::filesystem::path& path, Writer&& write) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw std::runtime_error("cannot write " + partial.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + partial.string());
  }
  std::filesystem::rename(partial, path);
}

int runCommand(const std::vector<std::string>& args) {
  const RunOptions options = parseRunOptions(args);
  const ModelDescription model = readModelFile(options.model_path, options.overrides);

  const std::filesystem::path out_dir(options.out_dir);
  std::filesystem::create_directories(out_dir);

  ProgressBar progress(options.quiet ? "" : "simulating " + options.model_path);
  const Trajectory trajectory = options.engine == "direct"
                                    ? simulateDirect(model, progress.callback())
                                    : simulateWithSimbody(model, progress.callback());
  progress.finish();

  const DropMetrics metrics = computeDropMetrics(model, trajectory);
  writeAtomically(out_dir / "trajectory.csv",
                  [&](std::ostream& out) { writeTrajectoryCsv(trajectory, out); });
  writeAtomically(out_dir / "summary.json", [&](std::ostream& out) {
    writeRunSummaryJson(out, model, trajectory, metrics);
  });
  if (!options.quiet) {
    printRunSummary(std::cout, model, trajectory, metrics);
    std::cout << "results: " << out_dir.string() << "/{trajectory.csv,summary.json}\n";
  }
  if (options.plot) {
    const FigureFiles figures = drawDropFigures(out_dir.string());
    if (!options.quiet) std::cout << "figures: " << figures.png << ", " << figures.svg << '\n';
  }
  return 0;
}

const CommandRegistration kRun({"run", "simulate a model and write trajectory, summary, figures",
                                kRunHelp, runCommand});

}  // namespace
}  // namespace rotordrop::app
