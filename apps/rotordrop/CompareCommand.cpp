// rotordrop compare: runs the Simbody plugin and the independent direct
// formulation on the same model and reports where they agree.
//
// Deterministic quantities (motion before the first impact, first contact
// times, first impact peaks) are compared point to point and gate the exit
// code. After the first impacts the motion of a dropped rotor can depend on
// nanometres (docs/sensitivity.md); with --perturbations N the command runs N
// perturbed copies of the drop in each engine, classifies every window metric
// as robust (its spread under the perturbations is within tolerance in both
// engines) or sensitive, gates the robust ones point to point and compares
// the sensitive ones only as statistics.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Command.h"
#include "RunCommand.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/study/EnsembleStatistics.h"

namespace rotordrop::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

const char* const kDescription = R"(
Runs MODEL in both formulations - the Simbody plugin and the independent
direct formulation - and reports, as a table and as JSON:
  * before the first impact: the largest difference of every station's
    displacement, absolute and relative to its clearance;
  * per contact: the first contact time and the first impact's peak normal
    force (resolved between samples, see docs/direct-formulation.md);
  * per window after the drop (default: [drop, drop+0.1 s] and
    [drop+0.1 s, drop+0.2 s]): peak and mean normal force, number of impacts,
    contact fraction and mean race spin;
  * wall time and right-hand-side evaluations of each engine and their ratio,
    measured in this run.
The exit status is 3 when a deterministic quantity (or, with --perturbations,
a robust window metric) disagrees beyond its tolerance; every tolerance is
printed with the value it bounds. It is 1, not 3, when the model is invalid or
a run failed: then nothing was compared.
Results outside the model's validity range (docs/metrics.md) are printed to
stderr as warnings; with --strict they are errors (exit status 1).
)";

const char* const kExamples = R"(
examples:
  rotordrop compare models/cases/C_journal_lost_Kb1e7_Cb1000.xml
  rotordrop compare models/cases/B_journal_lost_Kb1e7_Cb200.xml --perturbations=8 --out=results/B-compare)";

struct Options {
  std::string model_path;
  std::vector<ParameterOverride> overrides;
  std::string out_dir;
  bool json = false;
  double accuracy = 1e-8;
  double output_interval_s = 1e-5;
  bool direct_rk4 = false;
  std::vector<std::pair<double, double>> windows = {{0.0, 0.1}, {0.1, 0.2}};
  int perturbations = 0;
  std::string perturb_body;
  double perturbation_size_m = 1e-9;
  double tol_displacement = 1e-6;
  double tol_contact_time_s = 1e-6;
  double tol_peak_force = 0.005;
  double tol_window = 0.005;
  double contact_threshold_N = 1.0;
  bool strict = false;
};

double parseNumber(const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument("trailing characters");
    return value;
  } catch (const std::exception&) {
    throw UsageError(option + " expects a number, got '" + text + "'");
  }
}

std::vector<std::pair<double, double>> parseWindows(const std::string& text) {
  std::vector<std::pair<double, double>> windows;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos) throw UsageError("--windows expects A:B[,C:D...], got '" + item + "'");
    const double start = parseNumber("--windows", item.substr(0, colon)),
                 end = parseNumber("--windows", item.substr(colon + 1));
    if (!(end > start)) throw UsageError("--windows: window '" + item + "' must end after it starts");
    windows.push_back({start, end});
  }
  if (windows.empty()) throw UsageError("--windows needs at least one window");
  return windows;
}

int run(const Options& o);

