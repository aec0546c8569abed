// rotordrop run: one model through one engine, results into a folder.
#include "RunCommand.h"

#include <csignal>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "Command.h"
#include "FailureHints.h"
#include "ProgressBar.h"
#include "ResultsFolder.h"
#include "rotordrop/analysis/BendingMomentFigure.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelWriter.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/simbody/SimbodyLiveView.h"

namespace rotordrop::app {
namespace fs = std::filesystem;

namespace {

const char* const kRunDescription = R"(
Simulates the rotor drop described by MODEL.xml from rest to the model's end
time and writes the results into a folder:
  trajectory.csv  time series, one row per output interval; the header names
                  each column with its unit: t [s]; per station and race
                  x [m], y [m], spin [rad/s]; per contact penetration [m]
                  (negative = open gap), normal_force [N], friction_force [N]
                  (on the shaft, along the spin direction), slip_velocity [m/s]
  summary.json    first contact, impacts, peak forces and penetration, whirl
                  per window, spins at the end, wall time and steps taken
  resolved_model.xml  the model as run: every default and the --set
                  overrides applied ('rotordrop resolve' form); run it again
                  to repeat the run
  figures         with --plot: drop_figure.png and touchdown_figure.png (and
                  .svg, .pdf) with their gnuplot scripts (.gp) and data
                  (.dat), as 'rotordrop plot' draws them (see its --help);
                  with simulation.beam_moments=on also
                  bending_moment_figure.png (|M| along the rotor)
A short summary with a verdict per bearing is printed to stdout.

The folder is written as a unit: the run writes into a private folder beside
it (OUT.tmp-<pid>-<random>) and moves that into place once complete, replacing
an earlier result whole. Files of an earlier run (e.g. its figures) never stay
beside new results; of two runs into one folder the last to finish wins. A
folder holding other files but no results is never replaced. Nothing is
written if the model is invalid. Every run has a run id (16 hex digits) that
its summary.json and trajectory.csv carry.
If the simulation breaks off (e.g. a non-finite state), the folder holds
trajectory.partial.csv (the samples up to the failure) and FAILED.txt (the
message) and no summary.json, and the exit status is 1.
Results outside the model's validity range (docs/metrics.md) are printed to
stderr as warnings; with --strict they are errors (exit status 1, the results
are written all the same).
With --visualize the Simbody engine's run is shown live in Simbody's own
visualizer (simbody-visualizer, Debian package libsimbody3.7) while it is
computed: the rotor's shafts, disks, races, fixed rings and bearing stators
(shapes as in 'rotordrop vtk', docs/animation.md) with lateral displacements
magnified --visualize-scale times, a frame every --visualize-interval of
simulated time (the run slows to about 30 frames per second of wall time;
the results are the same as without). The window closes when the run ends;
closing it earlier lets the run go on unseen. Without an X display ($DISPLAY
unset), or with --engine direct, nothing is run: the message says why, and
the exit status is 1 (no display) or 2 (direct engine).
)";

const char* const kRunExamples = R"(
examples:
  rotordrop run models/cases/C_journal_lost_Kb1e7_Cb1000.xml --out results/C --plot
  rotordrop run models/paper_rig.xml --set aux1.stiffness=5e7 --set aux3.stiffness=5e7
  rotordrop run models/paper_rig.xml --engine=direct --end-time=150ms)";

struct RunOptions {
  std::string model_path;
  std::string out_dir;
  std::string engine = "simbody";
  std::vector<ParameterOverride> overrides;  // in command-line order
  bool plot = false;
  bool quiet = false;
  bool strict = false;
  bool visualize = false;
  LiveViewSettings live_view;
};

