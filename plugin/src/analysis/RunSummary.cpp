#include "rotordrop/analysis/RunSummary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "rotordrop/analysis/JsonReader.h"
#include "rotordrop/trajectory/JsonWriter.h"

namespace rotordrop {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRpmPerRadPerS = 60.0 / (2 * kPi);
constexpr const char* kFormat = "rotordrop-summary-1";

// printf-style formatting into a std::string, for the human-readable lines.
template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

void writeWindow(JsonWriter& json, const TimeWindow& window) {
  json.member("label", window.label).member("start_s", window.start_s).member("end_s", window.end_s);
}

void writeWhirl(JsonWriter& json, const WhirlAnalysis& whirl) {
  json.member("motion", motionKey(whirl.motion))
      .member("motion_text", describe(whirl.motion))
      .member("contact_fraction", whirl.contact_fraction)
      .member("net_revolutions", whirl.net_revolutions)
      .member("whirl_frequency_Hz", whirl.whirl_frequency_Hz)
      .member("spin_frequency_Hz", whirl.spin_frequency_Hz)
      .member("max_contact_angle_from_bottom_deg",
              whirl.max_contact_angle_from_bottom_rad * 180 / kPi)
      .member("max_radius_over_clearance", whirl.max_radius_over_clearance);
}

void writeModelBlock(JsonWriter& json, const ModelDescription& model, const DropMetrics& metrics) {
  json.key("model").beginObject();
  json.key("gravity_m_s2").beginArray();
  for (double g : model.gravity_m_s2) json.value(g);
  json.endArray();
  json.member("drop_time_s", metrics.drop_time_s);
  json.key("stations").beginArray();
  for (const auto& s : model.stations)
    json.beginObject()
        .member("name", s.name)
        .member("mass_kg", s.mass_kg)
        .member("polar_inertia_kg_m2", s.polar_inertia_kg_m2)
        .member("unbalance_eccentricity_m", s.unbalance_eccentricity_m)
        .member("shaft_radius_m", s.shaft_radius_m)
        .member("initial_spin_rad_s", s.initial_spin_rad_s)
        .endObject();
  json.endArray();
  json.key("races").beginArray();
  for (const auto& r : model.races)
    json.beginObject().member("name", r.name).member("mass_kg", r.mass_kg).endObject();
  json.endArray();
  json.key("contacts").beginArray();
  for (const auto& c : model.ring_contacts) {
    const int station = model.stationIndex(c.station);
    json.beginObject()
        .member("name", c.name)
        .member("station", c.station)
        .member("race", c.race)
        .member("radial_clearance_m", c.radial_clearance_m)
        .member("shaft_radius_m", station >= 0 ? model.stations[station].shaft_radius_m : 0.0)
        .member("normal_law", keyword(c.normal_law))
        .member("contact_stiffness", c.contact_stiffness)
        .member("hertz_exponent", c.hertz_exponent)
        .member("contact_damping_N_s_m", c.contact_damping_N_s_m)
        .member("friction_law", keyword(c.friction_law))
        .member("static_friction", c.static_friction)
        .member("kinetic_friction", c.kinetic_friction)
        .endObject();
  }
  json.endArray();
  json.key("race_supports").beginArray();
  for (const auto& s : model.race_supports)
    json.beginObject()
        .member("name", s.name)
        .member("race", s.race)
        .member("stiffness_N_m", s.stiffness_N_m)
        .member("damping_N_s_m", s.damping_N_s_m)
        .endObject();
  json.endArray();
  json.key("failures").beginArray();
  for (const auto& f : model.failures) {
    json.beginObject().member("time_s", f.time_s).key("elements").beginArray();
    for (const auto& e : f.elements) json.value(e);
    json.endArray().endObject();
  }
  json.endArray();
  json.endObject();
}

}  // namespace

