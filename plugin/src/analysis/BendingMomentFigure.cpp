#include "rotordrop/analysis/BendingMomentFigure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/GnuplotSupport.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {
namespace {

constexpr const char* kBaseName = "bending_moment_figure";
constexpr const char* kQuantityA = "bending_moment_a";
constexpr const char* kQuantityB = "bending_moment_b";
constexpr double kMmPerM = 1e3;

std::string fileOf(const char* extension) { return std::string(kBaseName) + extension; }

// The channel's name without quotes or blanks, for the data file's last
// (string) column, which gnuplot splits at blanks.
std::string dataWord(const std::string& text) {
  std::string word = printableText(text);
  for (char& c : word)
    if (c == ' ' || c == '"') c = '_';
  return word;
}

void addSupports(const ModelDescription& model, const std::string& rotor, const std::string& kind,
                 const std::string& name, const std::string& station,
                 std::vector<RotorMomentLayout::Support>& supports) {
  const int s = model.stationIndex(station);
  if (s < 0 || static_cast<std::size_t>(s) >= model.stations.size()) return;  // a race
  const StationDescription& node = model.stations[static_cast<std::size_t>(s)];
  if (node.rotor == rotor) supports.push_back({name, kind, node.position_m});
}

// Whether trajectory.csv's header names a moment channel, read before the
// whole file so that a folder without them (every run with beam_moments off)
// costs one line, not a second read of a file of up to gigabytes. A file that
// cannot be opened says yes, so that readResultsFolder reports it.
bool headerNamesMomentChannels(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) return true;
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
  }
  return line.find(std::string(".") + kQuantityA + " [") != std::string::npos ||
         line.find(std::string(".") + kQuantityB + " [") != std::string::npos;
}

}  // namespace

RotorMomentLayout rotorMomentLayout(const ModelDescription& model) {
  RotorMomentLayout layout;
  for (std::size_t r = 0; r < model.rotors.size() && r < model.rotor_meshes.size(); ++r) {
    const RotorMesh& mesh = model.rotor_meshes[r];
    RotorMomentLayout::Rotor rotor;
    rotor.name = model.rotors[r].name;
    rotor.node_count = mesh.nodes.size();
    for (const auto& element : mesh.elements)
      rotor.elements.push_back({mesh.nodes.at(static_cast<std::size_t>(element.node_a)).position_m,
                                mesh.nodes.at(static_cast<std::size_t>(element.node_b)).position_m});
    for (const auto& b : model.magnetic_bearings) addSupports(model, rotor.name, "AMB", b.name, b.station, rotor.supports);
    for (const auto& b : model.controlled_magnetic_bearings)
      addSupports(model, rotor.name, "AMB", b.name, b.station, rotor.supports);
    for (const auto& b : model.fluid_film_bearings)
      addSupports(model, rotor.name, "bearing", b.name, b.station, rotor.supports);
    for (const auto& c : model.ring_contacts)
      addSupports(model, rotor.name, "contact", c.name, c.station, rotor.supports);
    layout.rotors.push_back(std::move(rotor));
  }
  return layout;
}

bool hasBendingMomentChannels(const Trajectory& trajectory) {
  return std::any_of(trajectory.channels.begin(), trajectory.channels.end(), [](const OutputChannel& c) {
    return c.quantity == kQuantityA || c.quantity == kQuantityB;
  });
}

std::vector<BendingMomentPoint> bendingMomentProfile(const RotorMomentLayout& layout,
                                                     const Trajectory& trajectory,
                                                     double drop_time_s) {
  // The levitated state: the last sample at or before the first failure.
  int levitated = -1;
  if (!std::isnan(drop_time_s))
    for (std::size_t k = 0; k < trajectory.samples.size() && trajectory.samples[k].time_s <= drop_time_s; ++k)
      levitated = static_cast<int>(k);
  std::vector<BendingMomentPoint> profile;
  for (const auto& rotor : layout.rotors)
    for (std::size_t e = 0; e < rotor.elements.size(); ++e) {
      const std::string owner = beamElementOwner(rotor.name, e, rotor.node_count);
      for (const bool end_a : {true, false}) {
        const std::string name = owner + "." + (end_a ? kQuantityA : kQuantityB);
        const int column = trajectory.channelIndex(name);
        if (column < 0) continue;
        BendingMomentPoint point;
        point.rotor = rotor.name;
        point.channel = name;
        point.position_m = end_a ? rotor.elements[e].position_a_m : rotor.elements[e].position_b_m;
        point.levitated_N_m = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
          const double magnitude = std::abs(trajectory.samples[k].channels.at(static_cast<std::size_t>(column)));
          if (magnitude > point.peak_N_m || k == 0) {
            point.peak_N_m = magnitude;
            point.peak_time_s = trajectory.samples[k].time_s;
          }
          if (static_cast<int>(k) == levitated) point.levitated_N_m = magnitude;
        }
        profile.push_back(point);
      }
    }
  return profile;
}

