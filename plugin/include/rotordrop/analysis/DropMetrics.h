#pragma once
// The numbers a rotordynamicist judges a drop by, computed from any
// trajectory (Simbody or direct engine) and the model it was made from:
// per contact (auxiliary bearing or fixed ring) how soon, how often and how
// hard the shaft hits and how it moves; per station how far its orbit goes
// relative to the clearance; how much spin the rotor loses. Definitions are
// in docs/metrics.md. Downstream only: reads model + trajectory, never writes.

#include <string>
#include <vector>

#include "rotordrop/analysis/WhirlClassifier.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// A time interval [start_s, end_s) over which per-window metrics are taken
/// (half-open, so a sample on a shared boundary counts once; the window that
/// reaches the end of the run includes its last sample).
struct TimeWindow {
  std::string label;  // e.g. "before drop"
  double start_s = 0;
  double end_s = 0;
};

/// The default windows: [0, drop] "before drop", [drop, drop + 0.1 s]
/// "drop", [drop + 0.1 s, end] "after drop" (empty windows are left out).
/// Without a drop (drop_time_s NaN, or at or after the end), one window
/// [0, end] "whole run".
std::vector<TimeWindow> defaultTimeWindows(double drop_time_s, double end_time_s);
/// The same with the drop at the model's first scheduled failure: what is
/// known before a run (a triggered failure's time is not).
std::vector<TimeWindow> defaultTimeWindows(const ModelDescription& model,
                                           double end_time_s);
/// The labels of the windows a run of the model can have, in order: those of
/// the scheduled windows, or all three drop windows when a triggered failure
/// can move the drop (for tables whose columns are fixed before the runs).
std::vector<std::string> possibleWindowLabels(const ModelDescription& model, double end_time_s);

/// The model's first scheduled failure time, NaN without one (a triggered
/// failure has no time before a run).
double firstScheduledFailureTime(const ModelDescription& model);

/// When the machine dropped: the earliest failure the run carried out before
/// its end (Trajectory::failures, scheduled and triggered alike). A
/// trajectory without failure records (read back from a CSV) falls back to
/// the model's scheduled failures. NaN if nothing failed before the end.
double dropTime(const ModelDescription& model, const Trajectory& trajectory);

/// Limits of the validity guards (ValidityGuards.h, docs/metrics.md).
struct ValidityLimits {
  /// Penetration beyond this fraction of the clearance: the compliant
  /// contact law is used far outside the small-deformation range it models.
  double max_penetration_fraction = 0.1;
  /// A race further from the housing centre than this fraction of its
  /// contact's clearance: no real housing lets a race go that far on a
  /// linear support.
  double max_race_displacement_fraction = 1.0;
  /// A station further from the housing centre than this many clearances of
  /// its contact: the clearance plus the largest race displacement allowed.
  double max_station_radius_fraction = 2.0;
  /// Kinetic-energy residual over the energy exchanged. The trapezoid
  /// quadrature of the power on the steps leaves up to 0.65 % on the paper
  /// cases at accuracy 1e-6 (docs/metrics.md); 2 % leaves a margin of three.
  double max_energy_residual_fraction = 0.02;
};

/// Settings of the metrics; the contact threshold lives in the whirl thresholds
/// so that impact counting and classification agree on what "in contact" is.
struct MetricsSettings {
  WhirlThresholds whirl;
  ValidityLimits validity;
  /// Race spin-up time: from first contact until the race first reaches this
  /// fraction of its peak spin.
  double spin_up_fraction = 0.9;
};

/// One contact over one window.
struct ContactWindowMetrics {
  TimeWindow window;
  int sample_count = 0;
  double contact_fraction = 0;      // fraction of samples in contact
  int impact_count = 0;             // contact episodes that start in the window
  double peak_normal_force_N = 0;
  double mean_normal_force_N = 0;   // time average over the whole window
  double peak_penetration_m = 0;    // max penetration (< 0: smallest gap)
  WhirlAnalysis whirl;              // orbit direction, frequency, class
};