std::string describeKeyParameters(const ModelDescription& model) {
  std::ostringstream text;
  const char* separator = "";
  // Race supports: one entry if all are alike (the paper's cases).
  bool supports_alike = true;
  for (const auto& s : model.race_supports)
    supports_alike = supports_alike && s.stiffness_N_m == model.race_supports[0].stiffness_N_m &&
                     s.damping_N_s_m == model.race_supports[0].damping_N_s_m;
  if (!model.race_supports.empty()) {
    if (supports_alike) {
      text << format("Kb = %.3g N/m, Cb = %.4g N s/m", model.race_supports[0].stiffness_N_m,
                     model.race_supports[0].damping_N_s_m);
    } else {
      for (const auto& s : model.race_supports)
        text << separator << s.name
             << format(": Kb = %.3g N/m, Cb = %.4g N s/m", s.stiffness_N_m, s.damping_N_s_m),
            separator = "; ";
    }
    separator = "; ";
  }
  // The first race contact stands for the auxiliary bearings' contact law.
  for (const auto& c : model.ring_contacts) {
    if (c.race.empty()) continue;
    text << separator << keyword(c.normal_law)
         << format(" contact Kc = %.3g, c = %.0f um", c.contact_stiffness,
                   c.radial_clearance_m * 1e6);
    if (c.friction_law != FrictionLaw::None)
      text << format(", mu_s/mu_d = %.3g/%.3g", c.static_friction, c.kinetic_friction);
    separator = "; ";
    break;
  }
  // Failures grouped by time (a case file often adds its own event at the
  // base model's failure time).
  std::vector<double> times;
  for (const auto& f : model.failures)
    if (std::find(times.begin(), times.end(), f.time_s) == times.end()) times.push_back(f.time_s);
  std::sort(times.begin(), times.end());
  for (const double time : times) {
    text << separator << format("fail at %.3g s:", time);
    for (const auto& f : model.failures)
      if (f.time_s == time)
        for (const auto& e : f.elements) text << ' ' << e;
    separator = "; ";
  }
  return text.str();
}

std::string contactVerdict(const ContactMetrics& contact) {
  std::ostringstream line;
  line << contact.name << " (" << contact.station << " in "
       << (contact.race.empty() ? std::string("fixed ring") : contact.race)
       << format(", c = %.0f um): ", contact.radial_clearance_m * 1e6);
  if (!contact.touched) {
    line << "no contact"
         << format(" (smallest gap %.1f um)", -contact.peak_penetration_m * 1e6);
    return line.str();
  }
  // What it does window by window (before-drop windows without contact are
  // not news, so they are left out), with how much of the window it touches
  // and how far from the bottom: what tells a rest from a swing or a bounce.
  const char* separator = "";
  for (const auto& w : contact.windows) {
    if (w.whirl.motion == ContactMotion::NoContact && w.window.label == "before drop") continue;
    line << separator << format("%.3g-%.3g s ", w.window.start_s, w.window.end_s)
         << describe(w.whirl.motion);
    if (w.whirl.motion == ContactMotion::ForwardWhirl ||
        w.whirl.motion == ContactMotion::BackwardWhirl)
      line << format(" at %.0f Hz", std::abs(w.whirl.whirl_frequency_Hz));
    if (w.whirl.motion != ContactMotion::NoContact) {
      const double percent = w.whirl.contact_fraction * 100;
      line << (percent < 1 ? std::string(" (in contact < 1 %")
                           : format(" (in contact %.0f %%", percent));
      if (!std::isnan(w.whirl.max_contact_angle_from_bottom_rad))
        line << format(", up to %.0f deg from the bottom",
                       w.whirl.max_contact_angle_from_bottom_rad * 180 / kPi);
      line << ')';
    }
    separator = ", ";
  }
  line << format("; first contact %.1f ms, %d %s, peak %.1f kN, peak penetration %.1f um",
                 contact.first_contact_time_s * 1e3, contact.impact_count,
                 contact.impact_count == 1 ? "impact" : "impacts",
                 contact.peak_normal_force_N * 1e-3, contact.peak_penetration_m * 1e6);
  if (!std::isnan(contact.race_final_spin_rad_s))
    line << format(", race at %.0f rpm", contact.race_final_spin_rad_s * kRpmPerRadPerS);
  return line.str();
}

