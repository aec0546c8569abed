#include "rotordrop/direct/DirectElement.h"

#include <algorithm>
#include <cmath>

namespace rotordrop::direct {

double oscillatorRate_1_s(double stiffness, double damping, double mass_kg) {
  if (!(mass_kg > 0)) return 0;
  const double natural = std::sqrt(std::max(0.0, stiffness) / mass_kg);
  const double half_damping = std::abs(damping) / (2 * mass_kg);
  // Underdamped: |lambda| = omega_n; overdamped: the fast real root.
  return half_damping > natural
             ? half_damping + std::sqrt(half_damping * half_damping - natural * natural)
             : natural;
}

}  // namespace rotordrop::direct
