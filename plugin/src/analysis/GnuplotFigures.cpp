#include "rotordrop/analysis/GnuplotFigures.h"

#include "rotordrop/analysis/GnuplotSupport.h"
#include "rotordrop/analysis/TouchdownFigure.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>
#include <vector>

namespace rotordrop {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRpmPerRadPerS = 60.0 / (2 * kPi);
constexpr const char* kScriptName = "drop_figure.gp";
constexpr const char* kDataName = "drop_figure.dat";
constexpr const char* kLogName = "gnuplot.log";

// 1-based gnuplot column numbers of the data file; writeFigureData and
// writeFigureScript both use this so they cannot disagree.
struct Columns {
  std::size_t stations, races, contacts;
  // After the contacts: the load |F| of each race support whose channels the
  // trajectory has (supportLoads).
  int time() const { return 1; }
  int stationX(std::size_t s) const { return static_cast<int>(2 + 3 * s); }
  int stationY(std::size_t s) const { return stationX(s) + 1; }
  int stationSpin(std::size_t s) const { return stationX(s) + 2; }
  int raceX(std::size_t r) const { return static_cast<int>(2 + 3 * stations + 3 * r); }
  int raceY(std::size_t r) const { return raceX(r) + 1; }
  int raceSpin(std::size_t r) const { return raceX(r) + 2; }
  int contactForce(std::size_t c) const {
    return static_cast<int>(2 + 3 * stations + 3 * races + 2 * c);
  }
  int contactPenetration(std::size_t c) const { return contactForce(c) + 1; }
  int supportLoad(std::size_t k) const { return contactForce(contacts) + static_cast<int>(k); }
};

// A load on the touchdown bearings the trajectory reports: a race support's
// or ball bearing's force, found by the channel names "<support>.force_x"
// and "<support>.force_y" (drawn as |F|), and a race support's housing stop,
// "<support>.stop_force" (drawn as its magnitude). An engine or file without
// them has none to draw.
struct SupportLoad {
  std::string name;
  std::size_t first;
  int second = -1;  // the y component of a vector load; -1 for a scalar one
  double magnitude(const std::vector<double>& channels) const {
    return second < 0 ? std::abs(channels.at(first))
                      : std::hypot(channels.at(first), channels.at(static_cast<std::size_t>(second)));
  }
};
std::vector<SupportLoad> supportLoads(const ResultsInfo& info, const Trajectory& trajectory) {
  std::vector<SupportLoad> loads;
  for (const auto& name : info.race_support_names) {
    const int x = trajectory.channelIndex(name + ".force_x");
    const int y = trajectory.channelIndex(name + ".force_y");
    if (x >= 0 && y >= 0) loads.push_back({name, static_cast<std::size_t>(x), y});
  }
  for (const auto& name : info.race_support_names) {
    const int stop = trajectory.channelIndex(name + ".stop_force");
    if (stop >= 0) loads.push_back({name + " stop", static_cast<std::size_t>(stop)});
  }
  return loads;
}

Columns columnsOf(const ResultsInfo& info) {
  return {info.station_names.size(), info.race_names.size(), info.contacts.size()};
}

// A station's name for a comment of the script. Comments are outside any
// string, and gnuplot versions differ in what they substitute there, so only
// a plain name is written as it is.
std::string commentName(const std::string& name, std::size_t index) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ' ';
  });
  return plain ? name : "station " + std::to_string(index + 1);
}

OrbitAxes orbitAxes(const ResultsInfo& info) {
  return rotordrop::orbitAxes(info.gravity_x_m_s2, info.gravity_y_m_s2);
}

// The contact whose clearance circle a station's orbit is drawn with: the
// smallest clearance at that station (as in the metrics).
const ResultsInfo::Contact* stationContact(const ResultsInfo& info, const std::string& station) {
  const ResultsInfo::Contact* chosen = nullptr;
  for (const auto& c : info.contacts)
    if (c.station == station && (!chosen || c.radial_clearance_m < chosen->radial_clearance_m))
      chosen = &c;
  return chosen;
}

