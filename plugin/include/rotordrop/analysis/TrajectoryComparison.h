#pragma once
// Point-to-point quantities for comparing two trajectories of the same model
// (the Simbody plugin's and the direct formulation's), resolved finer than
// the output interval where the comparison needs it: the first contact time
// to well under a microsecond from samples 0.1 ms apart, the first impact's
// peak normal force between samples. Plain Trajectory in, numbers out; no
// engine is called here.

#include <cstddef>
#include <string>
#include <vector>

#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// Time at which contact `contact` first closes: the first zero crossing of
/// its penetration, located by the quadratic through the three samples that
/// end at the first sample with positive penetration (free flight is a
/// parabola, so this is near exact). NaN if it never closes.
double firstContactTime(const Trajectory& trajectory, std::size_t contact);

/// The first impact of a contact: the samples from the first one whose normal
/// force exceeds threshold_N up to the last one before it falls to or below
/// it again.
struct ImpactPeak {
  double peak_force_N = 0;  // 0 if the contact never touches
  double peak_time_s = 0;   // NaN if the contact never touches
};
/// Peak normal force of the first impact, refined by the parabola through the
/// largest sample and its neighbours (when both are in the impact).
ImpactPeak firstImpactPeak(const Trajectory& trajectory, std::size_t contact,
                           double threshold_N);

/// For every station, the largest distance |r_a - r_b| between the two
/// trajectories' geometric centres over the samples with time < before_s.
/// The trajectories must have the same stations and sample times (throws
/// std::invalid_argument otherwise).
std::vector<double> largestStationSeparation(const Trajectory& a, const Trajectory& b,
                                             double before_s);

/// How far apart two trajectories' values of one channel get.
struct ChannelDifference {
  std::string column;  // "owner.quantity" (OutputChannel::column())
  std::string unit;
  double largest_difference = 0;  // max |a - b| over the compared samples
  double largest_magnitude = 0;   // max(|a|, |b|) there, a scale for the difference
};
/// For every channel that both trajectories have (same name and unit), in
/// a's channel order, the largest difference over the samples with time <
/// before_s. Channels only one of them has are skipped, so a trajectory
/// without channels (an engine that reports none) compares to an empty
/// list. Same sample-time requirement as largestStationSeparation; throws
/// std::invalid_argument if a channel of both has different units.
std::vector<ChannelDifference> largestChannelDifferences(const Trajectory& a, const Trajectory& b,
                                                         double before_s);

}  // namespace rotordrop
