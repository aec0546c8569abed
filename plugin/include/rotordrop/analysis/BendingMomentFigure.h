#pragma once
// Where along the shaft a drop stresses it most: the beams' bending-moment
// channels (simulation beam_moments="on", "<rotor>_e<k>.bending_moment_a/_b",
// looked up by name) against the axial position of each element end (end a
// at mesh node k, end b at node k + 1), as two curves: the largest |M| over
// the whole run (the peak envelope) and |M| at the last sample at or before
// the first failure (the levitated state). The bearings' and ring contacts'
// axial positions are marked. Units: mm along the rotor, N m.
//
// Files written into the results folder, only when the trajectory has
// moment channels (without them nothing is written and nothing removed):
//   bending_moment_figure.gp    the script (`gnuplot bending_moment_figure.gp`)
//   bending_moment_figure.dat   one row per element end, columns in its header
//   bending_moment_figure.png, .svg, .pdf
//   bending_moment_figure.log   what gnuplot printed

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// What the figure needs from the model: per flexible rotor its beam
/// elements' end positions (from its mesh) and where its supports sit.
struct RotorMomentLayout {
  struct Support {
    std::string name;
    std::string kind;  // "AMB", "bearing" (fluid film), "contact" (a ring contact)
    double position_m = 0;
  };
  struct Element {
    double position_a_m = 0, position_b_m = 0;  // nodes node_a and node_b
  };
  struct Rotor {
    std::string name;
    std::size_t node_count = 0;
    std::vector<Element> elements;  // in mesh order
    std::vector<Support> supports;  // in model order
  };
  std::vector<Rotor> rotors;
};

/// The layout of every flexible rotor of the model (empty for a lumped one).
RotorMomentLayout rotorMomentLayout(const ModelDescription& model);

/// One element end of the figure.
struct BendingMomentPoint {
  std::string rotor;
  std::string channel;  // "rotor_e03.bending_moment_a"
  double position_m = 0;
  double peak_N_m = 0;       // the largest |value| over the run
  double peak_time_s = 0;    // when it is first reached
  double levitated_N_m = 0;  // |value| at or before the drop; NaN without a drop
};

/// Every element end whose channel the trajectory has, in mesh order (end a,
/// then end b of each element). Empty when it has none (beam_moments off,
/// a lumped rotor, a file of an older run).
std::vector<BendingMomentPoint> bendingMomentProfile(const RotorMomentLayout& layout,
                                                     const Trajectory& trajectory,
                                                     double drop_time_s);

/// The data file (see its header): per rotor a gnuplot data set of the
/// profile's rows, then one with the supports.
void writeBendingMomentData(std::ostream& out, const ResultsInfo& info,
                            const RotorMomentLayout& layout,
                            const std::vector<BendingMomentPoint>& profile);

/// What drawBendingMomentFigure wrote; all empty when there was nothing to draw.
struct BendingMomentFigureFiles {
  std::string script, data, log;
  std::vector<std::string> figures;  // .png, .svg, .pdf
};

/// Reads the results folder (readResultsFolder), and when its trajectory has
/// moment channels asks `layout` for the model's layout (only then: a folder
/// without them needs no model), writes data and script, runs gnuplot and
/// checks the figures (runGnuplot). Throws FigureError as drawDropFigures
/// does, and if the layout has none of the trajectory's moment channels (a
/// model other than the run's).
BendingMomentFigureFiles drawBendingMomentFigure(const std::string& results_dir,
                                                 const std::function<RotorMomentLayout()>& layout);

/// Whether the trajectory has any "<owner>.bending_moment_a" or "_b" channel.
bool hasBendingMomentChannels(const Trajectory& trajectory);

/// summary.json's source_file (the model file the run read, as it was given
/// on its command line), "" if the summary has none. Throws FigureError if
/// the file cannot be read as JSON.
std::string summaryModelFile(const std::string& summary_json_path);

}  // namespace rotordrop
