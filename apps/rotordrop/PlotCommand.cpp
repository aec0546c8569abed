// "rotordrop plot RESULTS_DIR": draws the paper's figure layout with gnuplot
// from a results folder written by "rotordrop run MODEL --out DIR".
#include <iostream>

#include "Command.h"
#include "rotordrop/analysis/GnuplotFigures.h"

namespace rotordrop::app {
namespace {

const char* const kHelp =
    "usage: rotordrop plot RESULTS_DIR\n"
    "\n"
    "Draws the drop the way the paper shows it, from the results folder that\n"
    "'rotordrop run MODEL --out RESULTS_DIR' wrote (summary.json and\n"
    "trajectory.csv). One row per rotor station:\n"
    "  orbit before the drop | orbit after the drop with the clearance circle |\n"
    "  x and y against time  | normal contact force against time\n"
    "and a last row with race spin and rotor spin against time. Orbits are drawn\n"
    "with gravity pointing down the page; units um, s, kN, rpm. The title names\n"
    "the case, its key parameters and the engine.\n"
    "\n"
    "Writes into RESULTS_DIR:\n"
    "  drop_figure.png, drop_figure.svg   the figures\n"
    "  drop_figure.gp, drop_figure.dat    gnuplot script and its data: restyle\n"
    "                                     the script and rerun 'gnuplot drop_figure.gp'\n"
    "  gnuplot.log                        what gnuplot printed\n"
    "\n"
    "Needs gnuplot (with the pngcairo and svg terminals) on PATH. Exit status 0 on\n"
    "success, 1 if the folder is incomplete or gnuplot is missing or fails, 2 on\n"
    "bad usage.\n";

int runPlot(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  for (const auto& arg : args) {
    if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option '" + arg + "'");
    positional.push_back(arg);
  }
  if (positional.empty()) throw UsageError("missing RESULTS_DIR");
  if (positional.size() > 1)
    throw UsageError("expected one RESULTS_DIR, got " + std::to_string(positional.size()) +
                     " arguments");
  try {
    const FigureFiles files = drawDropFigures(positional[0]);
    std::cout << "wrote " << files.png << " and " << files.svg << " (script " << files.script
              << ")\n";
    return 0;
  } catch (const FigureError& error) {
    std::cerr << "rotordrop plot: " << error.what() << '\n';
    return 1;
  }
}

const CommandRegistration registration{
    {"plot", "draw the paper's figures (PNG, SVG) from a results folder", kHelp, runPlot}};

}  // namespace
}  // namespace rotordrop::app