void writeBendingMomentData(std::ostream& out, const ResultsInfo& info,
                            const RotorMomentLayout& layout,
                            const std::vector<BendingMomentPoint>& profile) {
  out << "# rotordrop bending moment figure data: " << printableText(info.title) << '\n'
      << "# per rotor one data set (gnuplot 'index'), one row per beam element end:\n"
         "#   1 axial position [mm], 2 peak |M| over the run [N m], 3 time of the peak [s],\n"
         "#   4 |M| at the last sample at or before the first failure [N m] (NaN if nothing fails),\n"
         "#   5 the channel (owner.quantity in trajectory.csv)\n"
         "# then one data set of the supports: 1 axial position [mm], 2 kind, 3 name\n"
      << std::setprecision(9);
  for (const auto& rotor : layout.rotors) {
    out << "# rotor " << printableText(rotor.name) << '\n';
    for (const auto& point : profile) {
      if (point.rotor != rotor.name) continue;
      out << point.position_m * kMmPerM << ' ' << point.peak_N_m << ' ' << point.peak_time_s << ' ';
      if (std::isnan(point.levitated_N_m)) out << "NaN";
      else out << point.levitated_N_m;
      out << ' ' << dataWord(point.channel) << '\n';
    }
    out << "\n\n";
  }
  out << "# supports\n";
  bool any = false;
  for (const auto& rotor : layout.rotors)
    for (const auto& support : rotor.supports) {
      out << support.position_m * kMmPerM << ' ' << dataWord(support.kind) << ' ' << dataWord(support.name) << '\n';
      any = true;
    }
  // gnuplot refuses an empty data set by index; a row it draws nothing for.
  if (!any) out << "NaN none none\n";
}

namespace {

void writeScript(std::ostream& out, const ResultsInfo& info, const RotorMomentLayout& layout,
                 const std::vector<BendingMomentPoint>& profile) {
  const bool has_drop = !std::isnan(info.drop_time_s);
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min, m_max = 0;
  for (const auto& rotor : layout.rotors)
    for (const auto& element : rotor.elements) {
      z_min = std::min({z_min, element.position_a_m, element.position_b_m});
      z_max = std::max({z_max, element.position_a_m, element.position_b_m});
    }
  for (const auto& point : profile) {
    m_max = std::max(m_max, point.peak_N_m);
    if (!std::isnan(point.levitated_N_m)) m_max = std::max(m_max, point.levitated_N_m);
  }
  if (!(m_max > 0)) m_max = 1;
  const double margin_mm = 0.03 * (z_max - z_min) * kMmPerM;

  out << "# Drawn by 'rotordrop plot'. Restyle freely and rerun in this folder:\n"
         "#   gnuplot " << fileOf(".gp") << "                  (PNG, SVG and PDF)\n"
         "#   gnuplot -e \"formats='svg'\" " << fileOf(".gp") << "  (one format)\n"
         "# The beams' bending moment |M| against the axial position: the largest over\n"
         "# the run at each element end, and the levitated state before the first failure;\n"
         "# dashed lines mark the bearings and ring contacts.\n\n"
         "set encoding utf8\n"
         "data = " << gnuplotString(fileOf(".dat")) << '\n'
      << "if (!exists(\"formats\")) formats = \"" << kFigureFormats << "\"\n";
  std::vector<std::string> title_lines{info.title};
  if (!info.parameters.empty()) title_lines.push_back(info.parameters);
  title_lines.push_back(info.engine + " engine, " + info.integrator);
  out << "title_text = " << gnuplotLines(title_lines) << "\n\n";
  out << "do for [format in formats] {\n" << gnuplotTerminals(kBaseName, 1200, 650, 11)
      << "  reset\n  set encoding utf8\n  set grid\n"
         "  set title title_text font \",12\"\n"
         "  set xlabel \"axial position along the rotor z [mm]\"\n"
         "  set ylabel \"bending moment |M| [N m]\"\n"
         "  set key below box Left reverse width 2\n  set bmargin 6\n"
      << "  set xrange [" << z_min * kMmPerM - margin_mm << ":" << z_max * kMmPerM + margin_mm << "]\n"
      << "  set yrange [0:" << 1.18 * m_max << "]\n";
  // The supports: a dashed line each, named at the top (the AMBs in blue,
  // fluid-film bearings in green, ring contacts in red).
  int tag = 1;
  for (const auto& rotor : layout.rotors)
    for (const auto& support : rotor.supports) {
      const char* colour = support.kind == "AMB" ? "#1f5fa8" : support.kind == "contact" ? "#c03030" : "#208020";
      const double z_mm = support.position_m * kMmPerM;
      out << "  set arrow " << tag << " from " << z_mm << ", graph 0 to " << z_mm
          << ", graph 1 nohead dt 2 lw 1.5 lc rgb \"" << colour << "\"\n"
          << "  set label " << tag << ' ' << gnuplotString(support.name) << " at " << z_mm
          << ", graph 0.98 right rotate by 90 offset -1,0 font \",9\" tc rgb \"" << colour << "\"\n";
      ++tag;
    }
  // Where the drop stresses the shaft most, spelled out.
  const BendingMomentPoint* largest = nullptr;
  for (const auto& point : profile)
    if (!largest || point.peak_N_m > largest->peak_N_m) largest = &point;
  if (largest) {
    std::ostringstream text;
    text << std::setprecision(4) << "largest |M| " << largest->peak_N_m << " N m at z = "
         << largest->position_m * kMmPerM << " mm, t = " << largest->peak_time_s * 1e3 << " ms";
    out << "  set label " << tag << ' ' << gnuplotString(text.str()) << " at "
        << largest->position_m * kMmPerM << ", " << largest->peak_N_m
        << " center offset 0,1.2 font \",10\" front\n";
  }
  out << "  plot ";
  for (std::size_t r = 0; r < layout.rotors.size(); ++r) {
    const std::string rotor = layout.rotors.size() > 1 ? layout.rotors[r].name + ": " : "";
    out << (r ? ", \\\n       " : "") << "data index " << r
        << " using 1:2 with linespoints pt 7 ps 0.6 lw 2 lc rgb \"#c03030\" title "
        << gnuplotString(rotor + "peak |M| over the run (envelope)");
    if (has_drop) {
      std::ostringstream drop;
      drop << std::setprecision(6) << info.drop_time_s;
      out << ", \\\n       data index " << r
          << " using 1:4 with linespoints pt 5 ps 0.5 lw 1.5 lc rgb \"#1f5fa8\" title "
          << gnuplotString(rotor + "|M| levitated, before the failure at t = " + drop.str() + " s");
    }
  }
  out << "\n  set output\n}\n";
}

}  // namespace

