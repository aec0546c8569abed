#include "rotordrop/analysis/TrajectoryComparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rotordrop {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Root in [t1, t2] of the quadratic through (t0,f0), (t1,f1), (t2,f2), with
/// f1 <= 0 < f2; falls back to the secant if the quadratic has no root there.
double quadraticRoot(double t0, double f0, double t1, double f1, double t2, double f2) {
  const double secant = t1 + (t2 - t1) * (-f1) / (f2 - f1);
  // Newton form: f(t) = f1 + d1 (t - t1) + d2 (t - t1)(t - t2).
  const double d1 = (f2 - f1) / (t2 - t1);
  const double d2 = (d1 - (f1 - f0) / (t1 - t0)) / (t2 - t0);
  double t = secant;
  for (int i = 0; i < 20; ++i) {  // Newton from the secant estimate
    const double value = f1 + d1 * (t - t1) + d2 * (t - t1) * (t - t2);
    const double slope = d1 + d2 * ((t - t1) + (t - t2));
    if (slope == 0) break;
    const double next = t - value / slope;
    if (!(next >= t1 && next <= t2)) return secant;
    if (std::abs(next - t) < 1e-15 * std::max(1.0, std::abs(t))) return next;
    t = next;
  }
  return t;
}
}  // namespace

double firstContactTime(const Trajectory& trajectory, std::size_t contact) {
  const auto& s = trajectory.samples;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (!(s[k].contacts.at(contact).penetration_m > 0)) continue;
    if (k == 0) return s[0].time_s;
    const double f1 = s[k - 1].contacts[contact].penetration_m, f2 = s[k].contacts[contact].penetration_m;
    if (k == 1) return s[0].time_s + (s[1].time_s - s[0].time_s) * (-f1) / (f2 - f1);
    return quadraticRoot(s[k - 2].time_s, s[k - 2].contacts[contact].penetration_m, s[k - 1].time_s, f1,
                         s[k].time_s, f2);
  }
  return kNaN;
}

ImpactPeak firstImpactPeak(const Trajectory& trajectory, std::size_t contact, double threshold_N) {
  const auto& s = trajectory.samples;
  ImpactPeak peak;
  peak.peak_time_s = kNaN;
  std::size_t begin = 0;
  while (begin < s.size() && !(s[begin].contacts.at(contact).normal_force_N > threshold_N)) ++begin;
  if (begin == s.size()) return peak;
  std::size_t end = begin;  // one past the impact's last sample
  while (end < s.size() && s[end].contacts[contact].normal_force_N > threshold_N) ++end;
  std::size_t top = begin;
  for (std::size_t k = begin; k < end; ++k)
    if (s[k].contacts[contact].normal_force_N > s[top].contacts[contact].normal_force_N) top = k;
  peak.peak_force_N = s[top].contacts[contact].normal_force_N;
  peak.peak_time_s = s[top].time_s;
  if (top > begin && top + 1 < end) {
    // Vertex of the parabola through three equally spaced samples.
    const double fm = s[top - 1].contacts[contact].normal_force_N, f0 = peak.peak_force_N,
                 fp = s[top + 1].contacts[contact].normal_force_N;
    const double curvature = fm - 2 * f0 + fp;
    const double h = s[top + 1].time_s - s[top].time_s;
    if (curvature < 0) {
      const double offset = 0.5 * (fm - fp) / curvature;  // in steps, |offset| <= 1/2
      peak.peak_force_N = f0 - 0.25 * (fm - fp) * offset;
      peak.peak_time_s += offset * h;
    }
  }
  return peak;
}

namespace {
void requireSameTimes(const TrajectorySample& sa, const TrajectorySample& sb) {
  if (std::abs(sa.time_s - sb.time_s) > 1e-9 * std::max(1.0, std::abs(sa.time_s)))
    throw std::invalid_argument("trajectories are sampled at different times (" +
                                std::to_string(sa.time_s) + " s and " + std::to_string(sb.time_s) + " s)");
}
}  // namespace

std::vector<double> largestStationSeparation(const Trajectory& a, const Trajectory& b, double before_s) {
  if (a.station_names != b.station_names)
    throw std::invalid_argument("trajectories have different stations");
  std::vector<double> largest(a.station_names.size(), 0.0);
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& sa = a.samples[k];
    const auto& sb = b.samples[k];
    requireSameTimes(sa, sb);
    if (!(sa.time_s < before_s)) break;
    for (std::size_t i = 0; i < largest.size(); ++i)
      largest[i] = std::max(largest[i], std::hypot(sa.stations[i].x_m - sb.stations[i].x_m,
                                                   sa.stations[i].y_m - sb.stations[i].y_m));
  }
  return largest;
}

std::vector<ChannelDifference> largestChannelDifferences(const Trajectory& a, const Trajectory& b,
                                                         double before_s) {
  struct Pair {
    std::size_t in_a, in_b;
  };
  std::vector<Pair> shared;
  std::vector<ChannelDifference> differences;
  for (std::size_t i = 0; i < a.channels.size(); ++i) {
    const int j = b.channelIndex(a.channels[i].column());
    if (j < 0) continue;
    if (b.channels[j].unit != a.channels[i].unit)
      throw std::invalid_argument("channel '" + a.channels[i].column() + "' is in " +
                                  a.channels[i].unit + " in one trajectory and in " +
                                  b.channels[j].unit + " in the other");
    shared.push_back({i, static_cast<std::size_t>(j)});
    differences.push_back({a.channels[i].column(), a.channels[i].unit, 0, 0});
  }
  if (shared.empty()) return differences;
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& sa = a.samples[k];
    const auto& sb = b.samples[k];
    requireSameTimes(sa, sb);
    if (!(sa.time_s < before_s)) break;
    if (sa.channels.size() != a.channels.size() || sb.channels.size() != b.channels.size())
      throw std::invalid_argument("a sample at " + std::to_string(sa.time_s) +
                                  " s lacks some of its trajectory's channels");
    for (std::size_t c = 0; c < shared.size(); ++c) {
      const double va = sa.channels[shared[c].in_a], vb = sb.channels[shared[c].in_b];
      differences[c].largest_difference = std::max(differences[c].largest_difference, std::abs(va - vb));
      differences[c].largest_magnitude =
          std::max({differences[c].largest_magnitude, std::abs(va), std::abs(vb)});
    }
  }
  return differences;
}

}  // namespace rotordrop