/// One ring contact over the whole run.
struct ContactMetrics {
  std::string name, station, race;  // race empty: ring fixed in the housing
  double radial_clearance_m = 0;
  double shaft_radius_m = 0;
  bool touched = false;
  double first_contact_time_s = 0;  // NaN if never touched
  /// Separate contact episodes: rising edges of "normal force > threshold".
  int impact_count = 0;
  double peak_normal_force_N = 0;
  double peak_normal_force_time_s = 0;  // NaN if never touched
  double mean_normal_force_in_contact_N = 0;  // mean over contact samples
  /// Median over the contact episodes of each episode's peak force: "how
  /// hard a typical impact is" (0 if never touched).
  double median_impact_peak_N = 0;
  /// Peak force of the first contact episode (0 if never touched).
  double first_impact_peak_N = 0;
  double peak_penetration_m = 0;  // max penetration (< 0: smallest gap)
  double contact_fraction = 0;    // fraction of all samples in contact
  /// Start of the last contact episode (the last impact); NaN if never touched.
  double last_impact_time_s = 0;
  /// Start of the final contact episode if it lasts to the end of the run
  /// (the shaft has stopped leaving the ring); NaN if the run ends open or
  /// the contact never touched.
  double settled_since_s = 0;
  /// Integral of -F_t * v_slip dt (trapezoid): the work friction took from the
  /// relative sliding (plus the tiny elastic energy left in the anchor).
  double friction_energy_J = 0;
  // Race spin-up (NaN for a fixed ring):
  double race_peak_spin_rad_s = 0;
  double race_final_spin_rad_s = 0;
  double race_spin_up_time_s = 0;  // first contact -> spin_up_fraction of peak
  /// Race surface speed over shaft surface speed at the end of the run:
  /// omega_race (R + c) / (omega_shaft R); 1 = rolling without slip.
  double final_surface_speed_ratio = 0;
  std::vector<ContactWindowMetrics> windows;
};

/// A station's orbit extent in one window.
struct StationWindowMetrics {
  TimeWindow window;
  double max_radius_m = 0;           // |r| from the housing centre line
  double max_radius_over_clearance = 0;  // NaN without a contact
  double max_relative_radius_over_clearance = 0;  // |r - r_ring| / c
  /// RMS distance of the centre from its mean position in the window: how
  /// much the station still moves (small = damped out).
  double rms_motion_m = 0;
};

/// One rotor station.
struct StationMetrics {
  std::string name;
  /// The contact whose clearance the orbit is compared with (the one with the
  /// smallest clearance at this station); empty if the station has none.
  std::string contact;
  double radial_clearance_m = 0;  // NaN without a contact
  double max_radius_m = 0;
  double max_radius_over_clearance = 0;  // > 1: race or ring deflected
  double max_relative_radius_over_clearance = 0;  // > 1: penetration
  double initial_spin_rad_s = 0, final_spin_rad_s = 0;
  std::vector<StationWindowMetrics> windows;
};

/// The rotor's spin as a whole: the inertia-weighted mean of station spins
/// sum(J_i w_i) / sum(J_i), which the torsional coupling keeps close to each.
struct RotorSpeedMetrics {
  double initial_spin_rad_s = 0;
  double spin_at_drop_rad_s = 0;  // at the first failure (initial if none)
  double final_spin_rad_s = 0;
  double speed_loss_rad_s = 0;    // drop -> end
  double speed_loss_fraction = 0; // of the spin at the drop
};

/// A result outside the range where the model means anything, found after
/// the run (docs/metrics.md lists the codes and their limits). Reported in
/// summary.json's "warnings" and on stderr; `run --strict` fails on any.
struct ValidityWarning {
  std::string code;     // stable identifier, e.g. "penetration_beyond_limit"
  std::string element;  // the contact, station or race concerned ("" if none)
  double time_s = 0;    // when it happened (NaN if not tied to a time)
  std::string message;  // one line for a person, with the numbers and the limit
};

/// Everything computeDropMetrics measured.
struct DropMetrics {
  std::vector<TimeWindow> windows;
  double drop_time_s = 0;  // dropTime(): the first failure that acted, NaN if none
  std::vector<ContactMetrics> contacts;  // model order
  std::vector<StationMetrics> stations;  // model order
  RotorSpeedMetrics rotor;
  MetricsSettings settings;
  /// Validity guards that tripped, in the order they were checked.
  std::vector<ValidityWarning> warnings;
};

/// Computes the metrics. windows empty: defaultTimeWindows(dropTime()). The trajectory's
/// station, race and contact lists must match the model's (by name, in model
/// order) — throws std::invalid_argument naming the first mismatch otherwise.
DropMetrics computeDropMetrics(const ModelDescription& model, const Trajectory& trajectory,
                               const std::vector<TimeWindow>& windows = {},
                               const MetricsSettings& settings = {});

/// Counts contact episodes in a force history: the number of times
/// force > threshold becomes true (a history that starts in contact counts
/// its first episode too).
int countContactEpisodes(const std::vector<double>& normal_force_N, double threshold_N);

}  // namespace rotordrop
