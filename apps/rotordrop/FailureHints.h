#pragma once
// Failures of a run re-reported with the settings most likely at fault:
// Simbody's integrator messages and std::bad_alloc say what went wrong but
// not which model value to change.

#include <exception>
#include <string>

namespace rotordrop::app {

/// The lines to print after the error's own message (each starting with
/// "hint: "), or "" when the failure is not one we know a remedy for.
std::string failureHint(const std::exception& error);

/// The error's message, never empty (std::bad_alloc's what() says little).
std::string failureMessage(const std::exception& error);

}  // namespace rotordrop::app
