#include "FailureHints.h"

#include <algorithm>
#include <cctype>
#include <new>
#include <stdexcept>

namespace rotordrop::app {
namespace {
bool contains(std::string text, std::string what) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  return lower(std::move(text)).find(lower(std::move(what))) != std::string::npos;
}

// The whole trajectory is kept in memory, end_time / output_interval samples,
// so an exhausted memory almost always means a too fine output grid.
const char* const kMemoryHint =
    "hint: the run keeps end_time / output_interval samples in memory; raise "
    "simulation.output_interval (--output-interval) or shorten simulation.end_time (--end-time)\n";
}  // namespace

std::string failureHint(const std::exception& error) {
  if (dynamic_cast<const std::bad_alloc*>(&error) || dynamic_cast<const std::length_error*>(&error))
    return kMemoryHint;
  const std::string message = error.what();
  if (contains(message, "Unable to advance time"))
    return "hint: the integrator could not take a step it accepts. For an adaptive integrator loosen "
           "simulation.accuracy (--accuracy); for a fixed-step one shorten simulation.step (--step); a "
           "very stiff contact (contact stiffness of a ring contact or race support) needs both\n";
  if (contains(message, "step size underflow") || contains(message, "underflow"))
    return "hint: the integrator's step shrank to nothing: the motion is too stiff for "
           "simulation.accuracy. Loosen simulation.accuracy (--accuracy), lower the contact stiffness, "
           "or use a fixed-step integrator (--integrator rk3 / rk4 with --step)\n";
  return "";
}

std::string failureMessage(const std::exception& error) {
  if (dynamic_cast<const std::bad_alloc*>(&error))
    return std::string("out of memory (") + error.what() + ")";
  const std::string message = error.what();
  return message.empty() ? "unknown error" : message;
}

}  // namespace rotordrop::app
