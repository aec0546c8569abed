#pragma once
// Why a direct-engine integrator could not go on.

#include <stdexcept>
#include <string>

namespace rotordrop::direct {

/// A step could not be taken: the state or its derivative became non-finite,
/// or the adaptive step shrank below what double precision can resolve.
/// time() is the last time the integrator reached with a finite state.
class IntegrationFailure : public std::runtime_error {
 public:
  IntegrationFailure(const std::string& message, double time_s)
      : std::runtime_error(message), time_s_(time_s) {}
  double time() const { return time_s_; }

 private:
  double time_s_;
};

}  // namespace rotordrop::direct
