#include "rotordrop/analysis/ValidityGuards.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>

namespace rotordrop {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string micrometres(double metres) { return format(metres * 1e6) + " um"; }

}  // namespace

std::vector<ValidityWarning> checkValidity(const ModelDescription& model,
                                           const Trajectory& trajectory,
                                           const StepHistory& history,
                                           const DropMetrics& metrics) {
  const ValidityLimits& limits = metrics.settings.validity;
  std::vector<ValidityWarning> warnings;

  for (const auto& contact : metrics.contacts) {
    const double limit_m = limits.max_penetration_fraction * contact.radial_clearance_m;
    if (contact.peak_penetration_m > limit_m) {
      double time_s = kNaN;
      for (std::size_t c = 0; c < model.ring_contacts.size(); ++c)
        if (model.ring_contacts[c].name == contact.name)
          time_s = history.contacts[c].max_penetration_time_s;
      warnings.push_back(
          {"penetration_beyond_limit", contact.name, time_s,
           "penetration " + micrometres(contact.peak_penetration_m) + " is " +
               format(contact.peak_penetration_m / contact.radial_clearance_m) +
               " of the clearance " + micrometres(contact.radial_clearance_m) +
               " (limit " + format(limits.max_penetration_fraction) +
               "): the contact law is far outside its range; check the contact stiffness, "
               "simulation.accuracy, or a backward whirl the model cannot bound"});
    }
  }

  // Races and stations against the clearance of the contact they sit in
  // (the smallest, where a station has several).
  for (std::size_t r = 0; r < model.races.size(); ++r) {
    double clearance_m = kNaN;
    for (const auto& contact : model.ring_contacts)
      if (contact.race == model.races[r].name &&
          !(contact.radial_clearance_m >= clearance_m))
        clearance_m = contact.radial_clearance_m;
    if (std::isnan(clearance_m)) continue;
    const double radius_m = history.races[r].max_radius_m;
    const double time_s = history.races[r].max_radius_time_s;
    if (radius_m > limits.max_race_displacement_fraction * clearance_m)
      warnings.push_back({"race_beyond_support_range", model.races[r].name, time_s,
                          "the race moved " + micrometres(radius_m) + " = " +
                              format(radius_m / clearance_m) +
                              " clearances from the housing centre (limit " +
                              format(limits.max_race_displacement_fraction) +
                              "): no housing allows that on a linear support"});
  }
  for (const auto& station : metrics.stations) {
    if (std::isnan(station.radial_clearance_m)) continue;
    if (station.max_radius_over_clearance > limits.max_station_radius_fraction) {
      const int index = model.stationIndex(station.name);
      const double time_s = index >= 0 ? history.stations[index].max_radius_time_s : kNaN;
      warnings.push_back({"station_beyond_range", station.name, time_s,
                          "the shaft moved " + micrometres(station.max_radius_m) + " = " +
                              format(station.max_radius_over_clearance) +
                              " clearances from the housing centre (limit " +
                              format(limits.max_station_radius_fraction) + ")"});
    }
  }

  const EnergyBalance& energy = history.energy;
  if (history.recorded && energy.available && energy.absolute_power_integral_J > 0) {
    const double fraction = std::abs(energy.residual_J()) / energy.absolute_power_integral_J;
    if (!(fraction <= limits.max_energy_residual_fraction))
      warnings.push_back(
          {"energy_balance_residual", "", kNaN,
           "kinetic energy gained minus work of the applied forces is " +
               format(energy.residual_J()) + " J, " + format(100 * fraction) +
               " % of the " + format(energy.absolute_power_integral_J) +
               " J exchanged (limit " + format(100 * limits.max_energy_residual_fraction) +
               " %): the integration is not accurate; lower simulation.accuracy or "
               "simulation.step"});
  }

  std::map<std::string, std::string> chain_of_station;
  for (const auto& shaft : model.shaft_couplings)
    for (const auto& station : shaft.stations) {
      const auto [it, inserted] = chain_of_station.emplace(station, shaft.name);
      if (!inserted && it->second != shaft.name)
        warnings.push_back({"shaft_chains_meet", station, kNaN,
                            "station " + station + " is in <shaft> '" + it->second +
                                "' and in <shaft> '" + shaft.name +
                                "': no bending stiffness couples the two, the shaft has a "
                                "hinge there; list the stations in one <shaft>"});
    }

  double shortest_impact_s = std::numeric_limits<double>::infinity();
  std::string shortest_contact;
  const double threshold_N = metrics.settings.whirl.contact_force_threshold_N;
  for (std::size_t c = 0; c < history.contacts.size() && history.recorded; ++c)
    for (const auto& episode : history.contacts[c].episodes)
      if (episode.peak_normal_force_N > threshold_N && !std::isnan(episode.release_s) &&
          episode.release_s - episode.onset_s < shortest_impact_s) {
        shortest_impact_s = episode.release_s - episode.onset_s;
        shortest_contact = model.ring_contacts[c].name;
      }
  if (std::isfinite(shortest_impact_s) &&
      model.simulation.output_interval_s > shortest_impact_s)
    warnings.push_back({"impacts_between_samples", shortest_contact, kNaN,
                        "the shortest impact lasts " + format(shortest_impact_s * 1e3) +
                            " ms, less than simulation.output_interval = " +
                            format(model.simulation.output_interval_s * 1e3) +
                            " ms: trajectory.csv and the figures do not resolve it (the "
                            "metrics do, from every step)"});

  const double end_s = trajectory.samples.empty() ? model.simulation.end_time_s
                                                  : trajectory.samples.back().time_s;
  for (const auto& failure : model.failures)
    if (failure.time_s >= end_s) {
      std::string elements;
      for (const auto& element : failure.elements) elements += (elements.empty() ? "" : " ") + element;
      warnings.push_back({"failure_after_end", elements, failure.time_s,
                          "the failure at " + format(failure.time_s) + " s of " + elements +
                              " is not before the end time " + format(end_s) +
                              " s and never acts"});
    }
  return warnings;
}

}  // namespace rotordrop
