#include "rotordrop/trajectory/StepHistoryRecorder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotordrop {
namespace {

// Vertex of the parabola through three points (t0 < t1 < t2) whose middle
// value is the largest: the maximum of a smooth history between step ends.
// Returns false when the points do not bracket a maximum.
bool parabolicMaximum(const double t[3], const double v[3], double& t_peak, double& v_peak) {
  const double d01 = (v[1] - v[0]) / (t[1] - t[0]);
  const double d12 = (v[2] - v[1]) / (t[2] - t[1]);
  const double curvature = (d12 - d01) / (t[2] - t[0]);  // half the second derivative
  if (!(curvature < 0)) return false;
  // Newton form v(t) = v0 + d01 (t - t0) + curvature (t - t0)(t - t1); v' = 0 at:
  const double vertex = 0.5 * (t[0] + t[1]) - d01 / (2 * curvature);
  if (!(vertex >= t[0] && vertex <= t[2])) return false;
  t_peak = vertex;
  v_peak = v[0] + d01 * (vertex - t[0]) + curvature * (vertex - t[0]) * (vertex - t[1]);
  return std::isfinite(v_peak);
}

// Whether std::hypot(x, y) is certainly not above radius, told from the sum
// of squares without calling it (the recorded maximum is always hypot's,
// bit for bit; most steps set no new maximum). The squares and their sum
// are within a few ulps of exact, hypot within one ulp, so a margin of 1e-9
// relative covers every rounding; radii whose square could underflow or
// overflow (or NaN) are left to hypot.
bool certainlyWithin(double x, double y, double radius) {
  const double squared_radius = radius * radius;
  if (!(squared_radius > 1e-280 && squared_radius < 1e280)) return false;
  return x * x + y * y < squared_radius * (1 - 1e-9);
}

}  // namespace

bool StepHistoryRecorder::isTouching(const ContactSample& contact) {
  // Every normal law pushes only while the surfaces overlap; a force without
  // overlap can only come from a hand-made history, and counts too.
  return contact.penetration_m > 0 || contact.normal_force_N > 0;
}

StepHistoryRecorder::StepHistoryRecorder(std::size_t station_count, std::size_t race_count,
                                         std::size_t contact_count)
    : tracks_(contact_count) {
  history_.recorded = true;
  history_.contacts.resize(contact_count);
  history_.stations.resize(station_count);
  history_.races.resize(race_count);
}

void StepHistoryRecorder::open(std::size_t c, double time_s) {
  ContactEpisode episode;
  episode.onset_s = time_s;
  episode.peak_normal_force_time_s = time_s;
  episode.peak_penetration_time_s = time_s;
  history_.contacts[c].episodes.push_back(episode);
  tracks_[c].in_contact = true;
  tracks_[c].points_in_episode = 0;
}

void StepHistoryRecorder::close(std::size_t c, double time_s) {
  history_.contacts[c].episodes.back().release_s = time_s;
  tracks_[c].in_contact = false;
  tracks_[c].points_in_episode = 0;
}

