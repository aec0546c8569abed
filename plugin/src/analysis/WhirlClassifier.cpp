#include "rotordrop/analysis/WhirlClassifier.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotordrop {
namespace {
constexpr double kPi = 3.14159265358979323846;

// Wraps an angle difference into (-pi, pi]: the shortest step between two
// consecutive angle samples, which is why the samples must resolve the whirl.
double wrapAngle(double angle) {
  while (angle > kPi) angle -= 2 * kPi;
  while (angle <= -kPi) angle += 2 * kPi;
  return angle;
}
}  // namespace

std::string describe(ContactMotion motion) {
  switch (motion) {
    case ContactMotion::NoContact: return "no contact";
    case ContactMotion::Bouncing: return "bouncing";
    case ContactMotion::RestAtBottom: return "rolling at rest at the bottom";
    case ContactMotion::ForwardWhirl: return "forward whirl";
    case ContactMotion::BackwardWhirl: return "backward whirl";
  }
  return "unknown";
}

std::string motionKey(ContactMotion motion) {
  switch (motion) {
    case ContactMotion::NoContact: return "no_contact";
    case ContactMotion::Bouncing: return "bouncing";
    case ContactMotion::RestAtBottom: return "rest_at_bottom";
    case ContactMotion::ForwardWhirl: return "forward_whirl";
    case ContactMotion::BackwardWhirl: return "backward_whirl";
  }
  return "unknown";
}

WhirlAnalysis classifyContactMotion(const std::vector<RelativeOrbitSample>& orbit,
                                    double radial_clearance_m, double gravity_x,
                                    double gravity_y, const WhirlThresholds& thresholds) {
  WhirlAnalysis result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.max_contact_angle_from_bottom_rad = nan;
  if (orbit.empty()) return result;

  const double gravity_norm = std::hypot(gravity_x, gravity_y);
  const double min_angle_radius = thresholds.angle_radius_fraction * radial_clearance_m;

  std::size_t contact_samples = 0;
  double spin_sum = 0;
  double max_radius = 0;
  double max_angle_from_bottom = 0;
  // psi is accumulated only between consecutive measurable samples, so a pass
  // through the centre region (psi undefined) contributes nothing.
  double net_angle = 0, measured_time = 0;
  bool previous_measurable = false;
  double previous_psi = 0, previous_time = 0;

  for (const auto& sample : orbit) {
    const double radius = std::hypot(sample.x_m, sample.y_m);
    max_radius = std::max(max_radius, radius);
    spin_sum += sample.shaft_spin_rad_s;
    const bool in_contact = sample.normal_force_N > thresholds.contact_force_threshold_N;
    if (in_contact) {
      ++contact_samples;
      if (gravity_norm > 0 && radius > 0) {
        const double cosine =
            (sample.x_m * gravity_x + sample.y_m * gravity_y) / (radius * gravity_norm);
        max_angle_from_bottom =
            std::max(max_angle_from_bottom, std::acos(std::clamp(cosine, -1.0, 1.0)));
      }
    }
    const bool measurable = radius >= min_angle_radius && radius > 0;
    if (measurable) {
      const double psi = std::atan2(sample.y_m, sample.x_m);
      if (previous_measurable) {
        net_angle += wrapAngle(psi - previous_psi);
        measured_time += sample.time_s - previous_time;
      }
      previous_psi = psi;
      previous_time = sample.time_s;
    }
    previous_measurable = measurable;
  }

  const double mean_spin = spin_sum / static_cast<double>(orbit.size());
  const double spin_sign = mean_spin > 0 ? 1.0 : (mean_spin < 0 ? -1.0 : 0.0);
  result.contact_fraction =
      static_cast<double>(contact_samples) / static_cast<double>(orbit.size());
  result.net_revolutions = spin_sign * net_angle / (2 * kPi);
  result.whirl_frequency_Hz =
      measured_time > 0 ? result.net_revolutions / measured_time : 0.0;
  result.spin_frequency_Hz = std::abs(mean_spin) / (2 * kPi);
  result.max_radius_over_clearance =
      radial_clearance_m > 0 ? max_radius / radial_clearance_m : nan;
  if (contact_samples > 0 && gravity_norm > 0)
    result.max_contact_angle_from_bottom_rad = max_angle_from_bottom;

  if (contact_samples == 0) {
    result.motion = ContactMotion::NoContact;
  } else if (std::abs(result.net_revolutions) >= thresholds.min_whirl_revolutions &&
             result.contact_fraction >= thresholds.min_whirl_contact_fraction &&
             spin_sign != 0) {
    result.motion = result.net_revolutions > 0 ? ContactMotion::ForwardWhirl
                                               : ContactMotion::BackwardWhirl;
  } else if (result.contact_fraction >= thresholds.rest_contact_fraction &&
             (gravity_norm == 0 ||
              max_angle_from_bottom <= thresholds.rest_max_angle_from_bottom_rad)) {
    result.motion = ContactMotion::RestAtBottom;
  } else {
    result.motion = ContactMotion::Bouncing;
  }
  return result;
}

}  // namespace rotordrop