void writeFile(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  write(out);
  out.flush();
  if (!out) throw std::runtime_error("error while writing " + path.string());
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

std::string timeText(double time_s) {
  if (std::isnan(time_s)) return "";
  char text[48];
  std::snprintf(text, sizeof text, "t = %.6g s", time_s);
  return text;
}

int runCommand(const RunOptions& options) {
  if (options.visualize && options.engine == "direct")
    throw UsageError("--visualize shows the Simbody engine's run in simbody-visualizer; the direct "
                     "engine has no live view (drop --engine direct, or use 'rotordrop animate' and "
                     "'rotordrop vtk' on its results)");
  const ModelDescription model = readModelFile(options.model_path, options.overrides);
  if (options.visualize) {
    const std::string unavailable = liveViewUnavailable();
    if (!unavailable.empty()) {
      std::cerr << "rotordrop run --visualize: " << unavailable << "; nothing was run\n";
      return kExitFailure;
    }
    // A closed visualizer window must not kill the run through its pipe.
    std::signal(SIGPIPE, SIG_IGN);
  }
  RunSettings settings;
  settings.model_path = options.model_path;
  settings.out_dir = options.out_dir.empty()
                         ? defaultResultsFolder(options.model_path, options.overrides)
                         : fs::path(options.out_dir);
  settings.plot = options.plot;
  settings.quiet = options.quiet;
  settings.strict = options.strict;

  ProgressBar progress(options.quiet ? "" : "simulating " + options.model_path);
  RunSteps steps;
  steps.simulate = [&] {
    // Erase the bar before any message, also when the engine throws.
    struct EraseBar {
      ProgressBar& bar;
      ~EraseBar() { bar.finish(); }
    } erase{progress};
    if (options.visualize) return simulateWithSimbody(model, progress.callback(), options.live_view);
    return options.engine == "direct" ? simulateDirect(model, progress.callback())
                                      : simulateWithSimbody(model, progress.callback());
  };
  steps.metrics = [&](const Trajectory& trajectory) { return computeDropMetrics(model, trajectory); };
  steps.draw_figures = [&model](const std::string& dir) {
    drawDropFigures(dir);
    drawBendingMomentFigure(dir, [&model] { return rotorMomentLayout(model); });
  };
  return executeRun(model, settings, steps, std::cout, std::cerr);
}

std::function<int()> setupRun(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  app.description(kRunDescription);
  app.footer(std::string(kExitCodeHelp) + kRunExamples);
  app.add_option("MODEL.xml", options->model_path, "the model file (docs/model-format.md)")
      ->required()
      ->type_name("");
  app.add_option("--out", options->out_dir,
                 "results folder (default: results/<model file stem>; with\n"
                 "--set or the simulation options below\n"
                 "results/<model file stem>-<8 hex digits>, a hash of the\n"
                 "sorted overrides, so a variant keeps its own folder)")
      ->type_name("DIR");
  app.add_option("--engine", options->engine,
                 "simbody (default): the Simbody plugin;\n"
                 "direct: the independent state-space formulation")
      ->check(CLI::IsMember({"simbody", "direct"}))
      ->type_name("NAME");
  app.add_option_function<std::string>(
         "--set",
         [options](const std::string& text) { options->overrides.push_back(parseOverrideArgument(text)); },
         "override a model value, e.g. --set aux1.stiffness=5e7,\n"
         "--set simulation.end_time=150ms (PATH is element name\n"
         "or 'simulation'/'gravity', a dot, an attribute; VALUE\n"
         "as in the XML, unit suffix allowed). Repeatable; applied\n"
         "in command-line order, a later value wins.")
      ->type_name("PATH=VALUE")
      ->trigger_on_parse();
  struct Shorthand {
    const char* flag;
    const char* attribute;
    const char* type;
    const char* help;
  };
  const Shorthand shorthands[] = {
      {"--integrator", "integrator", "NAME",
       "same as --set simulation.integrator=NAME:\n"
       "  rk-merson        Simbody Runge-Kutta-Merson, adaptive\n"
       "  rk3              Simbody Runge-Kutta 3, fixed step\n"
       "  rk-merson-fixed  Simbody Runge-Kutta-Merson, fixed step\n"
       "  cpodes           Simbody CPodes (BDF), adaptive\n"
       "  rk4              direct engine classical RK4, fixed step\n"
       "  dormand-prince   direct engine Dormand-Prince 5(4), adaptive\n"
       "An integrator of the other engine falls back to that\n"
       "engine's default (rk-merson / dormand-prince)."},
      {"--accuracy", "accuracy", "X",
       "relative accuracy of adaptive integrators\n"
       "(simulation.accuracy; lengths relative to the smallest\n"
       "clearance)"},
      {"--step", "step", "H", "step of fixed-step integrators, s (simulation.step)"},
      {"--end-time", "end_time", "T", "simulated time, s (simulation.end_time)"},
      {"--output-interval", "output_interval", "DT",
       "sampling interval of trajectory.csv, s\n(simulation.output_interval)"},
  };
  for (const auto& s : shorthands) {
    const std::string path = std::string("simulation.") + s.attribute;
    app.add_option_function<std::string>(
           s.flag, [options, path](const std::string& value) { options->overrides.push_back({path, value}); },
           s.help)
        ->type_name(s.type)
        ->trigger_on_parse();
  }
  app.add_flag("--plot", options->plot,
               "also draw the figures (needs gnuplot on PATH) into the\n"
               "folder before it is moved into place; if they cannot be\n"
               "drawn the numeric results are installed and the exit\n"
               "status is 4");
  app.add_flag("--quiet", options->quiet, "print nothing but errors and validity warnings");
  app.add_flag("--strict", options->strict,
               "fail (exit status 1, after writing the results) if a\n"
               "result is outside the model's validity range");
  app.add_flag("--visualize", options->visualize,
               "show the run live in simbody-visualizer (needs an X\n"
               "display and the simbody engine; see above)");
  app.add_option("--visualize-scale", options->live_view.displacement_scale,
                 "lateral displacement magnification of the live view\n(default 100)")
      ->check(positiveNumber())
      ->type_name("F");
  app.add_option("--visualize-interval", options->live_view.frame_interval_s,
                 "simulated time between frames of the live view, s\n(default 0.001)")
      ->check(positiveNumber())
      ->type_name("DT");
  return [options] { return runCommand(*options); };
}

const CommandRegistration kRun({"run", "simulate a model and write trajectory, summary, figures", setupRun});

}  // namespace