void StepHistoryRecorder::observeInContact(std::size_t c, double time_s, double force_N,
                                           double penetration_m) {
  ContactTrack& track = tracks_[c];
  ContactEpisode& episode = history_.contacts[c].episodes.back();
  auto raise = [](double value, double time, double& peak, double& peak_time) {
    if (value > peak) {
      peak = value;
      peak_time = time;
    }
  };
  raise(force_N, time_s, episode.peak_normal_force_N, episode.peak_normal_force_time_s);
  raise(penetration_m, time_s, episode.peak_penetration_m, episode.peak_penetration_time_s);
  // A maximum between step ends: the middle of the last three points is the
  // largest. The parabola's vertex estimates the true peak to third order in
  // the step, where the step-end value alone is off to second order.
  if (track.points_in_episode >= 2) {
    const double t[3] = {track.t[0], track.t[1], time_s};
    const double f[3] = {track.force[0], track.force[1], force_N};
    const double p[3] = {track.penetration[0], track.penetration[1], penetration_m};
    double t_peak, v_peak;
    if (f[1] >= f[0] && f[1] >= f[2] && parabolicMaximum(t, f, t_peak, v_peak))
      raise(v_peak, t_peak, episode.peak_normal_force_N, episode.peak_normal_force_time_s);
    if (p[1] >= p[0] && p[1] >= p[2] && parabolicMaximum(t, p, t_peak, v_peak))
      raise(v_peak, t_peak, episode.peak_penetration_m, episode.peak_penetration_time_s);
  }
  track.t[0] = track.t[1];
  track.force[0] = track.force[1];
  track.penetration[0] = track.penetration[1];
  track.t[1] = time_s;
  track.force[1] = force_N;
  track.penetration[1] = penetration_m;
  track.points_in_episode = std::min(track.points_in_episode + 1, 2);
}

void StepHistoryRecorder::observeExtremes(const TrajectorySample& sample) {
  for (std::size_t c = 0; c < sample.contacts.size(); ++c) {
    ContactStepHistory& contact = history_.contacts[c];
    if (sample.contacts[c].penetration_m > contact.max_penetration_m) {
      contact.max_penetration_m = sample.contacts[c].penetration_m;
      contact.max_penetration_time_s = sample.time_s;
    }
  }
  auto extend = [&](const std::vector<BodySample>& bodies, std::vector<BodyStepHistory>& out) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (certainlyWithin(bodies[b].x_m, bodies[b].y_m, out[b].max_radius_m)) continue;
      const double radius = std::hypot(bodies[b].x_m, bodies[b].y_m);
      if (radius > out[b].max_radius_m) {
        out[b].max_radius_m = radius;
        out[b].max_radius_time_s = sample.time_s;
      }
    }
  };
  extend(sample.stations, history_.stations);
  extend(sample.races, history_.races);
}

double StepHistoryRecorder::locateCrossing(std::size_t c, double t_low, double t_high,
                                           bool touching_at_high,
                                           const StepInterpolant& interpolant,
                                           const ContactPenetrationProbe& penetration) const {
  // With an engine's normal law the force is zero unless the surfaces
  // overlap, so the penetration alone says what isTouching says.
  auto touchingAt = [&](double t) {
    return penetration ? penetration(c, t) > 0 : isTouching(interpolant(t).contacts[c]);
  };
  // Bisection on "touching": robust whatever the interpolant (a step's dense
  // output, or sample-and-hold between samples); a 1e-4 s step needs about
  // 17 halvings to reach the tolerance, paid only at onsets and releases.
  while (t_high - t_low > kLocationTolerance_s) {
    const double t = 0.5 * (t_low + t_high);
    if (!(t > t_low && t < t_high)) break;  // rounding: the bracket cannot shrink
    if (touchingAt(t) == touching_at_high)
      t_high = t;
    else
      t_low = t;
  }
  return t_high;  // the first time known to be on the new side
}