std::function<int()> setupCompare(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.description(kDescription);
  app.footer(std::string(kExitCodeHelp) + kExamples);
  app.add_option("MODEL.xml", o->model_path, "the model file (docs/model-format.md)")->required()->type_name("");
  app.add_option_function<std::string>(
         "--set", [o](const std::string& text) { o->overrides.push_back(parseOverrideArgument(text)); },
         "override a model parameter (repeatable), as for 'run'")
      ->type_name("PATH=VALUE")
      ->trigger_on_parse();
  app.add_option("--out", o->out_dir,
                 "also write DIR/compare.json and both trajectories\n(DIR/simbody.csv, DIR/direct.csv)")
      ->type_name("DIR");
  app.add_flag("--json", o->json, "print the JSON report on stdout instead of the table");
  app.add_option("--accuracy", o->accuracy,
                 "accuracy of both adaptive integrators (default 1e-8;\n"
                 "the comparison is of the formulations, so the\n"
                 "integrators are run tight)")
      ->check(positiveNumber())->type_name("A");
  app.add_option("--output-interval", o->output_interval_s,
                 "sampling of both runs (default 1e-5 s: a 0.1 ms\n"
                 "grid cannot place a contact to 1 us or catch the\n"
                 "peak of a 0.4 ms contact oscillation)")
      ->check(positiveNumber())->type_name("S");
  app.add_option_function<std::string>(
         "--direct-integrator", [o](const std::string& kind) { o->direct_rk4 = kind == "rk4"; },
         "dormand-prince (default) or rk4 (fixed step, the\nmodel's step, default 1e-5 s)")
      ->check(CLI::IsMember({"rk4", "dormand-prince"}))->type_name("K");
  app.add_option_function<std::string>(
         "--windows", [o](const std::string& text) { o->windows = parseWindows(text); },
         "windows in seconds after the drop (first failure\ntime), default 0:0.1,0.1:0.2")
      ->type_name("A:B[,C:D...]");
  app.add_option("--perturbations", o->perturbations,
                 "also run N perturbed copies of the drop in each\n"
                 "engine (default 0): at the first failure time the\n"
                 "body given by --perturb-body is moved by\n"
                 "--perturbation-size in direction 2*pi*k/N")
      ->check(CLI::Range(0, 1000))->type_name("N");
  app.add_option("--perturb-body", o->perturb_body, "body to move (default: the first station)")->type_name("NAME");
  app.add_option("--perturbation-size", o->perturbation_size_m, "size of the move in metres (default 1e-9)")
      ->check(positiveNumber())->type_name("M");
  app.add_option("--tol-displacement", o->tol_displacement,
                 "pre-impact displacement difference, as a fraction\nof the clearance (default 1e-6)")
      ->check(positiveNumber())->type_name("F");
  app.add_option("--tol-contact-time", o->tol_contact_time_s, "first contact time difference in s (default 1e-6)")
      ->check(positiveNumber())->type_name("S");
  app.add_option("--tol-peak-force", o->tol_peak_force, "first impact peak force, relative (default 0.005)")
      ->check(positiveNumber())->type_name("F");
  app.add_option("--tol-window", o->tol_window,
                 "robust window metrics, relative (default 0.005;\n"
                 "absolute floors: 1 N, 0.005 of contact fraction,\n"
                 "0.5 rad/s of race spin, 0 impacts)")
      ->check(positiveNumber())->type_name("F");
  app.add_option("--contact-threshold", o->contact_threshold_N, "normal force that counts as contact (default 1 N)")
      ->check(positiveNumber())->type_name("N");
  app.add_flag("--strict", o->strict,
               "fail (exit status 1) if a result of either engine is\noutside the model's validity range");
  return [o] { return run(*o); };
}

// ---------------------------------------------------------------- metrics

/// One scalar a run produces, with how two values of it are compared.
struct MetricSpec {
  std::string name;   // e.g. "contact1 [0.1, 0.2] s peak normal force"
  std::string key;    // JSON key, e.g. "contact1.window1.peak_normal_force_N"
  std::string unit;
  double relative_tolerance = 0;
  double absolute_floor = 0;  // tolerance = max(relative * |reference|, floor)
  bool deterministic = false; // compared point to point always
};

struct RunMetrics {
  Trajectory trajectory;
  std::vector<double> values;  // one per MetricSpec
  std::vector<ValidityWarning> warnings;
};

double windowMeanRaceSpin(const Trajectory& t, int race, double start, double end) {
  if (race < 0) return kNaN;
  double sum = 0;
  int count = 0;
  for (const auto& s : t.samples)
    if (s.time_s >= start && s.time_s < end + 1e-12) {
      sum += s.races[race].spin_rad_s;
      ++count;
    }
  return count ? sum / count : kNaN;
}

