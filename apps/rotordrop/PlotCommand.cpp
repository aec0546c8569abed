// "rotordrop plot RESULTS_DIR": draws the paper's figure layout and the
// touchdown figure with gnuplot from a results folder written by
// "rotordrop run MODEL --out DIR".
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "Command.h"
#include "ResultsFolder.h"
#include "rotordrop/analysis/BendingMomentFigure.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/TouchdownFigure.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop::app {
namespace fs = std::filesystem;
namespace {

std::string description() {
  std::string text =
      "\n"
      "Draws the drop from the results folder that 'rotordrop run MODEL --out\n"
      "RESULTS_DIR' wrote (summary.json and trajectory.csv), in two figures (three\n"
      "with bending moment channels).\n"
      "\n"
      "drop_figure: the paper's layout, one row per rotor station:\n"
      "  orbit before the drop | orbit after the drop with the clearance circle |\n"
      "  x and y against time  | normal contact force against time\n"
      "and a last row with race spin and rotor spin against time and each race\n"
      "support's load |F| [N] from its output channels (a flexible rotor: one\n"
      "row per node inside a ring).\n"
      "\n"
      "touchdown_figure: one row per ring contact, with these panels:\n";
  for (const auto& panel : touchdownPanels())
    text += "  " + panel.name + std::string(16 - panel.name.size(), ' ') + panel.description + "\n";
  text +=
      "The whirl spectrum is the FFT of x + i y of the relative orbit over sliding\n"
      "Hann windows: positive frequencies are whirl in the spin direction\n"
      "(forward), negative against it (backward); the dashed lines are +-1x the\n"
      "shaft spin, the circles the whirl classifier's frequency (net turns over\n"
      "time, docs/metrics.md) where it calls the window a whirl. The first-impact\n"
      "zoom shows the output samples (a finer simulation.output_interval\n"
      "resolves the impact better).\n"
      "\n"
      "bending_moment_figure (only for a run with simulation beam_moments=\"on\"):\n"
      "  the beams' bending moment |M| [N m] against the axial position [mm]:\n"
      "  the largest over the run at each element end and the levitated state\n"
      "  before the first failure, the bearings and ring contacts marked. The\n"
      "  positions come from the folder's resolved_model.xml (the model as run,\n"
      "  --set overrides applied); a folder without it (an older run) takes\n"
      "  them from the model file summary.json names, without its overrides.\n"
      "\n"
      "Orbits are drawn with gravity pointing down the page; units um, s, kN,\n"
      "rpm, Hz, m/s. The titles name the case, its key parameters and the engine.\n"
      "\n"
      "Writes into RESULTS_DIR:\n"
      "  drop_figure.{png,svg,pdf}, touchdown_figure.{png,svg,pdf}   the figures\n"
      "  drop_figure.gp, drop_figure.dat, touchdown_figure.gp,\n"
      "  touchdown_figure.dat, touchdown_spectrum.dat   gnuplot scripts and their\n"
      "                   data: restyle a script and rerun 'gnuplot SCRIPT' there\n"
      "  PANEL_CONTACT.{png,svg,pdf}, touchdown_panels.gp   with --panel\n"
      "  bending_moment_figure.{png,svg,pdf,gp,dat}   with bending moment channels\n"
      "  gnuplot.log, touchdown_figure.log, touchdown_panels.log,\n"
      "  bending_moment_figure.log   what gnuplot printed\n"
      "\n"
      "Needs gnuplot (with the pngcairo, svg and pdfcairo terminals; Debian's\n"
      "gnuplot-nox has them) on PATH. Exit status 1 if the folder is incomplete\n"
      "(e.g. a failed run's folder, which has no summary.json) or gnuplot is\n"
      "missing or fails.\n";
  return text;
}

std::function<int()> setupPlot(CLI::App& app) {
  auto results_dir = std::make_shared<std::string>();
  auto panels = std::make_shared<std::vector<std::string>>();
  app.description(description());
  app.footer(kExitCodeHelp);
  // Not ->required(): "missing RESULTS_DIR" is the message users and tests know.
  app.add_option("RESULTS_DIR", *results_dir, "a folder written by 'rotordrop run'")->type_name("");
  std::vector<std::string> names;
  for (const auto& panel : touchdownPanels()) names.push_back(panel.name);
  app.add_option("--panel", *panels,
                 "also write this touchdown figure panel, one file per contact\n"
                 "(PANEL_CONTACT.png/.svg/.pdf); repeat for more panels")
      ->check(CLI::IsMember(names))
      ->type_name("NAME")
      ->allow_extra_args(false);
  return [results_dir, panels]() -> int {
    if (results_dir->empty()) throw UsageError("missing RESULTS_DIR");
    try {
      FigureOptions options;
      options.panels = *panels;
      const FigureFiles files = drawDropFigures(*results_dir, std::cerr, options);
      std::cout << "wrote " << files.png << ", " << files.svg << " and " << files.pdf
                << " (script " << files.script << ")\n";
      for (const auto& figure : files.other_figures) std::cout << "wrote " << figure << '\n';
      // The model is read only for a folder with moment channels, which
      // need its mesh for the positions.
      const BendingMomentFigureFiles moments = drawBendingMomentFigure(*results_dir, [&] {
        // The model as run (--set overrides applied); a folder of an older
        // run has only the model file summary.json names.
        const fs::path resolved = fs::path(*results_dir) / kResolvedModelFile;
        const std::string model_file = fs::exists(resolved)
                                           ? resolved.string()
                                           : summaryModelFile(summaryPath(*results_dir));
        try {
          if (model_file.empty()) throw std::runtime_error("summary.json names no model file");
          return rotorMomentLayout(readModelFile(model_file));
        } catch (const std::exception& error) {
          throw FigureError("bending moment figure: the axial positions come from the run's model (" +
                            printableText(model_file) + "), which cannot be read: " + error.what());
        }
      });
      for (const auto& figure : moments.figures) std::cout << "wrote " << figure << '\n';
      return kExitSuccess;
    } catch (const FigureError& error) {
      std::cerr << "rotordrop plot: " << error.what() << '\n';
      return kExitFailure;
    }
  };
}

const CommandRegistration registration{
    {"plot", "draw the drop and touchdown figures (PNG, SVG, PDF) from a results folder",
     setupPlot}};

}  // namespace
}  // namespace rotordrop::app