std::vector<OutputChannel> StepHistoryRecorder::trackEnergies(
    const std::vector<OutputChannel>& channels) {
  if (started_) throw std::logic_error("step history: trackEnergies() after restart()");
  std::vector<OutputChannel> energies;
  static const std::string kPower = "power", kSuffix = "_power";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const OutputChannel& channel = channels[i];
    if (channel.unit != "W") continue;
    std::string quantity = channel.quantity;
    if (quantity == kPower)
      quantity = "energy";
    else if (quantity.size() > kSuffix.size() &&
             quantity.compare(quantity.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
      quantity = quantity.substr(0, quantity.size() - kSuffix.size()) + "_energy";
    else
      quantity += "_energy";
    power_channels_.push_back(i);
    energies.push_back({channel.owner, quantity, "J"});
    history_.channel_energies.push_back({channel.owner, quantity, 0.0});
  }
  power_W_.assign(power_channels_.size(), 0.0);
  history_.channels.assign(channels.size(), ChannelStepRecord{});
  channel_values_.assign(channels.size(), 0.0);
  return energies;
}

void StepHistoryRecorder::appendEnergies(TrajectorySample& sample,
                                         const StepInterpolant& interpolant) const {
  if (power_channels_.empty()) return;
  const double dt = started_ ? sample.time_s - previous_time_s_ : 0.0;
  TrajectorySample middle;
  if (dt > 0) middle = interpolant(previous_time_s_ + 0.5 * dt);
  for (std::size_t e = 0; e < power_channels_.size(); ++e) {
    double energy_J = started_ ? history_.channel_energies[e].energy_J : 0.0;
    const std::size_t i = power_channels_[e];
    if (dt > 0)
      energy_J += dt / 6 * (power_W_[e] + 4 * middle.channels.at(i) + sample.channels.at(i));
    sample.channels.push_back(energy_J);
  }
}

void StepHistoryRecorder::restart(const TrajectorySample& sample, double kinetic_J,
                                  double power_W) {
  if (sample.contacts.size() != tracks_.size())
    throw std::invalid_argument("step history: sample has the wrong number of contacts");
  if (!started_) {
    started_ = true;
    history_.energy.available = std::isfinite(kinetic_J) && std::isfinite(power_W);
    history_.energy.initial_kinetic_J = kinetic_J;
  } else if (history_.energy.available) {
    // An event that changed the velocities (none does today) puts its work in.
    history_.energy.applied_work_J += kinetic_J - previous_kinetic_J_;
  }
  for (std::size_t c = 0; c < tracks_.size(); ++c) {
    const ContactSample& now = sample.contacts[c];
    const bool touching = isTouching(now);
    if (touching && !tracks_[c].in_contact) open(c, sample.time_s);
    if (!touching && tracks_[c].in_contact) close(c, sample.time_s);
    if (touching) {
      // The event starts a new smooth stretch: no parabola across it.
      tracks_[c].points_in_episode = 0;
      observeInContact(c, sample.time_s, now.normal_force_N, now.penetration_m);
    }
    tracks_[c].friction_power_W = -now.friction_force_N * now.slip_velocity_m_s;
  }
  // An event changes no power integral: the powers start again from here.
  for (std::size_t e = 0; e < power_channels_.size(); ++e)
    power_W_[e] = sample.channels.at(power_channels_[e]);
  observeExtremes(sample);
  observeChannels(sample, std::numeric_limits<double>::quiet_NaN());
  previous_time_s_ = sample.time_s;
  previous_kinetic_J_ = kinetic_J;
  previous_power_W_ = power_W;
  history_.energy.final_kinetic_J = kinetic_J;
}

void StepHistoryRecorder::step(const TrajectorySample& end, double kinetic_J, double power_W,
                               const StepInterpolant& interpolant,
                               const ContactPenetrationProbe& penetration) {
  if (!started_) throw std::logic_error("step history: step() before restart()");
  if (end.contacts.size() != tracks_.size())
    throw std::invalid_argument("step history: sample has the wrong number of contacts");
  ++history_.steps;
  const double dt = end.time_s - previous_time_s_;
  for (std::size_t c = 0; c < tracks_.size(); ++c) {
    const ContactSample& now = end.contacts[c];
    const bool touching = isTouching(now);
    if (touching != tracks_[c].in_contact) {
      const double t_cross = locateCrossing(c, previous_time_s_, end.time_s, touching, interpolant,
                                            penetration);
      if (touching)
        open(c, t_cross);
      else
        close(c, t_cross);
    }
    if (touching) observeInContact(c, end.time_s, now.normal_force_N, now.penetration_m);
    const double friction_power_W = -now.friction_force_N * now.slip_velocity_m_s;
    history_.contacts[c].friction_energy_J +=
        0.5 * dt * (friction_power_W + tracks_[c].friction_power_W);
    tracks_[c].friction_power_W = friction_power_W;
  }
  if (!power_channels_.empty()) {
    const TrajectorySample middle = interpolant(previous_time_s_ + 0.5 * dt);
    for (std::size_t e = 0; e < power_channels_.size(); ++e) {
      const std::size_t i = power_channels_[e];
      const double power_W = end.channels.at(i);
      history_.channel_energies[e].energy_J +=
          dt / 6 * (power_W_[e] + 4 * middle.channels.at(i) + power_W);
      power_W_[e] = power_W;
    }
  }
  observeExtremes(end);
  observeChannels(end, previous_time_s_);
  EnergyBalance& energy = history_.energy;
  if (energy.available) {
    if (std::isfinite(power_W) && std::isfinite(kinetic_J)) {
      energy.applied_work_J += 0.5 * dt * (power_W + previous_power_W_);
      energy.absolute_power_integral_J += 0.5 * dt * (std::abs(power_W) + std::abs(previous_power_W_));
      energy.final_kinetic_J = kinetic_J;
    } else {
      energy.available = false;
    }
  }
  previous_time_s_ = end.time_s;
  previous_kinetic_J_ = kinetic_J;
  previous_power_W_ = power_W;
}

void StepHistoryRecorder::observeChannels(const TrajectorySample& sample, double previous_time_s) {
  const std::size_t count = std::min(history_.channels.size(), sample.channels.size());
  for (std::size_t i = 0; i < count; ++i) {
    ChannelStepRecord& record = history_.channels[i];
    const double value = sample.channels[i];
    if (value > record.max_value) {
      record.max_value = value;
      record.max_time_s = sample.time_s;
    }
    if (value < record.min_value) {
      record.min_value = value;
      record.min_time_s = sample.time_s;
    }
    const double before = channel_values_[i];
    const bool was_positive = before > 0, positive = value > 0;
    if (std::isnan(previous_time_s)) {
      // A restart: the run's first state, or the state just after an event.
      if (positive && !was_positive) {
        ++record.positive_episodes;
        if (std::isnan(record.first_positive_time_s)) record.first_positive_time_s = sample.time_s;
      }
    } else {
      const double dt = sample.time_s - previous_time_s;
      if (was_positive && positive) {
        record.positive_duration_s += dt;
      } else if (was_positive != positive) {
        // Linear between the step ends: the crossing at before / (before - value).
        const double t_cross = previous_time_s + dt * before / (before - value);
        record.positive_duration_s += positive ? sample.time_s - t_cross : t_cross - previous_time_s;
        if (positive) {
          ++record.positive_episodes;
          if (std::isnan(record.first_positive_time_s)) record.first_positive_time_s = t_cross;
        }
      }
    }
    channel_values_[i] = value;
  }
}

StepHistory StepHistoryRecorder::finish() { return history_; }

StepHistory StepHistoryRecorder::fromSamples(const Trajectory& trajectory) {
  StepHistoryRecorder recorder(trajectory.station_names.size(), trajectory.race_names.size(),
                               trajectory.contact_names.size());
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto& samples = trajectory.samples;
  if (samples.empty()) return recorder.finish();
  recorder.restart(samples.front(), kNaN, kNaN);
  for (std::size_t s = 1; s < samples.size(); ++s) {
    const TrajectorySample& a = samples[s - 1];
    const TrajectorySample& b = samples[s];
    // Sample and hold: between two samples the earlier one stands, so an
    // episode starts and ends at the first sample that shows it, as a
    // sampled history can only tell.
    auto hold = [&a, &b](double t) { return t < b.time_s ? a : b; };
    recorder.step(b, kNaN, kNaN, hold);
  }
  StepHistory history = recorder.finish();
  history.recorded = false;  // made from samples, not from an engine's steps
  return history;
}

}  // namespace rotordrop
