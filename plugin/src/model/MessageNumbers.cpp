#include "MessageNumbers.h"

#include <cstdio>
#include <utility>

namespace rotordrop::detail {

std::string formatSi(double value, const std::string& unit) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  std::string text = buffer;
  for (const auto& [noise, clean] : {std::pair{"e+0", "e"}, {"e+", "e"}, {"e-0", "e-"}}) {
    const auto at = text.find(noise);
    if (at != std::string::npos) {
      text.replace(at, std::string(noise).size(), clean);
      break;
    }
  }
  return unit.empty() ? text : text + " " + unit;
}

}  // namespace rotordrop::detail