void writeRunSummaryJson(std::ostream& out, const ModelDescription& model,
                         const Trajectory& trajectory, const DropMetrics& metrics) {
  JsonWriter json(out);
  json.beginObject();
  json.member("format", kFormat)
      .member("title", model.title)
      .member("source_file", model.source_file)
      .member("parameters", describeKeyParameters(model));

  const auto& stats = trajectory.statistics;
  json.key("run").beginObject()
      .member("engine", stats.engine)
      .member("integrator", stats.integrator)
      .member("wall_time_s", stats.wall_time_s)
      .member("steps_taken", stats.steps_taken)
      .member("rhs_evaluations", stats.rhs_evaluations)
      .member("samples", static_cast<long long>(trajectory.samples.size()))
      .member("end_time_s", trajectory.samples.empty() ? 0.0 : trajectory.samples.back().time_s)
      .endObject();

  writeModelBlock(json, model, metrics);

  const auto& t = metrics.settings.whirl;
  json.key("thresholds").beginObject()
      .member("contact_force_threshold_N", t.contact_force_threshold_N)
      .member("angle_radius_fraction", t.angle_radius_fraction)
      .member("min_whirl_revolutions", t.min_whirl_revolutions)
      .member("min_whirl_contact_fraction", t.min_whirl_contact_fraction)
      .member("rest_contact_fraction", t.rest_contact_fraction)
      .member("rest_max_angle_from_bottom_deg", t.rest_max_angle_from_bottom_rad * 180 / kPi)
      .member("spin_up_fraction", metrics.settings.spin_up_fraction)
      .endObject();

  json.key("windows").beginArray();
  for (const auto& w : metrics.windows) {
    json.beginObject();
    writeWindow(json, w);
    json.endObject();
  }
  json.endArray();

  json.key("contacts").beginArray();
  for (const auto& c : metrics.contacts) {
    json.beginObject()
        .member("name", c.name)
        .member("station", c.station)
        .member("race", c.race)
        .member("radial_clearance_m", c.radial_clearance_m)
        .member("touched", c.touched)
        .member("first_contact_time_s", c.first_contact_time_s)
        .member("impact_count", c.impact_count)
        .member("peak_normal_force_N", c.peak_normal_force_N)
        .member("peak_normal_force_time_s", c.peak_normal_force_time_s)
        .member("mean_normal_force_in_contact_N", c.mean_normal_force_in_contact_N)
        .member("median_impact_peak_N", c.median_impact_peak_N)
        .member("first_impact_peak_N", c.first_impact_peak_N)
        .member("peak_penetration_m", c.peak_penetration_m)
        .member("contact_fraction", c.contact_fraction)
        .member("last_impact_time_s", c.last_impact_time_s)
        .member("settled_since_s", c.settled_since_s)
        .member("friction_energy_J", c.friction_energy_J)
        .member("race_peak_spin_rad_s", c.race_peak_spin_rad_s)
        .member("race_final_spin_rad_s", c.race_final_spin_rad_s)
        .member("race_spin_up_time_s", c.race_spin_up_time_s)
        .member("final_surface_speed_ratio", c.final_surface_speed_ratio)
        .member("verdict", contactVerdict(c));
    json.key("windows").beginArray();
    for (const auto& w : c.windows) {
      json.beginObject();
      writeWindow(json, w.window);
      json.member("samples", w.sample_count)
          .member("contact_fraction", w.contact_fraction)
          .member("impact_count", w.impact_count)
          .member("peak_normal_force_N", w.peak_normal_force_N)
          .member("mean_normal_force_N", w.mean_normal_force_N)
          .member("peak_penetration_m", w.peak_penetration_m);
      writeWhirl(json, w.whirl);
      json.endObject();
    }
    json.endArray().endObject();
  }
  json.endArray();

  json.key("stations").beginArray();
  for (const auto& s : metrics.stations) {
    json.beginObject()
        .member("name", s.name)
        .member("contact", s.contact)
        .member("radial_clearance_m", s.radial_clearance_m)
        .member("max_radius_m", s.max_radius_m)
        .member("max_radius_over_clearance", s.max_radius_over_clearance)
        .member("max_relative_radius_over_clearance", s.max_relative_radius_over_clearance)
        .member("initial_spin_rad_s", s.initial_spin_rad_s)
        .member("final_spin_rad_s", s.final_spin_rad_s);
    json.key("windows").beginArray();
    for (const auto& w : s.windows) {
      json.beginObject();
      writeWindow(json, w.window);
      json.member("max_radius_m", w.max_radius_m)
          .member("max_radius_over_clearance", w.max_radius_over_clearance)
          .member("max_relative_radius_over_clearance", w.max_relative_radius_over_clearance)
          .member("rms_motion_m", w.rms_motion_m)
          .endObject();
    }
    json.endArray().endObject();
  }
  json.endArray();

  const auto& rotor = metrics.rotor;
  json.key("rotor").beginObject()
      .member("initial_spin_rad_s", rotor.initial_spin_rad_s)
      .member("spin_at_drop_rad_s", rotor.spin_at_drop_rad_s)
      .member("final_spin_rad_s", rotor.final_spin_rad_s)
      .member("speed_loss_rad_s", rotor.speed_loss_rad_s)
      .member("speed_loss_fraction", rotor.speed_loss_fraction)
      .endObject();

  json.key("final_state").beginObject();
  if (!trajectory.samples.empty()) {
    const auto& last = trajectory.samples.back();
    json.member("time_s", last.time_s);
    auto bodies = [&](const char* key, const std::vector<std::string>& names,
                      const std::vector<BodySample>& samples) {
      json.key(key).beginArray();
      for (std::size_t i = 0; i < samples.size() && i < names.size(); ++i)
        json.beginObject()
            .member("name", names[i])
            .member("x_m", samples[i].x_m)
            .member("y_m", samples[i].y_m)
            .member("spin_rad_s", samples[i].spin_rad_s)
            .endObject();
      json.endArray();
    };
    bodies("stations", trajectory.station_names, last.stations);
    bodies("races", trajectory.race_names, last.races);
  }
  json.endObject();
  json.endObject();
}

