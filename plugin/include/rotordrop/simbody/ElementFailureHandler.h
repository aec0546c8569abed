#pragma once
// Scheduled event that fails force elements mid-simulation (AMB power loss,
// loss of a journal bearing's film).

#include <vector>

#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// At failure_time_s the integrator stops exactly, this handler sets the
/// failed flag of each listed element, and integration resumes from the same
/// continuous state. Add it with MultibodySystem::addEventHandler (which takes
/// ownership).
class ElementFailureHandler : public SimTK::ScheduledEventHandler {
 public:
  ElementFailureHandler(double failure_time_s, std::vector<FailableForce> elements)
      : failure_time_s_(failure_time_s), elements_(std::move(elements)) {}

  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  double failure_time_s_;
  std::vector<FailableForce> elements_;
};

/// At time_s, shifts the lateral coordinates (q[1], q[2]) of a
/// MobilizedBody::Planar by (dx, dy) without touching its velocity.
class StatePerturbationHandler : public SimTK::ScheduledEventHandler {
 public:
  StatePerturbationHandler(double time_s, const SimTK::MobilizedBody::Planar& body,
                           double dx_m, double dy_m)
      : time_s_(time_s), body_(body), dx_m_(dx_m), dy_m_(dy_m) {}

  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  double time_s_;
  SimTK::MobilizedBody::Planar body_;
  double dx_m_, dy_m_;
};

}  // namespace rotordrop
