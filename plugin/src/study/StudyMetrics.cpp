#include "rotordrop/study/StudyMetrics.h"

#include <stdexcept>

namespace rotordrop::study {

namespace {

std::string windowKey(std::string label) {
  for (char& c : label)
    if (c == ' ') c = '_';
  return label;
}

double floorFor(const std::string& unit, const std::string& field) {
  if (unit == "N") return 1.0;
  if (unit == "rad/s") return 0.5;
  if (unit == "s") return 1e-6;
  if (unit == "m") return 1e-9;
  if (unit == "J") return 1e-6;
  if (unit == "Hz") return 0.5;
  if (field == "impact_count" || field == "validity_warnings") return 0.0;
  return 0.005;  // fractions and ratios
}

}  // namespace

std::vector<MetricDefinition> availableMetrics(const ModelDescription& model) {
  std::vector<MetricDefinition> out;
  auto add = [&](const std::string& name, const std::string& field, const std::string& unit,
                 std::function<MetricValue(const DropMetrics&)> extract, bool categorical = false) {
    out.push_back({name, unit, categorical, categorical ? 0.0 : floorFor(unit, field), std::move(extract)});
  };
  auto num = [](double v) { return MetricValue{v, ""}; };
  using CM = ContactMetrics;
  struct ContactField {
    const char* field;
    const char* unit;
    double (*get)(const CM&);
  };
  static const ContactField contact_fields[] = {
      {"first_contact_time_s", "s", [](const CM& c) { return c.first_contact_time_s; }},
      {"impact_count", "", [](const CM& c) { return double(c.impact_count); }},
      {"peak_normal_force_N", "N", [](const CM& c) { return c.peak_normal_force_N; }},
      {"peak_normal_force_time_s", "s", [](const CM& c) { return c.peak_normal_force_time_s; }},
      {"mean_normal_force_in_contact_N", "N", [](const CM& c) { return c.mean_normal_force_in_contact_N; }},
      {"median_impact_peak_N", "N", [](const CM& c) { return c.median_impact_peak_N; }},
      {"first_impact_peak_N", "N", [](const CM& c) { return c.first_impact_peak_N; }},
      {"peak_penetration_m", "m", [](const CM& c) { return c.peak_penetration_m; }},
      {"peak_penetration_over_clearance", "", [](const CM& c) { return c.peak_penetration_m / c.radial_clearance_m; }},
      {"contact_fraction", "", [](const CM& c) { return c.contact_fraction; }},
      {"last_impact_time_s", "s", [](const CM& c) { return c.last_impact_time_s; }},
      {"settled_since_s", "s", [](const CM& c) { return c.settled_since_s; }},
      {"friction_energy_J", "J", [](const CM& c) { return c.friction_energy_J; }},
      {"race_peak_spin_rad_s", "rad/s", [](const CM& c) { return c.race_peak_spin_rad_s; }},
      {"race_final_spin_rad_s", "rad/s", [](const CM& c) { return c.race_final_spin_rad_s; }},
      {"race_spin_up_time_s", "s", [](const CM& c) { return c.race_spin_up_time_s; }},
      {"final_surface_speed_ratio", "", [](const CM& c) { return c.final_surface_speed_ratio; }},
  };
  using CW = ContactWindowMetrics;
  struct WindowField {
    const char* field;
    const char* unit;
    double (*get)(const CW&);
  };
  static const WindowField window_fields[] = {
      {"contact_fraction", "", [](const CW& w) { return w.contact_fraction; }},
      {"impact_count", "", [](const CW& w) { return double(w.impact_count); }},
      {"peak_normal_force_N", "N", [](const CW& w) { return w.peak_normal_force_N; }},
      {"mean_normal_force_N", "N", [](const CW& w) { return w.mean_normal_force_N; }},
      {"peak_penetration_m", "m", [](const CW& w) { return w.peak_penetration_m; }},
      {"whirl_frequency_Hz", "Hz", [](const CW& w) { return w.whirl.whirl_frequency_Hz; }},
      {"net_revolutions", "", [](const CW& w) { return w.whirl.net_revolutions; }},
  };
  const auto window_labels = possibleWindowLabels(model, model.simulation.end_time_s);
  for (std::size_t j = 0; j < model.ring_contacts.size(); ++j) {
    const std::string& c = model.ring_contacts[j].name;
    for (const auto& f : contact_fields) {
      auto get = f.get;
      add(c + "." + f.field, f.field, f.unit, [j, get](const DropMetrics& m) { return MetricValue{get(m.contacts.at(j)), ""}; });
    }
    for (const auto& label : window_labels) {
      const std::string prefix = c + "." + windowKey(label) + ".";
      // By label, not index: a point whose parameters move the failure keeps its names.
      auto window = [j, label](const DropMetrics& m) -> const CW* {
        for (const auto& cw : m.contacts.at(j).windows)
          if (cw.window.label == label) return &cw;
        return nullptr;
      };
      for (const auto& f : window_fields) {
        auto get = f.get;
        add(prefix + f.field, f.field, f.unit, [window, get](const DropMetrics& m) {
          const CW* cw = window(m);
          return cw ? MetricValue{get(*cw), ""} : MetricValue{};
        });
      }
      add(prefix + "whirl_class", "whirl_class", "", [window](const DropMetrics& m) {
        const CW* cw = window(m);
        return cw ? MetricValue{std::numeric_limits<double>::quiet_NaN(), motionKey(cw->whirl.motion)} : MetricValue{};
      }, true);
    }
  }
  for (std::size_t i = 0; i < model.stations.size(); ++i) {
    const std::string& s = model.stations[i].name;
    add(s + ".max_radius_over_clearance", "", "",
        [i](const DropMetrics& m) { return MetricValue{m.stations.at(i).max_radius_over_clearance, ""}; });
    add(s + ".max_relative_radius_over_clearance", "", "",
        [i](const DropMetrics& m) { return MetricValue{m.stations.at(i).max_relative_radius_over_clearance, ""}; });
  }
  add("rotor.final_spin_rad_s", "", "rad/s", [num](const DropMetrics& m) { return num(m.rotor.final_spin_rad_s); });
  add("rotor.speed_loss_rad_s", "", "rad/s", [num](const DropMetrics& m) { return num(m.rotor.speed_loss_rad_s); });
  add("rotor.speed_loss_fraction", "", "", [num](const DropMetrics& m) { return num(m.rotor.speed_loss_fraction); });
  add("validity_warnings", "validity_warnings", "",
      [num](const DropMetrics& m) { return num(static_cast<double>(m.warnings.size())); });
  return out;
}

std::vector<MetricDefinition> selectMetrics(const ModelDescription& model, const std::vector<std::string>& names) {
  const auto all = availableMetrics(model);
  std::vector<MetricDefinition> out;
  for (const auto& name : names) {
    bool found = false;
    for (const auto& d : all)
      if (d.name == name) {
        out.push_back(d);
        found = true;
        break;
      }
    if (found) continue;
    const std::string element = name.substr(0, name.find('.'));
    std::string offered;
    for (const auto& d : all)
      if (d.name.compare(0, element.size() + 1, element + ".") == 0) offered += "\n  " + d.name;
    if (offered.empty()) {
      std::string elements;
      for (const auto& c : model.ring_contacts) elements += " " + c.name;
      for (const auto& s : model.stations) elements += " " + s.name;
      throw std::invalid_argument("unknown metric '" + name + "': the model has no contact or station '" + element +
                                  "' (it has:" + elements + " rotor validity_warnings; docs/study-format.md)");
    }
    throw std::invalid_argument("unknown metric '" + name + "'; for '" + element + "' the model offers:" + offered);
  }
  return out;
}

}  // namespace rotordrop::study