// What the script needs to size the orbit panels of one station, in um.
struct OrbitExtents {
  double after_drop_radius = 0;  // largest |r| after the drop
  // Bounding box of the orbit before the drop (whole run without a drop).
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

OrbitExtents orbitExtents(const Trajectory& trajectory, std::size_t station, double t_drop) {
  OrbitExtents extents;
  bool first = true;
  for (const auto& sample : trajectory.samples) {
    const double x = sample.stations[station].x_m * 1e6, y = sample.stations[station].y_m * 1e6;
    if (std::isnan(t_drop) || sample.time_s >= t_drop)
      extents.after_drop_radius = std::max(extents.after_drop_radius, std::hypot(x, y));
    if (std::isnan(t_drop) || sample.time_s < t_drop) {
      extents.x_min = first ? x : std::min(extents.x_min, x);
      extents.x_max = first ? x : std::max(extents.x_max, x);
      extents.y_min = first ? y : std::min(extents.y_min, y);
      extents.y_max = first ? y : std::max(extents.y_max, y);
      first = false;
    }
  }
  return extents;
}

}  // namespace

std::string summaryPath(const std::string& results_dir) {
  return joinPath(results_dir, "summary.json");
}

std::string trajectoryPath(const std::string& results_dir) {
  return joinPath(results_dir, "trajectory.csv");
}

void writeFigureData(std::ostream& out, const ResultsInfo& info, const Trajectory& trajectory) {
  const Columns columns = columnsOf(info);
  out << "# rotordrop figure data: " << printableText(info.title) << "\n# columns:";
  out << " 1 t [s]";
  for (std::size_t s = 0; s < info.station_names.size(); ++s) {
    const auto name = printableText(info.station_names[s]);
    out << ", " << columns.stationX(s) << ' ' << name << ".x [um], " << columns.stationY(s) << ' '
        << name << ".y [um], " << columns.stationSpin(s) << ' ' << name << ".spin [rpm]";
  }
  for (std::size_t r = 0; r < info.race_names.size(); ++r) {
    const auto name = printableText(info.race_names[r]);
    out << ", " << columns.raceX(r) << ' ' << name << ".x [um], " << columns.raceY(r) << ' '
        << name << ".y [um], " << columns.raceSpin(r) << ' ' << name << ".spin [rpm]";
  }
  for (std::size_t c = 0; c < info.contacts.size(); ++c) {
    const auto name = printableText(info.contacts[c].name);
    out << ", " << columns.contactForce(c) << ' ' << name << ".normal_force [kN], "
        << columns.contactPenetration(c) << ' ' << name << ".penetration [um]";
  }
  const auto loads = supportLoads(info, trajectory);
  for (std::size_t k = 0; k < loads.size(); ++k)
    out << ", " << columns.supportLoad(k) << ' ' << printableText(loads[k].name) << ".load [kN]";
  out << '\n' << std::setprecision(9);
  for (const auto& sample : trajectory.samples) {
    out << sample.time_s;
    for (const auto* bodies : {&sample.stations, &sample.races})
      for (const auto& body : *bodies)
        out << ' ' << body.x_m * 1e6 << ' ' << body.y_m * 1e6 << ' '
            << body.spin_rad_s * kRpmPerRadPerS;
    for (const auto& contact : sample.contacts)
      out << ' ' << contact.normal_force_N * 1e-3 << ' ' << contact.penetration_m * 1e6;
    for (const auto& load : loads)
      out << ' ' << load.magnitude(sample.channels) * 1e-3;
    out << '\n';
  }
}