int reportValidityWarnings(const std::vector<ValidityWarning>& warnings, bool strict, std::ostream& err,
                           const std::string& context) {
  for (const auto& w : warnings) {
    err << (strict ? "error (--strict): " : "warning: ") << context << w.code;
    const std::string when = timeText(w.time_s);
    if (!w.element.empty() || !when.empty())
      err << " (" << w.element << (!w.element.empty() && !when.empty() ? ", " : "") << when << ")";
    err << ": " << w.message << '\n';
  }
  return strict && !warnings.empty() ? kExitFailure : kExitSuccess;
}

/// The model the run used, as `rotordrop resolve` writes it (every default
/// and the run's --set overrides applied), so that the folder says what it
/// is the result of and `rotordrop plot` reads the positions the run had.
/// A model the format cannot express (built in code) is left out, said on err.
void writeResolvedModel(const std::filesystem::path& folder, const ModelDescription& model,
                        std::ostream& err) {
  std::string xml;
  try {
    xml = modelXml(model);
  } catch (const std::exception& error) {
    err << "rotordrop run: warning: " << kResolvedModelFile << " not written: " << error.what() << '\n';
    return;
  }
  writeFile(folder / kResolvedModelFile, [&](std::ostream& o) { o << xml; });
}

int executeRun(const ModelDescription& model, const RunSettings& settings, const RunSteps& steps,
               std::ostream& out, std::ostream& err) {
  // Before the simulation, which may take minutes, rather than after it.
  checkReplaceable(settings.out_dir);
  const std::string shown = settings.out_dir.string();
  const std::string run_id = newRunId();

  Trajectory trajectory;
  try {
    trajectory = steps.simulate();
  } catch (const SimulationFailed& failure) {
    StagingFolder staging(settings.out_dir);
    Trajectory partial = failure.partial();
    partial.statistics.run_id = run_id;
    writeFile(staging.path() / "trajectory.partial.csv",
              [&](std::ostream& o) { writeTrajectoryCsv(partial, o); });
    writeFile(staging.path() / "FAILED.txt", [&](std::ostream& o) {
      o << "rotordrop run failed" << (std::isnan(failure.time()) ? "" : " at " + timeText(failure.time()))
        << "\nmodel: " << settings.model_path << "\nrun id: " << run_id << "\n\n"
        << failure.what() << '\n' << failureHint(failure)
        << "\ntrajectory.partial.csv holds the " << partial.samples.size()
        << " samples up to the failure; there is no summary.json.\n";
    });
    writeResolvedModel(staging.path(), model, err);
    staging.install();
    err << "rotordrop run: error: " << failure.what() << '\n'
        << failureHint(failure) << "partial results: " << shown
        << "/{trajectory.partial.csv,FAILED.txt}\n";
    return kExitFailure;
  }
  trajectory.statistics.run_id = run_id;
  const DropMetrics metrics = steps.metrics(trajectory);

  StagingFolder staging(settings.out_dir);
  writeFile(staging.path() / "trajectory.csv", [&](std::ostream& o) { writeTrajectoryCsv(trajectory, o); });
  writeFile(staging.path() / "summary.json",
            [&](std::ostream& o) { writeRunSummaryJson(o, model, trajectory, metrics); });
  writeResolvedModel(staging.path(), model, err);
  std::string figure_error;
  if (settings.plot) {
    try {
      steps.draw_figures(staging.path().string());
    } catch (const std::exception& error) {
      // The private folder's name would mislead once the folder is moved.
      figure_error = replaceAll(error.what(), staging.path().string(), shown);
    }
  }
  staging.install();

  if (!settings.quiet) {
    printRunSummary(out, model, trajectory, metrics);
    out << "results: " << shown << "/{trajectory.csv,summary.json," << kResolvedModelFile << "}\n";
    if (settings.plot && figure_error.empty())
      out << "figures: " << shown << "/{drop_figure,touchdown_figure"
          << (model.simulation.beam_moments ? ",bending_moment_figure" : "") << "}.{png,svg,pdf}\n";
  }
  int code = reportValidityWarnings(metrics.warnings, settings.strict, err);
  if (!figure_error.empty()) {
    err << "rotordrop run: figures not drawn: " << figure_error << "\nthe numeric results are in " << shown
        << "; draw the figures later with 'rotordrop plot " << shown << "'\n";
    if (code == kExitSuccess) code = kExitFiguresFailed;
  }
  return code;
}

}  // namespace rotordrop::app