class Comparison {
 public:
  // drop_s: when the machine dropped (dropTime() of a run; NaN: no drop).
  Comparison(const ModelDescription& model, const Options& options, double drop_s)
      : model_(model), options_(options), drop_s_(drop_s) {
    const double base = std::isnan(drop_s_) ? 0.0 : drop_s_;
    for (std::size_t w = 0; w < options.windows.size(); ++w) {
      const double start = base + options.windows[w].first, end = std::min(model.simulation.end_time_s, base + options.windows[w].second);
      if (end > start) windows_.push_back({windowLabel(start, end), start, end});
    }
    for (const auto& c : model.ring_contacts) {
      specs_.push_back({c.name + " first contact time", c.name + ".first_contact_time_s", "s", 0,
                        options.tol_contact_time_s, true});
      specs_.push_back({c.name + " first impact peak force", c.name + ".first_impact_peak_force_N", "N",
                        options.tol_peak_force, 1.0, true});
    }
    for (std::size_t w = 0; w < windows_.size(); ++w)
      for (const auto& c : model.ring_contacts) {
        const std::string n = c.name + " " + windows_[w].label + " ";
        const std::string k = c.name + ".window" + std::to_string(w) + ".";
        specs_.push_back({n + "peak normal force", k + "peak_normal_force_N", "N", options.tol_window, 1.0, false});
        specs_.push_back({n + "mean normal force", k + "mean_normal_force_N", "N", options.tol_window, 1.0, false});
        specs_.push_back({n + "impacts", k + "impact_count", "", 0, 0.0, false});
        specs_.push_back({n + "contact fraction", k + "contact_fraction", "", 0, 0.005, false});
        if (!c.race.empty())
          specs_.push_back({n + "mean race spin", k + "mean_race_spin_rad_s", "rad/s", options.tol_window, 0.5, false});
      }
  }

  static std::string windowLabel(double start, double end) {
    char text[64];
    std::snprintf(text, sizeof text, "[%.3g, %.3g] s", start, end);
    return text;
  }

  const std::vector<MetricSpec>& specs() const { return specs_; }
  const std::vector<TimeWindow>& windows() const { return windows_; }
  double dropTime() const { return drop_s_; }

  RunMetrics evaluate(Trajectory trajectory) const {
    RunMetrics r;
    MetricsSettings settings;
    settings.whirl.contact_force_threshold_N = options_.contact_threshold_N;
    const DropMetrics drop = computeDropMetrics(model_, trajectory, windows_, settings);
    for (std::size_t j = 0; j < model_.ring_contacts.size(); ++j) {
      r.values.push_back(firstContactTime(trajectory, j));
      r.values.push_back(firstImpactPeak(trajectory, j, options_.contact_threshold_N).peak_force_N);
    }
    for (std::size_t w = 0; w < windows_.size(); ++w)
      for (std::size_t j = 0; j < model_.ring_contacts.size(); ++j) {
        const auto& cw = drop.contacts[j].windows[w];
        r.values.push_back(cw.peak_normal_force_N);
        r.values.push_back(cw.mean_normal_force_N);
        r.values.push_back(cw.impact_count);
        r.values.push_back(cw.contact_fraction);
        if (!model_.ring_contacts[j].race.empty())
          r.values.push_back(windowMeanRaceSpin(trajectory, model_.raceIndex(model_.ring_contacts[j].race),
                                                windows_[w].start_s, windows_[w].end_s));
      }
    r.warnings = drop.warnings;
    r.trajectory = std::move(trajectory);
    return r;
  }

  double tolerance(std::size_t i, double reference) const {
    const MetricSpec& s = specs_[i];
    return std::max(s.relative_tolerance * std::abs(reference), s.absolute_floor);
  }

 private:
  const ModelDescription& model_;
  const Options& options_;
  double drop_s_ = kNaN;
  std::vector<TimeWindow> windows_;
  std::vector<MetricSpec> specs_;
};

// Two values agree within tol; two NaNs (e.g. "never touched" in both) agree.
bool agree(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= tol;
}

struct Ensemble {
  double min = kNaN, max = kNaN, mean = kNaN, stddev = kNaN;
  int count = 0;
  double spread() const { return max - min; }
};

Ensemble ensembleOf(const std::vector<RunMetrics>& runs, std::size_t metric) {
  Ensemble e;
  double sum = 0, sum2 = 0;
  for (const auto& r : runs) {
    const double v = r.values[metric];
    if (std::isnan(v)) continue;
    e.min = e.count ? std::min(e.min, v) : v;
    e.max = e.count ? std::max(e.max, v) : v;
    sum += v;
    sum2 += v * v;
    ++e.count;
  }
  if (e.count) {
    e.mean = sum / e.count;
    e.stddev = std::sqrt(std::max(0.0, sum2 / e.count - e.mean * e.mean));
  }
  return e;
}

