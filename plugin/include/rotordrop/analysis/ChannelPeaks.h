#pragma once
// The largest magnitude each element output reaches in a run, for
// summary.json's "channel_peaks" (docs/metrics.md).

#include <string>
#include <vector>

#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// Peak of one quantity of one element over the samples. The channels of a
/// lateral vector are taken together: "q_x" and "q_y" of the same owner and
/// unit give quantity "q" with magnitude hypot(q_x, q_y) (a force's |F|), a
/// housing's "x" and "y" give "displacement"; any other channel is a scalar
/// and its peak is the largest |value|. A failed element reports zeros, so
/// a magnetic bearing's peak force is its peak before it failed.
struct ChannelPeak {
  std::string owner;
  std::string quantity;  // e.g. "force", "drag_torque", "displacement", "tilt"
  std::string unit;
  double peak_magnitude = 0;
  double peak_time_s = 0;  // the first sample at the peak; NaN with no samples
};

/// One entry per owner and quantity, in the order of the trajectory's
/// channels (the first channel of a pair places it). Empty when the
/// trajectory has no channels.
std::vector<ChannelPeak> channelPeaks(const Trajectory& trajectory);

}  // namespace rotordrop
