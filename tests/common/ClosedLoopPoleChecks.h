#pragma once
// The check the closed-loop pole tests share: a machine of two identical
// axes (x and y) has each pole of one axis twice.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "rotordrop/direct/ClosedLoopPoles.h"

namespace rotordrop::test {

/// Every expected pole of one axis (Im >= 0 of each pair, twice: x and y) is
/// among the computed ones to tolerance |lambda|, with its frequency,
/// damping ratio and stability, and there are no others.
inline void expectPoles(const direct::ClosedLoopPoles& computed,
                        const std::vector<std::complex<double>>& expected_per_axis, double tolerance) {
  std::vector<std::complex<double>> expected;
  for (const auto& pole : expected_per_axis)
    if (pole.imag() >= -1e-9 * std::abs(pole))
      for (int axis = 0; axis < 2; ++axis) expected.push_back(pole);
  ASSERT_EQ(computed.poles.size(), expected.size());
  std::vector<bool> used(computed.poles.size(), false);
  for (const auto& pole : expected) {
    std::size_t best = 0;
    double distance = HUGE_VAL;
    for (std::size_t i = 0; i < computed.poles.size(); ++i)
      if (!used[i] && std::abs(computed.poles[i].eigenvalue_1_s - pole) < distance) {
        distance = std::abs(computed.poles[i].eigenvalue_1_s - pole);
        best = i;
      }
    used[best] = true;
    EXPECT_LT(distance, tolerance * std::abs(pole)) << "expected pole " << pole;
    const auto& p = computed.poles[best];
    EXPECT_NEAR(p.natural_frequency_Hz, std::abs(pole) / (2 * M_PI), tolerance * std::abs(pole));
    EXPECT_NEAR(p.damping_ratio, -pole.real() / std::abs(pole), tolerance);
    EXPECT_EQ(p.stable, pole.real() < 0) << pole;
  }
}

}  // namespace rotordrop::test
