#include "rotordrop/analysis/DropMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rotordrop/analysis/ValidityGuards.h"
#include "rotordrop/trajectory/StepHistoryRecorder.h"

namespace rotordrop {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Length of the "drop" window after the first failure: the paper's figures
// show the first impacts within about 0.1 s and the settled motion after.
constexpr double kDropWindowLength_s = 0.1;

const char* const kBeforeDrop = "before drop";
const char* const kDrop = "drop";
const char* const kAfterDrop = "after drop";

void checkNames(const std::vector<std::string>& expected,
                const std::vector<std::string>& actual, const char* what) {
  if (expected.size() != actual.size())
    throw std::invalid_argument(std::string("trajectory has ") + std::to_string(actual.size()) +
                                " " + what + "s, the model " + std::to_string(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (expected[i] != actual[i])
      throw std::invalid_argument(std::string("trajectory ") + what + " " + std::to_string(i) +
                                  " is '" + actual[i] + "', the model's is '" + expected[i] + "'");
}

// Windows are half-open, [start, end), so a sample on a shared boundary (the
// failure time) belongs to the later window only; a window reaching the end
// of the run keeps the last sample.
bool inWindow(double time_s, const TimeWindow& window, double run_end_s) {
  return time_s >= window.start_s &&
         (time_s < window.end_s || (time_s == window.end_s && window.end_s >= run_end_s));
}

// Shaft centre minus ring centre (the housing centre line for a fixed ring).
void relativePosition(const TrajectorySample& sample, int station, int race, double& x,
                      double& y) {
  x = sample.stations[station].x_m;
  y = sample.stations[station].y_m;
  if (race >= 0) {
    x -= sample.races[race].x_m;
    y -= sample.races[race].y_m;
  }
}

double rotorSpin(const ModelDescription& model, const TrajectorySample& sample) {
  double weighted = 0, total = 0;
  for (std::size_t i = 0; i < model.stations.size(); ++i) {
    const double inertia = model.stations[i].polar_inertia_kg_m2;
    weighted += inertia * sample.stations[i].spin_rad_s;
    total += inertia;
  }
  if (total > 0) return weighted / total;
  // No inertia given: plain mean.
  double sum = 0;
  for (const auto& station : sample.stations) sum += station.spin_rad_s;
  return sample.stations.empty() ? 0.0 : sum / static_cast<double>(sample.stations.size());
}

// Spin at the last sample at or before time_s (the first sample if none).
double rotorSpinAt(const ModelDescription& model, const Trajectory& trajectory, double time_s) {
  const TrajectorySample* chosen = &trajectory.samples.front();
  for (const auto& sample : trajectory.samples) {
    if (sample.time_s > time_s) break;
    chosen = &sample;
  }
  return rotorSpin(model, *chosen);
}

// The contact episodes that count as impacts: those whose peak force
// exceeds the contact threshold (a graze below it is solver-level touching).
std::vector<const ContactEpisode*> impactsOf(const ContactStepHistory& history, double threshold_N) {
  std::vector<const ContactEpisode*> impacts;
  for (const auto& episode : history.episodes)
    if (episode.peak_normal_force_N > threshold_N) impacts.push_back(&episode);
  return impacts;
}

// Episode end for overlap arithmetic: an open episode lasts to the run's end.
double episodeEnd(const ContactEpisode& episode, double run_end_s) {
  return std::isnan(episode.release_s) ? run_end_s : episode.release_s;
}

ContactMetrics contactMetrics(const ModelDescription& model, const Trajectory& trajectory,
                              const StepHistory& history, std::size_t index,
                              const std::vector<TimeWindow>& windows,
                              const MetricsSettings& settings) {
  const auto& description = model.ring_contacts[index];
  const int station = model.stationIndex(description.station);
  const int race = description.race.empty() ? -1 : model.raceIndex(description.race);
  if (station < 0)
    throw std::invalid_argument("contact '" + description.name + "' names unknown station '" +
                                description.station + "'");
  const double threshold = settings.whirl.contact_force_threshold_N;
  const auto& samples = trajectory.samples;
  const double run_start_s = samples.front().time_s, run_end_s = samples.back().time_s;
  const ContactStepHistory& steps = history.contacts[index];
  const std::vector<const ContactEpisode*> impacts = impactsOf(steps, threshold);

  ContactMetrics metrics;
  metrics.name = description.name;
  metrics.station = description.station;
  metrics.race = description.race;
  metrics.radial_clearance_m = description.radial_clearance_m;
  metrics.shaft_radius_m = model.stations[station].shaft_radius_m;
  metrics.first_contact_time_s = kNaN;
  metrics.peak_normal_force_time_s = kNaN;
  metrics.last_impact_time_s = kNaN;
  metrics.settled_since_s = kNaN;

  // Events and extremes: from the step history.
  metrics.touched = !impacts.empty();
  metrics.impact_count = static_cast<int>(impacts.size());
  metrics.peak_penetration_m = steps.max_penetration_m;
  for (const auto& episode : steps.episodes)
    metrics.peak_penetration_m = std::max(metrics.peak_penetration_m, episode.peak_penetration_m);
  metrics.friction_energy_J = steps.friction_energy_J;
  double contact_time_s = 0;
  std::vector<double> episode_peaks;
  for (const ContactEpisode* episode : impacts) {
    if (episode->peak_normal_force_N > metrics.peak_normal_force_N) {
      metrics.peak_normal_force_N = episode->peak_normal_force_N;
      metrics.peak_normal_force_time_s = episode->peak_normal_force_time_s;
    }
    episode_peaks.push_back(episode->peak_normal_force_N);
    contact_time_s += episodeEnd(*episode, run_end_s) - episode->onset_s;
  }
  if (metrics.touched) {
    metrics.first_contact_time_s = impacts.front()->onset_s;
    metrics.last_impact_time_s = impacts.back()->onset_s;
    if (std::isnan(impacts.back()->release_s)) metrics.settled_since_s = impacts.back()->onset_s;
    metrics.first_impact_peak_N = episode_peaks.front();
    std::sort(episode_peaks.begin(), episode_peaks.end());
    const std::size_t n = episode_peaks.size();
    metrics.median_impact_peak_N =
        n % 2 ? episode_peaks[n / 2] : 0.5 * (episode_peaks[n / 2 - 1] + episode_peaks[n / 2]);
  }
  const double run_length_s = run_end_s - run_start_s;
  metrics.contact_fraction = run_length_s > 0 ? contact_time_s / run_length_s
                                              : (metrics.touched ? 1.0 : 0.0);

  // Averages: from the samples.
  double contact_force_sum = 0;
  std::size_t contact_samples = 0;
  for (const auto& sample : samples) {
    const double force = sample.contacts[index].normal_force_N;
    if (force > threshold) {
      ++contact_samples;
      contact_force_sum += force;
    }
  }
  metrics.mean_normal_force_in_contact_N =
      contact_samples ? contact_force_sum / static_cast<double>(contact_samples) : 0.0;

  // Race spin-up.
  if (race < 0) {
    metrics.race_peak_spin_rad_s = kNaN;
    metrics.race_final_spin_rad_s = kNaN;
    metrics.race_spin_up_time_s = kNaN;
    metrics.final_surface_speed_ratio = kNaN;
  } else {
    for (const auto& sample : samples)
      if (std::abs(sample.races[race].spin_rad_s) > std::abs(metrics.race_peak_spin_rad_s))
        metrics.race_peak_spin_rad_s = sample.races[race].spin_rad_s;
    const auto& last = samples.back();
    metrics.race_final_spin_rad_s = last.races[race].spin_rad_s;
    metrics.race_spin_up_time_s = kNaN;
    if (metrics.touched && metrics.race_peak_spin_rad_s != 0) {
      const double target = settings.spin_up_fraction * std::abs(metrics.race_peak_spin_rad_s);
      for (const auto& sample : samples)
        if (sample.time_s >= metrics.first_contact_time_s &&
            std::abs(sample.races[race].spin_rad_s) >= target) {
          metrics.race_spin_up_time_s = sample.time_s - metrics.first_contact_time_s;
          break;
        }
    }
    const double shaft_surface = last.stations[station].spin_rad_s * metrics.shaft_radius_m;
    const double race_surface = last.races[race].spin_rad_s *
                                (metrics.shaft_radius_m + metrics.radial_clearance_m);
    metrics.final_surface_speed_ratio = shaft_surface != 0 ? race_surface / shaft_surface : kNaN;
  }

  const double gx = model.gravity_m_s2[0], gy = model.gravity_m_s2[1];
  for (const auto& window : windows) {
    ContactWindowMetrics w;
    w.window = window;
    w.peak_penetration_m = -std::numeric_limits<double>::infinity();
    // Impacts that start in the window, and the time in contact, from the
    // episodes; an episode's peak counts where it happens.
    double contact_time_s = 0;
    std::vector<const ContactEpisode*> straddling;  // overlap the window, peak outside it
    for (const ContactEpisode* episode : impacts) {
      const double from = std::max(episode->onset_s, window.start_s);
      const double to = std::min(episodeEnd(*episode, run_end_s), window.end_s);
      if (inWindow(episode->onset_s, window, run_end_s)) ++w.impact_count;
      if (!(to > from) && !inWindow(episode->onset_s, window, run_end_s)) continue;
      contact_time_s += std::max(0.0, to - from);
      if (inWindow(episode->peak_normal_force_time_s, window, run_end_s))
        w.peak_normal_force_N = std::max(w.peak_normal_force_N, episode->peak_normal_force_N);
      else
        straddling.push_back(episode);
      if (inWindow(episode->peak_penetration_time_s, window, run_end_s))
        w.peak_penetration_m = std::max(w.peak_penetration_m, episode->peak_penetration_m);
    }
    std::vector<RelativeOrbitSample> orbit;
    double force_integral = 0;
    const TrajectorySample* previous = nullptr;
    for (const auto& sample : samples) {
      if (!inWindow(sample.time_s, window, run_end_s)) continue;
      const auto& contact = sample.contacts[index];
      ++w.sample_count;
      // The part of a straddling episode inside the window, and the gap
      // when nothing touches, are known at the samples only.
      for (const ContactEpisode* episode : straddling)
        if (sample.time_s >= episode->onset_s && sample.time_s <= episodeEnd(*episode, run_end_s))
          w.peak_normal_force_N = std::max(w.peak_normal_force_N, contact.normal_force_N);
      w.peak_penetration_m = std::max(w.peak_penetration_m, contact.penetration_m);
      if (previous)
        force_integral += 0.5 * (sample.time_s - previous->time_s) *
                          (contact.normal_force_N + previous->contacts[index].normal_force_N);
      previous = &sample;
      RelativeOrbitSample point;
      point.time_s = sample.time_s;
      relativePosition(sample, station, race, point.x_m, point.y_m);
      point.normal_force_N = contact.normal_force_N;
      point.shaft_spin_rad_s = sample.stations[station].spin_rad_s;
      orbit.push_back(point);
    }
    if (w.sample_count == 0 && !std::isfinite(w.peak_penetration_m)) w.peak_penetration_m = kNaN;
    const double window_length_s = window.end_s - window.start_s;
    w.contact_fraction = window_length_s > 0 ? std::min(1.0, contact_time_s / window_length_s) : 0.0;
    const double duration = orbit.size() > 1 ? orbit.back().time_s - orbit.front().time_s : 0.0;
    w.mean_normal_force_N = duration > 0 ? force_integral / duration
                                         : (orbit.empty() ? 0.0 : orbit.front().normal_force_N);
    w.whirl = classifyContactMotion(orbit, description.radial_clearance_m, gx, gy, settings.whirl);
    metrics.windows.push_back(w);
  }
  return metrics;
}

StationMetrics stationMetrics(const ModelDescription& model, const Trajectory& trajectory,
                              const StepHistory& history, std::size_t index,
                              const std::vector<TimeWindow>& windows,
                              const std::vector<ContactMetrics>& contacts) {
  StationMetrics metrics;
  metrics.name = model.stations[index].name;
  metrics.radial_clearance_m = kNaN;
  int race = -1;
  for (const auto& contact : model.ring_contacts) {
    if (contact.station != metrics.name) continue;
    if (metrics.contact.empty() || contact.radial_clearance_m < metrics.radial_clearance_m) {
      metrics.contact = contact.name;
      metrics.radial_clearance_m = contact.radial_clearance_m;
      race = contact.race.empty() ? -1 : model.raceIndex(contact.race);
    }
  }
  const auto& samples = trajectory.samples;
  metrics.initial_spin_rad_s = samples.front().stations[index].spin_rad_s;
  metrics.final_spin_rad_s = samples.back().stations[index].spin_rad_s;

  auto extent = [&](const TimeWindow* window, double& max_radius, double& ratio,
                    double& relative_ratio, double* rms_motion) {
    max_radius = 0;
    double max_relative = 0;
    double sum_x = 0, sum_y = 0, sum_squares = 0;
    std::size_t count = 0;
    for (const auto& sample : samples) {
      if (window && !inWindow(sample.time_s, *window, samples.back().time_s)) continue;
      const auto& body = sample.stations[index];
      max_radius = std::max(max_radius, std::hypot(body.x_m, body.y_m));
      sum_x += body.x_m;
      sum_y += body.y_m;
      sum_squares += body.x_m * body.x_m + body.y_m * body.y_m;
      ++count;
      double x, y;
      relativePosition(sample, static_cast<int>(index), race, x, y);
      max_relative = std::max(max_relative, std::hypot(x, y));
    }
    ratio = max_radius / metrics.radial_clearance_m;  // NaN without a contact
    relative_ratio = max_relative / metrics.radial_clearance_m;
    if (rms_motion) {
      // Mean square distance from the mean: E|r|^2 - |E r|^2.
      const double n = static_cast<double>(count);
      *rms_motion = count ? std::sqrt(std::max(
                                0.0, sum_squares / n - (sum_x * sum_x + sum_y * sum_y) / (n * n)))
                          : kNaN;
    }
  };
  extent(nullptr, metrics.max_radius_m, metrics.max_radius_over_clearance,
         metrics.max_relative_radius_over_clearance, nullptr);
  // Over the whole run the extremes between samples are known from the steps:
  // the distance from the ring centre is the clearance plus the penetration.
  metrics.max_radius_m = std::max(metrics.max_radius_m, history.stations[index].max_radius_m);
  metrics.max_radius_over_clearance = metrics.max_radius_m / metrics.radial_clearance_m;
  if (history.recorded)
    for (const auto& contact : contacts)
      if (contact.name == metrics.contact)
        metrics.max_relative_radius_over_clearance =
            std::max(metrics.max_relative_radius_over_clearance,
                     1.0 + contact.peak_penetration_m / metrics.radial_clearance_m);
  for (const auto& window : windows) {
    StationWindowMetrics w;
    w.window = window;
    extent(&window, w.max_radius_m, w.max_radius_over_clearance,
           w.max_relative_radius_over_clearance, &w.rms_motion_m);
    metrics.windows.push_back(w);
  }
  return metrics;
}

}  // namespace

double firstScheduledFailureTime(const ModelDescription& model) {
  double earliest = kNaN;
  for (const auto& failure : model.failures)
    if (!failure.triggered() && (std::isnan(earliest) || failure.time_s < earliest))
      earliest = failure.time_s;
  return earliest;
}

std::vector<TimeWindow> defaultTimeWindows(double drop_time_s, double end_time_s) {
  if (std::isnan(drop_time_s) || drop_time_s >= end_time_s) return {{"whole run", 0.0, end_time_s}};
  std::vector<TimeWindow> windows;
  if (drop_time_s > 0) windows.push_back({kBeforeDrop, 0.0, drop_time_s});
  const double drop_end = std::min(end_time_s, drop_time_s + kDropWindowLength_s);
  windows.push_back({kDrop, drop_time_s, drop_end});
  if (drop_end < end_time_s) windows.push_back({kAfterDrop, drop_end, end_time_s});
  return windows;
}

std::vector<TimeWindow> defaultTimeWindows(const ModelDescription& model, double end_time_s) {
  return defaultTimeWindows(firstScheduledFailureTime(model), end_time_s);
}

std::vector<std::string> possibleWindowLabels(const ModelDescription& model, double end_time_s) {
  const bool any_triggered = std::any_of(model.failures.begin(), model.failures.end(),
                                         [](const FailureEvent& f) { return f.triggered(); });
  std::vector<std::string> labels;
  for (const auto& window : defaultTimeWindows(model, end_time_s)) labels.push_back(window.label);
  // A trigger may fire (before a scheduled failure, or with none) or not.
  if (any_triggered) labels = {kBeforeDrop, kDrop, kAfterDrop};
  return labels;
}

double dropTime(const ModelDescription& model, const Trajectory& trajectory) {
  const double end_s = trajectory.samples.empty() ? kNaN : trajectory.samples.back().time_s;
  double earliest = kNaN;
  if (trajectory.failures.empty()) {
    earliest = firstScheduledFailureTime(model);
  } else {
    for (const auto& record : trajectory.failures)
      if (std::isnan(earliest) || record.time_s < earliest) earliest = record.time_s;
  }
  // A failure at or after the end never acts: no drop (and a warning).
  return earliest < end_s ? earliest : kNaN;
}

int countContactEpisodes(const std::vector<double>& normal_force_N, double threshold_N) {
  int episodes = 0;
  bool previous = false;
  for (const double force : normal_force_N) {
    const bool now = force > threshold_N;
    if (now && !previous) ++episodes;
    previous = now;
  }
  return episodes;
}

DropMetrics computeDropMetrics(const ModelDescription& model, const Trajectory& trajectory,
                               const std::vector<TimeWindow>& windows,
                               const MetricsSettings& settings) {
  std::vector<std::string> names;
  for (const auto& s : model.stations) names.push_back(s.name);
  checkNames(names, trajectory.station_names, "station");
  names.clear();
  for (const auto& r : model.races) names.push_back(r.name);
  checkNames(names, trajectory.race_names, "race");
  names.clear();
  for (const auto& c : model.ring_contacts) names.push_back(c.name);
  checkNames(names, trajectory.contact_names, "contact");
  if (trajectory.samples.empty()) throw std::invalid_argument("trajectory has no samples");
  for (const auto& sample : trajectory.samples)
    if (sample.stations.size() != model.stations.size() ||
        sample.races.size() != model.races.size() ||
        sample.contacts.size() != model.ring_contacts.size())
      throw std::invalid_argument("trajectory sample at t = " + std::to_string(sample.time_s) +
                                  " s does not have one entry per station, race and contact");

  // A trajectory made without an engine (read back, or by hand) gets its
  // history from the samples, so every metric has one definition.
  const StepHistory history = trajectory.step_history.recorded
                                  ? trajectory.step_history
                                  : StepHistoryRecorder::fromSamples(trajectory);
  DropMetrics metrics;
  metrics.settings = settings;
  metrics.drop_time_s = dropTime(model, trajectory);
  metrics.windows = windows.empty()
                        ? defaultTimeWindows(metrics.drop_time_s, trajectory.samples.back().time_s)
                        : windows;
  for (std::size_t c = 0; c < model.ring_contacts.size(); ++c)
    metrics.contacts.push_back(
        contactMetrics(model, trajectory, history, c, metrics.windows, settings));
  for (std::size_t s = 0; s < model.stations.size(); ++s)
    metrics.stations.push_back(stationMetrics(model, trajectory, history, s, metrics.windows, metrics.contacts));

  auto& rotor = metrics.rotor;
  rotor.initial_spin_rad_s = rotorSpin(model, trajectory.samples.front());
  rotor.spin_at_drop_rad_s = std::isnan(metrics.drop_time_s)
                                 ? rotor.initial_spin_rad_s
                                 : rotorSpinAt(model, trajectory, metrics.drop_time_s);
  rotor.final_spin_rad_s = rotorSpin(model, trajectory.samples.back());
  rotor.speed_loss_rad_s = rotor.spin_at_drop_rad_s - rotor.final_spin_rad_s;
  rotor.speed_loss_fraction =
      rotor.spin_at_drop_rad_s != 0 ? rotor.speed_loss_rad_s / rotor.spin_at_drop_rad_s : kNaN;
  metrics.warnings = checkValidity(model, trajectory, history, metrics);
  return metrics;
}

}  // namespace rotordrop