BendingMomentFigureFiles drawBendingMomentFigure(const std::string& results_dir,
                                                 const std::function<RotorMomentLayout()>& layout_of) {
  BendingMomentFigureFiles files;
  if (!headerNamesMomentChannels(trajectoryPath(results_dir))) return files;
  ResultsFolderContents folder = readResultsFolder(results_dir);
  if (!hasBendingMomentChannels(folder.trajectory)) return files;
  const RotorMomentLayout layout = layout_of();
  const auto profile = bendingMomentProfile(layout, folder.trajectory, folder.info.drop_time_s);
  if (profile.empty())
    throw FigureError("bending moment figure: none of " + trajectoryPath(results_dir) +
                      "'s bending moment channels belongs to a beam element of the model (a model "
                      "other than the run's?)");
  files.script = joinPath(results_dir, fileOf(".gp"));
  files.data = joinPath(results_dir, fileOf(".dat"));
  files.log = joinPath(results_dir, fileOf(".log"));
  for (const char* extension : {".png", ".svg", ".pdf"}) files.figures.push_back(joinPath(results_dir, fileOf(extension)));
  // Removed first, so that a symbolic link planted under one of these names
  // in a folder someone sent is replaced, not written through.
  for (const auto& path : {files.script, files.data, files.log}) std::remove(path.c_str());
  for (const auto& path : files.figures) std::remove(path.c_str());
  std::ofstream data(files.data), script(files.script);
  writeBendingMomentData(data, folder.info, layout, profile);
  writeScript(script, folder.info, layout, profile);
  data.close();
  script.close();
  if (data.fail() || script.fail())
    throw FigureError("cannot write " + files.data + " and " + files.script +
                      " (folder not writable, or the disk is full?)");
  runGnuplot(results_dir, fileOf(".gp"), fileOf(".log"), files.figures);
  return files;
}

std::string summaryModelFile(const std::string& summary_json_path) {
  try {
    requireRegularFile(summary_json_path, kMaxSummaryJsonBytes);
    std::ifstream in(summary_json_path);
    const nlohmann::json json = nlohmann::json::parse(in);
    const auto found = json.find("source_file");
    return found != json.end() && found->is_string() ? found->get<std::string>() : "";
  } catch (const std::exception& error) {
    throw FigureError(summary_json_path + ": " + error.what());
  }
}

}  // namespace rotordrop
