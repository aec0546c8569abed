#pragma once
// The paper's figure layout drawn with gnuplot from a results folder: a row
// per station (orbit before the drop; orbit after the drop with the clearance
// circle; x and y against time; normal contact force against time) and a row
// with race spin, each race support's load |F| (its force_x, force_y channels,
// looked up by name) and rotor spin against time. Units: um, s, kN, rpm. Of a
// flexible rotor's nodes (more than six stations) only those inside a ring
// get a row.
//
// Files written into the results folder (kept so a user can restyle):
//   drop_figure.gp   the gnuplot script (run `gnuplot drop_figure.gp` there)
//   drop_figure.dat  its data, columns named in the header comment
//   drop_figure.png, drop_figure.svg, drop_figure.pdf   the figures
//   gnuplot.log      what gnuplot printed
// and the touchdown figure beside it (TouchdownFigure.h; its gnuplot output
// in touchdown_figure.log, and touchdown_panels.log with --panel).

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotordrop/analysis/GnuplotSupport.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// Paths of what drawDropFigures wrote, and what it noted on the way.
struct FigureFiles {
  std::string script, data, png, svg, log;
  std::string pdf;
  /// The touchdown figure's script and data files and every other figure
  /// written (touchdown_figure.*, and the panels asked for).
  std::vector<std::string> touchdown_files, other_figures;
  /// E.g. that summary.json or trajectory.csv has no run id, so that the two
  /// could not be checked to come from the same run.
  std::vector<std::string> notes;
};

/// What to draw besides the whole figures.
struct FigureOptions {
  /// Names of touchdown figure panels (touchdownPanels()) to write one per
  /// file as well, for each contact.
  std::vector<std::string> panels;
};

/// Where the results folder's files are, by the layout `rotordrop run --out`
/// writes: DIR/summary.json and DIR/trajectory.csv.
std::string summaryPath(const std::string& results_dir);
std::string trajectoryPath(const std::string& results_dir);

/// What every picture of a run reads from its results folder.
struct ResultsFolderContents {
  ResultsInfo info;
  Trajectory trajectory;
  /// E.g. that a file has no run id, so that the pair cannot be checked.
  std::vector<std::string> notes;
};
/// Reads DIR/summary.json and DIR/trajectory.csv. Throws FigureError if the
/// folder or a file is missing, if a reader refuses its file, if the
/// trajectory has no samples, or if the two carry different run ids.
ResultsFolderContents readResultsFolder(const std::string& results_dir);

/// Reads the folder, writes scripts and data of the drop figure and the
/// touchdown figure (and the panels of options), runs gnuplot, and checks
/// that every PNG, SVG and PDF is a whole file. Throws FigureError if the folder lacks a
/// file, if summary.json or trajectory.csv cannot be read (see
/// readResultsInfo, readTrajectoryCsvFile) or carry different run ids, if
/// gnuplot is not on PATH (the script and data are written first, so they can
/// be run later), if gnuplot fails, or if a figure is missing, empty or cut
/// off (a full disk). Notes (FigureFiles::notes) go to `notes` as
/// "note: ..." lines; the one-argument form writes them to std::cerr.
FigureFiles drawDropFigures(const std::string& results_dir, std::ostream& notes);
FigureFiles drawDropFigures(const std::string& results_dir);
FigureFiles drawDropFigures(const std::string& results_dir, std::ostream& notes,
                            const FigureOptions& options);

/// The data file: one row per sample, in plot units (see its header).
void writeFigureData(std::ostream& out, const ResultsInfo& info, const Trajectory& trajectory);
/// The script that draws drop_figure.png, .svg and .pdf from data_file_name (the
/// trajectory sizes the orbit panels).
void writeFigureScript(std::ostream& out, const ResultsInfo& info, const Trajectory& trajectory,
                       const std::string& data_file_name);

}  // namespace rotordrop
