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
  direct::ClosedLoopPoles reference;
  for (const auto& pole : expected) reference.poles.push_back({pole});
  for (const direct::PolePair& pair : direct::matchPoles(reference, computed)) {
    const std::complex<double> pole = expected[pair.reference];
    EXPECT_LT(pair.relative_difference, tolerance) << "expected pole " << pole;
    const auto& p = computed.poles[pair.other];
    EXPECT_NEAR(p.natural_frequency_Hz, std::abs(pole) / (2 * M_PI), tolerance * std::abs(pole));
    EXPECT_NEAR(p.damping_ratio, -pole.real() / std::abs(pole), tolerance);
    EXPECT_EQ(p.stable, pole.real() < 0) << pole;
  }
}

}  // namespace rotordrop::test
