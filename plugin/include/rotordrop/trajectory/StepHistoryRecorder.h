#pragma once
// Builds a StepHistory while an engine integrates: the engine hands over the
// sample at every accepted step end and an interpolant of the step (its dense
// output), and the recorder tracks contact episodes (locating each onset and
// release inside its step), peaks, extremes and integrals. Both engines use
// the same recorder, so their step-resolved metrics mean the same thing.

#include <functional>
#include <vector>

#include "rotordrop/trajectory/StepHistory.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// The run's sample at any time inside the step just taken.
using StepInterpolant = std::function<TrajectorySample(double time_s)>;
/// The penetration of one contact (index into the samples' contacts) at any
/// time inside the step just taken: what the interpolated sample's
/// ContactSample::penetration_m would be, bit for bit, computed without the
/// rest of the sample. An engine offers it where a whole sample costs much
/// more; only valid for engines whose normal force is zero unless the
/// penetration is positive (every normal law does so).
using ContactPenetrationProbe = std::function<double(std::size_t contact, double time_s)>;

/// Records the StepHistory of one run. Call restart() with the first state,
/// step() after every accepted step, restart() again after an event changed
/// the state or the forces at a step end, and finish() at the end.
class StepHistoryRecorder {
 public:
  /// Onsets and releases are located to within this time (or to rounding).
  static constexpr double kLocationTolerance_s = 1e-9;

  StepHistoryRecorder(std::size_t station_count, std::size_t race_count,
                      std::size_t contact_count);

  /// The state at the start of the run, or just after an event at the end of
  /// the last step (a failure, a perturbation): penetrations that jump across
  /// zero there start or end an episode at exactly that time. kinetic_J and
  /// power_W: the kinetic energy and the power of all applied forces at this
  /// state (NaN if the engine cannot tell; the energy balance is then off).
  void restart(const TrajectorySample& sample, double kinetic_J, double power_W);

  /// An accepted step ended at end.time_s; interpolant (and penetration, if
  /// given: onsets and releases are then located with it) is valid between
  /// the previous step end (or restart) and end.time_s.
  void step(const TrajectorySample& end, double kinetic_J, double power_W,
            const StepInterpolant& interpolant, const ContactPenetrationProbe& penetration = {});

  /// Integrates every channel of unit "W" among channels (the engine's
  /// element channels, before restart()) over the accepted steps (Simpson's
  /// rule on each step's ends and its interpolated midpoint: fourth order in
  /// the step, like the interpolants, where step ends alone give second), and
  /// returns the energy channel [J] of each, in the same order, for the
  /// engine to append to the trajectory's channels: quantity "X_power"
  /// gives "X_energy", "power" gives "energy". Every one of channels is
  /// also recorded on the step ends (StepHistory::channels).
  std::vector<OutputChannel> trackEnergies(const std::vector<OutputChannel>& channels);

  /// Appends the tracked energies at the sample's time to its channels: the
  /// integral to the last step end plus Simpson's rule from there to the
  /// sample, which lies inside the step about to be recorded (or at its
  /// end) so that interpolant gives its midpoint; zeros before restart().
  void appendEnergies(TrajectorySample& sample, const StepInterpolant& interpolant) const;

  /// The record; episodes still open keep release_s = NaN.
  StepHistory finish();

  /// Builds the history of a trajectory that has only samples, treating each
  /// sample as a step end and holding it until the next one (for
  /// trajectories read back from CSV or made by hand).
  static StepHistory fromSamples(const Trajectory& trajectory);

  /// The surfaces overlap (penetration > 0), or a force says they do.
  static bool isTouching(const ContactSample& contact);

 private:
  struct ContactTrack {
    bool in_contact = false;
    // The last two step ends inside the current episode, for locating a
    // smooth maximum between step ends (parabola through three points).
    int points_in_episode = 0;
    double t[2] = {0, 0}, force[2] = {0, 0}, penetration[2] = {0, 0};
    double friction_power_W = 0;  // -F_t v_slip at the last step end
  };

  void open(std::size_t contact, double time_s);
  void close(std::size_t contact, double time_s);
  void observeInContact(std::size_t contact, double time_s, double force_N, double penetration_m);
  void observeExtremes(const TrajectorySample& sample);
  /// The element channels at a step end; a restart (previous time NaN)
  /// starts no interval.
  void observeChannels(const TrajectorySample& sample, double previous_time_s);
  double locateCrossing(std::size_t contact, double t_low, double t_high, bool touching_at_high,
                        const StepInterpolant& interpolant,
                        const ContactPenetrationProbe& penetration) const;

  StepHistory history_;
  std::vector<ContactTrack> tracks_;
  std::vector<std::size_t> power_channels_;  // indices into the samples' channels
  std::vector<double> power_W_;              // their values at the last step end
  std::vector<double> channel_values_;       // every element channel at the last step end
  double previous_time_s_ = 0;  // the last step end or restart (all a step needs of it)
  double previous_kinetic_J_ = 0, previous_power_W_ = 0;
  bool started_ = false;
};

}  // namespace rotordrop
