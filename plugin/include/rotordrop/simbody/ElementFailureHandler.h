#pragma once
// Scheduled event that fails force elements mid-simulation (AMB power loss,
// loss of a journal bearing's film).

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <vector>

#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// At failure_time_s the integrator stops exactly, this handler applies the
/// failure to each listed element (FailableForce::applyFailure: by default
/// its failed flag), and integration resumes from the same
/// continuous state. Add it with MultibodySystem::addEventHandler (which takes
/// ownership).
class ElementFailureHandler : public SimTK::ScheduledEventHandler {
 public:
  /// An element and the failure that names it (its mode and axes: a
  /// controlled AMB's faults).
  struct Target {
    FailableForce element;
    FailureEvent failure;
  };
  /// Fails each element whole (a power loss).
  ElementFailureHandler(double failure_time_s, std::vector<FailableForce> elements)
      : failure_time_s_(failure_time_s) {
    for (auto& element : elements) targets_.push_back({std::move(element), FailureEvent{}});
  }
  /// Applies each target's failure to its element, in the order given.
  ElementFailureHandler(double failure_time_s, std::vector<Target> targets)
      : failure_time_s_(failure_time_s), targets_(std::move(targets)) {}

  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  double failure_time_s_;
  std::vector<Target> targets_;
};

/// At time_s, shifts a body's lateral coordinates by (dx, dy) without touching
/// its velocity: for a MobilizedBody::Planar its q[1], q[2]; in general the
/// coordinate q[x_q] of x_body and q[y_q] of y_body (a flexible rotor's node
/// has its x and y as q[0], q[1] of one body, or on two sliders in the chain
/// realisation, see RotorNodeBody.h).
class StatePerturbationHandler : public SimTK::ScheduledEventHandler {
 public:
  StatePerturbationHandler(double time_s, const SimTK::MobilizedBody::Planar& body,
                           double dx_m, double dy_m)
      : StatePerturbationHandler(time_s, body, 1, body, 2, dx_m, dy_m) {}
  StatePerturbationHandler(double time_s, const SimTK::MobilizedBody& x_body, int x_q,
                           const SimTK::MobilizedBody& y_body, int y_q, double dx_m, double dy_m)
      : time_s_(time_s), x_body_(x_body), y_body_(y_body), x_q_(x_q), y_q_(y_q), dx_m_(dx_m),
        dy_m_(dy_m) {}

  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  double time_s_;
  SimTK::MobilizedBody x_body_, y_body_;
  int x_q_, y_q_;
  double dx_m_, dy_m_;
};

}  // namespace rotordrop