namespace {

// The stations drawn, one row each: all of a lumped rotor's; of a flexible
// rotor's many nodes only those inside a ring (the drop happens there), unless
// none is.
std::vector<std::size_t> shownStations(const ResultsInfo& info) {
  constexpr std::size_t kMostRowsOfAllStations = 6;
  std::vector<std::size_t> shown, with_contact;
  for (std::size_t s = 0; s < info.station_names.size(); ++s) {
    shown.push_back(s);
    if (stationContact(info, info.station_names[s])) with_contact.push_back(s);
  }
  if (shown.size() > kMostRowsOfAllStations && !with_contact.empty()) return with_contact;
  return shown;
}

// The script proper; extents (one per station) size the orbit panels so that
// the clearance circle and the whole orbit fit.
void writeScript(std::ostream& out, const ResultsInfo& info, const std::string& data_file_name,
                 const std::vector<OrbitExtents>& extents, const std::vector<SupportLoad>& loads) {
  const Columns columns = columnsOf(info);
  const OrbitAxes axes = orbitAxes(info);
  const bool has_drop = !std::isnan(info.drop_time_s);
  const std::vector<std::size_t> shown = shownStations(info);
  const std::size_t station_rows = shown.size();
  const int rows = static_cast<int>(station_rows) + 1;
  const int width_px = 1800, height_px = 380 * rows + 120;

  out << "# Drawn by 'rotordrop plot'. Restyle freely and rerun in this folder:\n"
         "#   gnuplot " << kScriptName << "                  (PNG, SVG and PDF)\n"
         "#   gnuplot -e \"formats='svg'\" " << kScriptName << "  (one format)\n"
         "# Layout as in the paper: one row per station - orbit before the drop, orbit\n"
         "# after the drop with the clearance circle, x and y against time, normal\n"
         "# contact force against time - and a last row with race spin, race support\n"
         "# load and rotor spin.\n"
         "# Orbits are drawn with gravity pointing down the page.\n\n";
  out << "set encoding utf8\n";
  out << "data = " << gnuplotString(data_file_name) << '\n';
  out << "t_drop = " << (has_drop ? info.drop_time_s : 0.0) << "  # s, first failure\n";
  out << "t_end = " << info.end_time_s << "  # s\n";
  out << "if (!exists(\"formats\")) formats = \"" << kFigureFormats << "\"\n";
  std::vector<std::string> title_lines{info.title};
  if (!info.parameters.empty()) title_lines.push_back(info.parameters);
  title_lines.push_back(info.engine + " engine, " + info.integrator);
  out << "title_text = " << gnuplotLines(title_lines) << "\n\n";

  const char* horizontal_name = axes.vertical_is_x ? "y" : "x";
  const char* vertical_name = axes.vertical_is_x ? "x" : "y";
  const std::string vertical_label = std::string(vertical_name) + " [µm]" +
                                     (axes.reverse_vertical ? " (down)" : "");
  auto horizontal_column = [&](std::size_t s) {
    return axes.vertical_is_x ? columns.stationY(s) : columns.stationX(s);
  };
  auto vertical_column = [&](std::size_t s) {
    return axes.vertical_is_x ? columns.stationX(s) : columns.stationY(s);
  };
  auto race_horizontal = [&](std::size_t r) {
    return axes.vertical_is_x ? columns.raceY(r) : columns.raceX(r);
  };
  auto race_vertical = [&](std::size_t r) {
    return axes.vertical_is_x ? columns.raceX(r) : columns.raceY(r);
  };

  // Explicit placement rather than "layout": the last row has race spin and
  // support load one column wide each and rotor spin two columns wide. Fractions of the canvas, top margin for the title.
  const double top_margin = 0.055;
  const double row_height = (1.0 - top_margin) / rows;
  auto place = [&](int column, int row, int span) {
    std::ostringstream placement;
    placement << "  set origin " << 0.25 * column << "," << 1.0 - top_margin - (row + 1) * row_height
              << "\n";
    return std::make_pair(placement.str(), std::to_string(0.25 * span) + "," + std::to_string(row_height));
  };

  out << "do for [format in formats] {\n";
  out << gnuplotTerminals("drop_figure", width_px, height_px, 10);
  out << "  set multiplot title title_text font \",12\"\n";
  out << "  set grid\n  set key top right font \",8\" samplen 2\n";

  for (std::size_t row_index = 0; row_index < station_rows; ++row_index) {
    const std::size_t s = shown[row_index];
    const int row = static_cast<int>(row_index);
    const std::string& name = info.station_names[s];
    const auto* contact = stationContact(info, name);
    const int h = horizontal_column(s), v = vertical_column(s);
    int race = -1;
    if (contact && !contact->race.empty())
      for (std::size_t r = 0; r < info.race_names.size(); ++r)
        if (info.race_names[r] == contact->race) race = static_cast<int>(r);
    out << "\n  # ---- " << commentName(name, s) << " ----\n";

    // 1. Orbit before the drop (or the whole run if nothing fails): equal
    // scales on a square box centred on the orbit, so its shape is true even
    // when the sag is much larger than the unbalance orbit.
    auto [origin, size] = place(0, row, 1);
    const auto& e = extents[s];
    const double h_mid = axes.vertical_is_x ? 0.5 * (e.y_min + e.y_max) : 0.5 * (e.x_min + e.x_max);
    const double v_mid = axes.vertical_is_x ? 0.5 * (e.x_min + e.x_max) : 0.5 * (e.y_min + e.y_max);
    double half_span = 0.55 * std::max(e.x_max - e.x_min, e.y_max - e.y_min);
    if (!(half_span > 1e-6)) half_span = 1.0;  // a body at rest: show +-1 um
    out << origin << "  set size ratio -1 " << size << '\n'
        << "  set xlabel \"" << horizontal_name << " [µm]\"\n"
        << "  set ylabel " << gnuplotString(vertical_label) << '\n'
        << "  set xrange [" << h_mid - half_span << ":" << h_mid + half_span << "]\n";
    if (axes.reverse_vertical)
      out << "  set yrange [" << v_mid + half_span << ":" << v_mid - half_span << "]\n";
    else
      out << "  set yrange [" << v_mid - half_span << ":" << v_mid + half_span << "]\n";
    if (has_drop) {
      out << "  set title " << gnuplotString(name + " orbit before the drop") << " . sprintf(\" (0 - %g s)\", t_drop)\n";
      out << "  plot data using (($1 < t_drop) ? $" << h << " : NaN):" << v
          << " with lines lc rgb \"#1f5fa8\" notitle\n";
    } else {
      out << "  set title " << gnuplotString(name + " orbit (whole run)") << '\n';
      out << "  plot data using " << h << ':' << v << " with lines lc rgb \"#1f5fa8\" notitle\n";
    }

    // 2. Orbit after the drop, with the clearance circle centred on the
    // housing (crossing it means the race or ring is deflected).
    std::tie(origin, size) = place(1, row, 1);
    const double c_um = contact ? contact->radial_clearance_m * 1e6 : 0.0;
    const double extent = std::max(1.15 * c_um, 1.05 * extents[s].after_drop_radius);
    std::string title = name + (has_drop ? " orbit after the drop" : " orbit");
    if (contact)
      title += ", clearance " + std::to_string(static_cast<long>(std::lround(c_um))) + " µm";
    out << origin << "  set size ratio -1 " << size << "\n  set title " << gnuplotString(title) << '\n';
    if (extent > 0) {
      const double step = niceStep(extent);
      out << "  set xtics " << step << "\n  set ytics " << step << '\n';
      out << "  set xrange [" << -extent << ":" << extent << "]\n";
      if (axes.reverse_vertical) out << "  set yrange [" << extent << ":" << -extent << "]\n";
      else out << "  set yrange [" << -extent << ":" << extent << "]\n";
    }
    out << "  plot ";
    if (contact)
      out << "sample [a=0:2*pi:pi/90] '+' using (" << c_um << "*cos(a)):(" << c_um
          << "*sin(a)) with lines lw 2 lc rgb \"#c03030\" title \""
          << (race >= 0 ? "clearance about the housing centre" : "clearance") << "\", \\\n       ";
    if (race >= 0)
      out << "data using (($1 >= t_drop) ? $" << race_horizontal(race) << " : NaN):"
          << race_vertical(race) << " with lines lc rgb \"#a0a0a0\" title "
          << gnuplotString(info.race_names[race] + " centre") << ", \\\n       ";
    out << "data using (($1 >= t_drop) ? $" << h << " : NaN):" << v
        << " with lines lc rgb \"#1f5fa8\" title " << gnuplotString(name + " centre") << '\n';
    out << "  set autoscale xy\n  set yrange [*:*] noreverse\n  set xtics autofreq\n  set ytics autofreq\n";

    // 3. x and y against time.
    std::tie(origin, size) = place(2, row, 1);
    out << origin << "  set size noratio " << size << '\n'
        << "  set title " << gnuplotString(name + " displacement") << '\n'
        << "  set xlabel \"t [s]\"\n  set ylabel \"[µm]\"\n  set xrange [0:t_end]\n";
    if (has_drop)
      out << "  set arrow 1 from t_drop, graph 0 to t_drop, graph 1 nohead dt 2 lc rgb \"gray40\"\n";
    out << "  plot data using 1:" << columns.stationX(s)
        << " with lines lc rgb \"#1f5fa8\" title \"x\", \\\n"
        << "       data using 1:" << columns.stationY(s)
        << " with lines lc rgb \"#e07b00\" title \"y\"\n";

    // 4. Normal contact force of every contact at this station.
    std::tie(origin, size) = place(3, row, 1);
    out << origin << "  set size noratio " << size << '\n'
        << "  set title " << gnuplotString(name + " normal contact force") << '\n'
        << "  set ylabel \"N [kN]\"\n";
    std::vector<std::size_t> station_contacts;
    for (std::size_t c = 0; c < info.contacts.size(); ++c)
      if (info.contacts[c].station == name) station_contacts.push_back(c);
    if (station_contacts.empty()) {
      out << "  set label 1 \"no contact at this station\" at graph 0.5, 0.5 center\n"
             "  plot [0:t_end] [0:1] NaN notitle\n  unset label 1\n";
    } else {
      out << "  plot ";
      for (std::size_t k = 0; k < station_contacts.size(); ++k) {
        const auto c = station_contacts[k];
        out << (k ? ", \\\n       " : "") << "data using 1:" << columns.contactForce(c)
            << " with lines title " << gnuplotString(info.contacts[c].name);
      }
      out << '\n';
    }
    out << "  unset arrow 1\n";
  }

  // Last row: race spin, race support load, rotor (station) spin.
  const int spin_row = static_cast<int>(station_rows);
  out << "\n  # ---- spins and support loads ----\n";
  auto [origin, size] = place(0, spin_row, 1);
  out << origin << "  set size noratio " << size << '\n'
      << "  set title \"race spin\"\n  set ylabel \"[rpm]\"\n";
  if (has_drop)
    out << "  set arrow 1 from t_drop, graph 0 to t_drop, graph 1 nohead dt 2 lc rgb \"gray40\"\n";
  if (info.race_names.empty()) {
    out << "  set label 1 \"no races\" at graph 0.5, 0.5 center\n"
           "  plot [0:t_end] [0:1] NaN notitle\n  unset label 1\n";
  } else {
    out << "  plot ";
    for (std::size_t r = 0; r < info.race_names.size(); ++r)
      out << (r ? ", \\\n       " : "") << "data using 1:" << columns.raceSpin(r)
          << " with lines title " << gnuplotString(info.race_names[r]);
    out << '\n';
  }
  // The supports' own channels (force_x, force_y), as |F|.
  std::tie(origin, size) = place(1, spin_row, 1);
  out << origin << "  set size noratio " << size << '\n'
      << "  set title \"touchdown bearing load |F| (race supports, ball bearings, housing stops)\"\n  set ylabel \"|F| [kN]\"\n";
  if (loads.empty()) {
    out << "  set label 1 \"no support load channels\" at graph 0.5, 0.5 center\n"
           "  plot [0:t_end] [0:1] NaN notitle\n  unset label 1\n";
  } else {
    out << "  plot ";
    for (std::size_t k = 0; k < loads.size(); ++k)
      out << (k ? ", \\\n       " : "") << "data using 1:" << columns.supportLoad(k)
          << " with lines title " << gnuplotString(loads[k].name);
    out << '\n';
  }
  std::tie(origin, size) = place(2, spin_row, 2);
  out << origin << "  set size noratio " << size << '\n'
      << "  set title \"rotor spin\"\n  set ylabel \"[rpm]\"\n  plot ";
  for (std::size_t i = 0; i < station_rows; ++i)
    out << (i ? ", \\\n       " : "") << "data using 1:" << columns.stationSpin(shown[i])
        << " with lines title " << gnuplotString(info.station_names[shown[i]]);
  out << "\n  unset arrow 1\n  unset multiplot\n  set output\n}\n";
}

}  // namespace

