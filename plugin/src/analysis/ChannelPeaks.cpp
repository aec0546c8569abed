#include "rotordrop/analysis/ChannelPeaks.h"

#include <cmath>
#include <limits>

namespace rotordrop {
namespace {

// The partner of a lateral channel's first component, or -1: "force_x" pairs
// with "force_y", a bare "x" with "y" (then the vector is a displacement).
int partnerOf(const Trajectory& trajectory, std::size_t index, std::string& vector_name) {
  const OutputChannel& channel = trajectory.channels[index];
  const std::string& q = channel.quantity;
  std::string partner;
  if (q == "x") {
    partner = "y";
    vector_name = "displacement";
  } else if (q.size() > 2 && q.compare(q.size() - 2, 2, "_x") == 0) {
    vector_name = q.substr(0, q.size() - 2);
    partner = vector_name + "_y";
  } else {
    return -1;
  }
  const int found = trajectory.channelIndex(channel.owner + "." + partner);
  if (found < 0 || trajectory.channels[found].unit != channel.unit) return -1;
  return found;
}

}  // namespace

std::vector<ChannelPeak> channelPeaks(const Trajectory& trajectory) {
  const std::size_t count = trajectory.channels.size();
  std::vector<bool> used(count, false);
  std::vector<ChannelPeak> peaks;
  for (std::size_t i = 0; i < count; ++i) {
    if (used[i]) continue;
    used[i] = true;
    const OutputChannel& channel = trajectory.channels[i];
    std::string vector_name;
    const int partner = partnerOf(trajectory, i, vector_name);
    if (partner >= 0) used[static_cast<std::size_t>(partner)] = true;
    ChannelPeak peak{channel.owner, partner >= 0 ? vector_name : channel.quantity, channel.unit, 0,
                     std::numeric_limits<double>::quiet_NaN()};
    for (const auto& sample : trajectory.samples) {
      if (sample.channels.size() != count) continue;  // not this trajectory's channels
      const double magnitude =
          partner >= 0 ? std::hypot(sample.channels[i], sample.channels[static_cast<std::size_t>(partner)])
                       : std::abs(sample.channels[i]);
      if (std::isnan(peak.peak_time_s) || magnitude > peak.peak_magnitude) {
        peak.peak_magnitude = magnitude;
        peak.peak_time_s = sample.time_s;
      }
    }
    peaks.push_back(std::move(peak));
  }
  return peaks;
}

}  // namespace rotordrop