ModelDescription engineModel(const ModelDescription& base, const Options& o, bool direct) {
  ModelDescription m = base;
  m.simulation.accuracy = o.accuracy;
  m.simulation.output_interval_s = o.output_interval_s;
  if (direct)
    m.simulation.integrator = o.direct_rk4 ? IntegratorKind::RungeKutta4Fixed : IntegratorKind::DormandPrinceAdaptive;
  else if (m.simulation.integrator == IntegratorKind::RungeKutta4Fixed ||
           m.simulation.integrator == IntegratorKind::DormandPrinceAdaptive)
    m.simulation.integrator = IntegratorKind::RungeKuttaMersonAdaptive;
  return m;
}

ModelDescription perturbedModel(ModelDescription m, const Options& o, double drop_s, int k) {
  StatePerturbation p;
  p.time_s = drop_s;
  p.body = o.perturb_body.empty() ? m.stations.at(0).name : o.perturb_body;
  const double angle = 2 * kPi * k / std::max(1, o.perturbations);
  p.dx_m = o.perturbation_size_m * std::cos(angle);
  p.dy_m = o.perturbation_size_m * std::sin(angle);
  m.perturbations.push_back(p);
  return m;
}

std::string fmt(double v, const char* pattern = "%.6g") {
  if (std::isnan(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

int run(const Options& o) {
  const ModelDescription model = readModelFile(o.model_path, o.overrides);
  if (!o.perturb_body.empty() && model.stationIndex(o.perturb_body) < 0 && model.raceIndex(o.perturb_body) < 0)
    throw UsageError("--perturb-body: the model has no station or race '" + o.perturb_body + "'");
  if (o.perturbations > 0 && model.failures.empty())
    throw UsageError("--perturbations needs a failure (the drop) in the model");

  auto progressLine = [&](const std::string& what) {
    if (!o.json) std::cerr << "  running " << what << "...\n";
  };
  progressLine("simbody");
  Trajectory simbody_trajectory = simulateWithSimbody(engineModel(model, o, false));
  // The windows and the perturbations follow the drop as the run carried it
  // out: a triggered failure's time is known only now (the engines agree on
  // it to far below the windows' resolution; the Simbody run's is taken).
  const Comparison cmp(model, o, dropTime(model, simbody_trajectory));
  if (o.perturbations > 0 && std::isnan(cmp.dropTime()))
    throw UsageError("--perturbations needs a drop: no failure acted in the unperturbed run");
  const RunMetrics simbody = cmp.evaluate(std::move(simbody_trajectory));
  progressLine("direct");
  const RunMetrics direct_run = cmp.evaluate(simulateDirect(engineModel(model, o, true)));
  const auto& ts = simbody.trajectory;
  const auto& td = direct_run.trajectory;

  // Before the first impact (the earliest contact in either engine).
  double first_impact_s = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < model.ring_contacts.size(); ++j)
    for (const auto* r : {&simbody, &direct_run}) {
      const double t = r->values[2 * j];
      if (!std::isnan(t)) first_impact_s = std::min(first_impact_s, t);
    }
  const std::vector<double> separation = largestStationSeparation(ts, td, first_impact_s);
  // The elements' own outputs over the same interval, reported (not judged:
  // their natural tolerance is the element's stiffness times the stations'
  // agreement, which tests/direct/CrossEngineTest.cpp checks).
  const std::vector<ChannelDifference> channel_differences = largestChannelDifferences(ts, td, first_impact_s);
  std::vector<double> station_clearance(model.stations.size(), kNaN);
  for (const auto& c : model.ring_contacts) {
    double& clearance = station_clearance[model.stationIndex(c.station)];
    if (std::isnan(clearance) || c.radial_clearance_m < clearance) clearance = c.radial_clearance_m;
  }

  std::vector<RunMetrics> simbody_runs, direct_runs;
  for (int k = 0; k < o.perturbations; ++k) {
    progressLine("perturbed drop " + std::to_string(k + 1) + "/" + std::to_string(o.perturbations));
    simbody_runs.push_back(cmp.evaluate(simulateWithSimbody(engineModel(perturbedModel(model, o, cmp.dropTime(), k), o, false))));
    direct_runs.push_back(cmp.evaluate(simulateDirect(engineModel(perturbedModel(model, o, cmp.dropTime(), k), o, true))));
    simbody_runs.back().trajectory.samples.clear();
    direct_runs.back().trajectory.samples.clear();
  }

  bool all_ok = true;
  struct Row {
    std::string verdict;  // "ok", "DIFFERS", "robust ok", "sensitive", "reported"
    double tolerance;
    bool robust;
    Ensemble simbody, direct;
    /// Largest |simbody_k - direct_k| over the perturbed runs k: the two
    /// engines given the same perturbation (NaN without perturbations).
    double paired_difference;
  };
  std::vector<Row> rows;
  for (std::size_t i = 0; i < cmp.specs().size(); ++i) {
    const MetricSpec& spec = cmp.specs()[i];
    const double a = simbody.values[i], b = direct_run.values[i];
    const double tol = cmp.tolerance(i, b);
    Row row{"", tol, false, {}, {}, kNaN};
    if (o.perturbations > 0) {
      row.paired_difference = 0;
      for (int k = 0; k < o.perturbations; ++k) {
        const double d = std::abs(simbody_runs[k].values[i] - direct_runs[k].values[i]);
        if (!std::isnan(d)) row.paired_difference = std::max(row.paired_difference, d);
      }
      row.simbody = ensembleOf(simbody_runs, i);
      row.direct = ensembleOf(direct_runs, i);
      // The unperturbed run and the perturbed ones form each engine's
      // ensemble, judged by the rule a design study uses (study::isRobust),
      // so that `compare` and `study` call the same point robust.
      auto ensembleValues = [&](const std::vector<RunMetrics>& runs, double base) {
        std::vector<double> values{base};
        for (const auto& r : runs) values.push_back(r.values[i]);
        return values;
      };
      row.robust = study::isRobust(ensembleValues(simbody_runs, a), tol) &&
                   study::isRobust(ensembleValues(direct_runs, b), tol);
    }
    const bool point_ok = agree(a, b, tol);
    if (spec.deterministic) {
      row.verdict = point_ok ? "ok" : "DIFFERS";
      all_ok = all_ok && point_ok;
    } else if (o.perturbations > 0 && row.robust) {
      row.verdict = point_ok ? "robust, ok" : "robust, DIFFERS";
      all_ok = all_ok && point_ok;
    } else if (o.perturbations > 0) {
      // Sensitive: do the two engines' ensembles overlap?
      const bool overlap = !(row.simbody.max < row.direct.min || row.direct.max < row.simbody.min);
      row.verdict = overlap ? "sensitive, ranges overlap" : "sensitive, ranges apart";
    } else {
      row.verdict = point_ok ? "reported (agree)" : "reported (differ)";
    }
    rows.push_back(row);
  }
  std::vector<bool> separation_ok;
  for (std::size_t i = 0; i < separation.size(); ++i) {
    const double c = station_clearance[i];
    const double tol = std::isnan(c) ? kNaN : o.tol_displacement * c;
    const bool ok = std::isnan(tol) || separation[i] <= tol;
    separation_ok.push_back(ok);
    all_ok = all_ok && ok;
  }

  // Invalid results make the comparison moot, so they rank above a disagreement.
  const int validity =
      std::max(reportValidityWarnings(simbody.warnings, o.strict, std::cerr, "simbody: "),
               reportValidityWarnings(direct_run.warnings, o.strict, std::cerr, "direct: "));
  const int exit_code = validity != kExitSuccess ? validity : all_ok ? kExitSuccess : kExitDisagree;

  const auto& ss = ts.statistics;
  const auto& ds = td.statistics;
  const double wall_ratio = ss.wall_time_s / ds.wall_time_s;
  const double rhs_ratio = static_cast<double>(ss.rhs_evaluations) / static_cast<double>(ds.rhs_evaluations);

  auto writeJson = [&](std::ostream& out) {
    using Json = nlohmann::ordered_json;
    // Not finite (e.g. a contact that never touched) has no JSON form: null.
    const auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    Json json = {{"format", "rotordrop-compare-1"}, {"model", o.model_path}, {"title", model.title},
                 {"passed", all_ok}, {"output_interval_s", number(o.output_interval_s)},
                 {"accuracy", number(o.accuracy)}};
    Json& engines = json["engines"] = Json::array();
    for (const auto* st : {&ss, &ds})
      engines.push_back({{"engine", st->engine}, {"integrator", st->integrator},
                         {"wall_time_s", number(st->wall_time_s)}, {"steps_taken", st->steps_taken},
                         {"rhs_evaluations", st->rhs_evaluations}});
    json["wall_time_ratio_simbody_over_direct"] = number(wall_ratio);
    json["rhs_ratio_simbody_over_direct"] = number(rhs_ratio);
    Json& before = json["before_first_impact"] = Json::object();
    before["until_s"] = number(std::isfinite(first_impact_s) ? first_impact_s : model.simulation.end_time_s);
    Json& stations = before["stations"] = Json::array();
    for (std::size_t i = 0; i < separation.size(); ++i)
      stations.push_back({{"name", model.stations[i].name}, {"largest_difference_m", number(separation[i])},
                          {"clearance_m", number(station_clearance[i])},
                          {"largest_difference_over_clearance", number(separation[i] / station_clearance[i])},
                          {"tolerance_over_clearance", number(o.tol_displacement)},
                          {"ok", static_cast<bool>(separation_ok[i])}});
    Json& windows = json["windows"] = Json::array();
    for (const auto& w : cmp.windows())
      windows.push_back({{"label", w.label}, {"start_s", number(w.start_s)}, {"end_s", number(w.end_s)}});
    if (o.perturbations > 0)
      json["perturbations"] = {{"count", o.perturbations},
                               {"body", o.perturb_body.empty() ? model.stations.at(0).name : o.perturb_body},
                               {"size_m", number(o.perturbation_size_m)}, {"time_s", number(cmp.dropTime())}};
    Json& channels = json["channels_before_first_impact"] = Json::array();
    for (const auto& d : channel_differences)
      channels.push_back({{"channel", d.column}, {"unit", d.unit},
                          {"largest_difference", number(d.largest_difference)},
                          {"largest_magnitude", number(d.largest_magnitude)}});
    Json& metrics = json["metrics"] = Json::array();
    for (std::size_t i = 0; i < cmp.specs().size(); ++i) {
      const auto& spec = cmp.specs()[i];
      const Row& row = rows[i];
      Json metric = {{"key", spec.key}, {"name", spec.name}, {"unit", spec.unit},
                     {"deterministic", spec.deterministic}, {"simbody", number(simbody.values[i])},
                     {"direct", number(direct_run.values[i])},
                     {"difference", number(simbody.values[i] - direct_run.values[i])},
                     {"tolerance", number(row.tolerance)}, {"verdict", row.verdict}};
      if (o.perturbations > 0) {
        metric["robust"] = row.robust;
        metric["paired_perturbed_difference"] = number(row.paired_difference);
        for (const auto& [label, e] : {std::pair<const char*, const Ensemble&>{"simbody_perturbed", row.simbody},
                                        std::pair<const char*, const Ensemble&>{"direct_perturbed", row.direct}})
          metric[label] = {{"count", e.count}, {"min", number(e.min)}, {"max", number(e.max)},
                           {"mean", number(e.mean)}, {"stddev", number(e.stddev)}};
      }
      metrics.push_back(std::move(metric));
    }
    // Invalid UTF-8 in a model title is replaced rather than losing the report.
    out << json.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
  };

  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    std::ofstream json_file(o.out_dir + "/compare.json");
    writeJson(json_file);
    std::ofstream a(o.out_dir + "/simbody.csv"), b(o.out_dir + "/direct.csv");
    writeTrajectoryCsv(ts, a);
    writeTrajectoryCsv(td, b);
    if (!json_file || !a || !b) throw std::runtime_error("cannot write into '" + o.out_dir + "'");
  }
  if (o.json) {
    writeJson(std::cout);
    return exit_code;
  }

  std::printf("%s\n  model %s; both sampled every %g s, adaptive accuracy %g\n\n", model.title.c_str(),
              o.model_path.c_str(), o.output_interval_s, o.accuracy);
  std::printf("%-9s %-52s %10s %9s %11s\n", "engine", "integrator", "wall [s]", "steps", "rhs evals");
  for (const auto* st : {&ss, &ds})
    std::printf("%-9s %-52s %10.4f %9lld %11lld\n", st->engine.c_str(), st->integrator.c_str(), st->wall_time_s,
                st->steps_taken, st->rhs_evaluations);
  std::printf("simbody / direct: wall time %.3g, rhs evaluations %.3g (same run)\n\n", wall_ratio, rhs_ratio);

  std::printf("Before the first impact (t < %s s): largest station displacement difference\n",
              fmt(std::isfinite(first_impact_s) ? first_impact_s : model.simulation.end_time_s, "%.7f").c_str());
  std::printf("  %-10s %14s %14s %14s  %s\n", "station", "|dr| [m]", "|dr| / c", "tolerance / c", "verdict");
  for (std::size_t i = 0; i < separation.size(); ++i)
    std::printf("  %-10s %14.4g %14.4g %14.4g  %s\n", model.stations[i].name.c_str(), separation[i],
                separation[i] / station_clearance[i], o.tol_displacement, separation_ok[i] ? "ok" : "DIFFERS");
  if (!channel_differences.empty()) {
    std::printf("\n  element outputs, largest difference before the first impact (reported, not judged)\n");
    std::printf("  %-32s %8s %14s %14s\n", "channel", "unit", "|difference|", "largest |value|");
    for (const auto& d : channel_differences)
      std::printf("  %-32s %8s %14.4g %14.4g\n", d.column.c_str(), d.unit.c_str(), d.largest_difference,
                  d.largest_magnitude);
  }
  std::printf("\n  %-52s %15s %15s %12s %11s  %s\n", "metric", "simbody", "direct", "difference", "tolerance", "verdict");
  for (std::size_t i = 0; i < cmp.specs().size(); ++i) {
    const auto& spec = cmp.specs()[i];
    const double a = simbody.values[i], b = direct_run.values[i];
    const char* pattern = spec.unit == "s" ? "%.9f" : "%.6g";
    std::string name = spec.name + (spec.unit.empty() ? "" : " [" + spec.unit + "]");
    std::printf("  %-52s %15s %15s %12s %11s  %s\n", name.c_str(), fmt(a, pattern).c_str(), fmt(b, pattern).c_str(),
                fmt(a - b, "%.3g").c_str(), fmt(rows[i].tolerance, "%.3g").c_str(), rows[i].verdict.c_str());
    if (o.perturbations > 0 && !spec.deterministic)
      std::printf("  %-52s   perturbed: simbody %s..%s (mean %s)  direct %s..%s (mean %s)  paired |diff| <= %s\n", "",
                  fmt(rows[i].simbody.min).c_str(), fmt(rows[i].simbody.max).c_str(), fmt(rows[i].simbody.mean).c_str(),
                  fmt(rows[i].direct.min).c_str(), fmt(rows[i].direct.max).c_str(), fmt(rows[i].direct.mean).c_str(),
                  fmt(rows[i].paired_difference, "%.3g").c_str());
  }
  if (o.perturbations > 0) {
    // Deterministic metrics also get their perturbation spread printed, so
    // that their robustness is measured rather than assumed.
    std::printf("\n  perturbation spread of the point-to-point metrics (%d runs, %g m at %s s on %s):\n",
                o.perturbations, o.perturbation_size_m, fmt(cmp.dropTime()).c_str(),
                (o.perturb_body.empty() ? model.stations.at(0).name : o.perturb_body).c_str());
    for (std::size_t i = 0; i < cmp.specs().size(); ++i)
      if (cmp.specs()[i].deterministic)
        std::printf("  %-52s simbody %10.3g  direct %10.3g  (tolerance %.3g) %s; paired |diff| <= %.3g\n",
                    cmp.specs()[i].name.c_str(), rows[i].simbody.spread(), rows[i].direct.spread(), rows[i].tolerance,
                    rows[i].robust ? "robust" : "SENSITIVE", rows[i].paired_difference);
  }
  std::printf("\n%s\n", all_ok ? "PASS: every deterministic quantity agrees within its tolerance"
                               : "FAIL: a deterministic quantity differs beyond its tolerance");
  return exit_code;
}

const CommandRegistration registration(Command{
    "compare", "run both formulations (Simbody, direct) on one model and compare them", setupCompare});

}  // namespace
}  // namespace rotordrop::app