void writeFigureScript(std::ostream& out, const ResultsInfo& info, const Trajectory& trajectory,
                       const std::string& data_file_name) {
  std::vector<OrbitExtents> extents;
  for (std::size_t s = 0; s < info.station_names.size(); ++s)
    extents.push_back(orbitExtents(trajectory, s, info.drop_time_s));
  writeScript(out, info, data_file_name, extents, supportLoads(info, trajectory));
}


namespace {

bool exists(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0;
}

}  // namespace

FigureFiles drawDropFigures(const std::string& results_dir) {
  return drawDropFigures(results_dir, std::cerr);
}

FigureFiles drawDropFigures(const std::string& results_dir, std::ostream& notes) {
  return drawDropFigures(results_dir, notes, FigureOptions{});
}

ResultsFolderContents readResultsFolder(const std::string& results_dir) {
  if (!isDirectory(results_dir))
    throw FigureError("results folder '" + results_dir + "' does not exist");
  const std::string summary = summaryPath(results_dir);
  const std::string csv = trajectoryPath(results_dir);
  for (const auto& required : {summary, csv})
    if (!exists(required))
      throw FigureError("results folder '" + results_dir + "' is incomplete: " + required +
                        " is missing ('rotordrop run MODEL --out " + results_dir +
                        "' writes summary.json and trajectory.csv)");

  ResultsFolderContents folder;
  ResultsInfo& info = folder.info;
  Trajectory& trajectory = folder.trajectory;
  try {
    info = readResultsInfo(summary);
    trajectory = readTrajectoryCsvFile(csv, info.race_names);
  } catch (const std::runtime_error& error) {
    throw FigureError(error.what());
  }
  if (trajectory.samples.empty()) throw FigureError(csv + ": no samples to plot");

  // Files of two runs side by side (a copied summary, a rerun) would give a
  // figure whose title describes another run than its curves.
  const std::string& summary_id = info.run_id;
  const std::string& csv_id = trajectory.statistics.run_id;
  if (!summary_id.empty() && !csv_id.empty() && summary_id != csv_id)
    throw FigureError(csv + " and " + summary + " are from different runs (run id '" +
                      printableText(csv_id) + "' there, '" + printableText(summary_id) +
                      "' here): rerun 'rotordrop run' to get a matching pair");
  if (summary_id.empty() || csv_id.empty()) {
    const std::string lacking = summary_id.empty() && csv_id.empty()
                                    ? "neither " + summary + " nor " + csv + " has a run id"
                                    : (summary_id.empty() ? summary : csv) + " has no run id";
    folder.notes.push_back(lacking + ", so whether they come from the same run cannot be checked");
  }
  return folder;
}