void printRunSummary(std::ostream& out, const ModelDescription& model,
                     const Trajectory& trajectory, const DropMetrics& metrics) {
  const auto& stats = trajectory.statistics;
  const double end = trajectory.samples.empty() ? 0.0 : trajectory.samples.back().time_s;
  out << (model.title.empty() ? model.source_file : model.title) << '\n';
  const std::string parameters = describeKeyParameters(model);
  if (!parameters.empty()) out << "  " << parameters << '\n';
  out << "  " << stats.engine << " (" << stats.integrator << ")"
      << format(": %.3g s simulated in %.2f s wall, %lld steps, %lld force evaluations\n", end,
                stats.wall_time_s, stats.steps_taken, stats.rhs_evaluations);
  const auto& rotor = metrics.rotor;
  // Without failures the reference is the start (see RotorSpeedMetrics).
  const char* reference = std::isnan(metrics.drop_time_s) ? "at the start" : "at the drop";
  out << format("  rotor spin %.0f rpm %s -> %.0f rpm at the end (loss %.0f rpm, %.2f %%)\n",
                rotor.spin_at_drop_rad_s * kRpmPerRadPerS, reference, rotor.final_spin_rad_s * kRpmPerRadPerS,
                rotor.speed_loss_rad_s * kRpmPerRadPerS, rotor.speed_loss_fraction * 100);
  for (const auto& s : metrics.stations) {
    if (s.contact.empty()) continue;
    out << format("  %s orbit: up to %.2f c from the housing centre, %.2f c from its ring\n",
                  s.name.c_str(), s.max_radius_over_clearance,
                  s.max_relative_radius_over_clearance);
  }
  for (const auto& c : metrics.contacts) out << "  " << contactVerdict(c) << '\n';
}

ResultsInfo readResultsInfo(const std::string& summary_json_path) {
  std::ifstream file(summary_json_path);
  if (!file)
    throw std::runtime_error(summary_json_path + ": cannot open (expected the summary.json "
                             "that 'rotordrop run --out DIR' writes)");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const JsonValue root = parseJson(buffer.str(), summary_json_path);
  try {
    if (!root.has("format") || root.at("format").asString() != kFormat)
      throw std::runtime_error(std::string("not a rotordrop summary (member \"format\" is not \"") +
                               kFormat + "\")");
    ResultsInfo info;
    info.title = root.at("title").asString();
    info.parameters = root.at("parameters").asString();
    const auto& run = root.at("run");
    info.engine = run.at("engine").asString();
    info.integrator = run.at("integrator").asString();
    info.end_time_s = run.at("end_time_s").asNumber();
    const auto& model = root.at("model");
    const auto& gravity = model.at("gravity_m_s2").asArray();
    if (gravity.size() < 2) throw std::runtime_error("model.gravity_m_s2 needs 3 numbers");
    info.gravity_x_m_s2 = gravity[0].asNumber();
    info.gravity_y_m_s2 = gravity[1].asNumber();
    info.drop_time_s = model.at("drop_time_s").asNumber();
    for (const auto& s : model.at("stations").asArray())
      info.station_names.push_back(s.at("name").asString());
    for (const auto& r : model.at("races").asArray())
      info.race_names.push_back(r.at("name").asString());
    for (const auto& c : model.at("contacts").asArray()) {
      ResultsInfo::Contact contact;
      contact.name = c.at("name").asString();
      contact.station = c.at("station").asString();
      contact.race = c.at("race").asString();
      contact.radial_clearance_m = c.at("radial_clearance_m").asNumber();
      contact.shaft_radius_m = c.at("shaft_radius_m").asNumber();
      info.contacts.push_back(contact);
    }
    return info;
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(summary_json_path + ": " + error.what());
  }
}

}  // namespace rotordrop
