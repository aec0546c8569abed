#pragma once
// How the model layer writes a derived number into a message.

#include <string>

namespace rotordrop::detail {

/// "1e13" (not "1e+13"), "1e-9 s", "3.43 GiB": a number in a message to 3
/// significant digits, with its unit after a space (none if empty).
std::string formatSi(double value, const std::string& unit);

}  // namespace rotordrop::detail