FigureFiles drawDropFigures(const std::string& results_dir, std::ostream& notes,
                            const FigureOptions& options) {
  const std::string summary = summaryPath(results_dir);
  const std::string csv = trajectoryPath(results_dir);
  FigureFiles files;
  ResultsFolderContents folder = readResultsFolder(results_dir);
  const ResultsInfo& info = folder.info;
  const Trajectory& trajectory = folder.trajectory;
  files.notes = std::move(folder.notes);
  for (const auto& note : files.notes) notes << "note: " << note << '\n';

  if (trajectory.station_names != info.station_names ||
      trajectory.contact_names.size() != info.contacts.size())
    throw FigureError(csv + " does not match " + summary +
                      " (different stations or contacts: files of two runs?)");
  for (std::size_t c = 0; c < info.contacts.size(); ++c)
    if (trajectory.contact_names[c] != info.contacts[c].name)
      throw FigureError(csv + " does not match " + summary + ": contact " + std::to_string(c) +
                        " is '" + printableText(trajectory.contact_names[c]) + "' there, '" +
                        printableText(info.contacts[c].name) + "' here");

  files.script = joinPath(results_dir, kScriptName);
  files.data = joinPath(results_dir, kDataName);
  files.png = joinPath(results_dir, "drop_figure.png");
  files.svg = joinPath(results_dir, "drop_figure.svg");
  files.pdf = joinPath(results_dir, "drop_figure.pdf");
  files.log = joinPath(results_dir, kLogName);
  // Removed first, so that a symbolic link planted under one of these names
  // in a folder someone sent is replaced, not written through.
  for (const auto& output : {files.script, files.data, files.png, files.svg, files.pdf, files.log,
                             joinPath(results_dir, "touchdown_figure.log"),
                             joinPath(results_dir, "touchdown_panels.log")})
    std::remove(output.c_str());
  {
    std::ofstream data(files.data);
    writeFigureData(data, info, trajectory);
    std::ofstream script(files.script);
    writeFigureScript(script, info, trajectory, kDataName);
    // close() flushes: a full disk shows only then.
    data.close();
    script.close();
    if (data.fail() || script.fail())
      throw FigureError("cannot write " + files.data + " and " + files.script +
                        " (folder not writable, or the disk is full?)");
  }

  const TouchdownFigureFiles touchdown =
      writeTouchdownFigure(results_dir, info, trajectory, options.panels);
  files.touchdown_files = {touchdown.script, touchdown.data, touchdown.spectrum_data};
  if (!touchdown.panel_script.empty()) files.touchdown_files.push_back(touchdown.panel_script);

  runGnuplot(results_dir, kScriptName, kLogName, {files.png, files.svg, files.pdf});
  const auto panels_begin = touchdown.figures.begin() + 3;  // the whole figure's three first
  runGnuplot(results_dir, "touchdown_figure.gp", "touchdown_figure.log",
             {touchdown.figures.begin(), panels_begin});
  if (!touchdown.panel_script.empty())
    runGnuplot(results_dir, "touchdown_panels.gp", "touchdown_panels.log",
               {panels_begin, touchdown.figures.end()});
  files.other_figures = touchdown.figures;
  return files;
}

}  // namespace rotordrop
