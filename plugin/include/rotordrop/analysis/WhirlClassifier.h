#pragma once
// Classifies what a shaft does inside its ring over a time window: no
// contact, bouncing, rolling at rest at the bottom, forward or backward whirl.
// Works on the shaft position relative to the ring centre, so it does not care
// which engine produced the trajectory. Definitions and the reasons for the
// thresholds are in docs/metrics.md.

#include <string>
#include <vector>

namespace rotordrop {

/// The five kinds of motion a rotordynamicist distinguishes after a drop.
enum class ContactMotion {
  NoContact,      // the shaft never touches the ring in the window
  Bouncing,       // intermittent contact without a net orbit around the ring
  RestAtBottom,   // (nearly) permanent contact near the bottom, no net orbit
  ForwardWhirl,   // the contact point travels around the ring with the spin
  BackwardWhirl,  // ... against the spin (dry-friction whirl/whip)
};

/// Human-readable name, e.g. "backward whirl".
std::string describe(ContactMotion motion);
/// Identifier for JSON and scripts, e.g. "backward_whirl".
std::string motionKey(ContactMotion motion);

/// Thresholds of the classification; defaults are those documented in
/// docs/metrics.md and used by `rotordrop run`.
struct WhirlThresholds {
  /// A sample is "in contact" when its normal force exceeds this. Small
  /// against the rotor weight (~150 N per station) but above solver noise.
  double contact_force_threshold_N = 1.0;
  /// The orbit angle psi is only measured where the shaft is at least this
  /// fraction of the clearance away from the ring centre; near the centre psi
  /// is meaningless and would add spurious half turns when the shaft crosses.
  double angle_radius_fraction = 0.5;
  /// Net turns of psi (in either direction) needed to call a motion a whirl.
  double min_whirl_revolutions = 1.0;
  /// ... and the fraction of the window in contact a whirl needs (a free
  /// orbit that does not touch the ring is not a contact whirl).
  double min_whirl_contact_fraction = 0.2;
  /// Rest at the bottom: in contact for at least this fraction of the window...
  double rest_contact_fraction = 0.9;
  /// ... with every contact sample within this angle of the gravity direction.
  double rest_max_angle_from_bottom_rad = 0.5235987755982988;  // 30 degrees
};

/// One sample of the shaft relative to its ring.
struct RelativeOrbitSample {
  double time_s = 0;
  double x_m = 0, y_m = 0;  // shaft centre minus ring centre
  double normal_force_N = 0;
  double shaft_spin_rad_s = 0;
};

/// What classifyContactMotion measured, besides the class itself.
struct WhirlAnalysis {
  ContactMotion motion = ContactMotion::NoContact;
  /// Fraction of the window's samples in contact.
  double contact_fraction = 0;
  /// Net turns of psi = atan2(y, x) over the window, positive in the spin
  /// direction (the sign of the mean shaft spin); 0 if the spin is zero.
  double net_revolutions = 0;
  /// Net turns divided by the time over which psi was measurable, signed like
  /// net_revolutions: > 0 forward, < 0 backward whirl.
  double whirl_frequency_Hz = 0;
  /// Mean shaft spin frequency over the window, for comparison.
  double spin_frequency_Hz = 0;
  /// Largest angle between a contact sample's direction and gravity
  /// (NaN without contact or without gravity).
  double max_contact_angle_from_bottom_rad = 0;
  /// Largest |r| / clearance in the window (> 1: penetration).
  double max_radius_over_clearance = 0;
};

/// Classifies an orbit. gravity_x, gravity_y give the direction of "bottom"
/// (any length; zero disables the bottom test). The samples must resolve the
/// whirl: psi may advance less than half a turn between samples.
WhirlAnalysis classifyContactMotion(const std::vector<RelativeOrbitSample>& orbit,
                                    double radial_clearance_m, double gravity_x,
                                    double gravity_y,
                                    const WhirlThresholds& thresholds = {});

}  // namespace rotordrop
