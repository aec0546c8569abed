// The tic spacing of the square orbit panels: a round number that leaves at
// least one and at most five tics on each side of zero, whatever the extent.

#include <gtest/gtest.h>

#include <cmath>

#include "rotordrop/analysis/GnuplotSupport.h"

namespace rotordrop {
namespace {

bool isRound(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  for (const double round : {1.0, 2.0, 5.0})
    if (std::abs(mantissa - round) < 1e-9) return true;
  return false;
}

TEST(NiceStep, EveryExtentGetsARoundStepWithOneToFiveTicsEachSide) {
  for (int i = 0; i <= 2000; ++i) {
    const double extent = std::pow(10.0, -3.0 + 9.0 * i / 2000.0);
    const double step = niceStep(extent);
    EXPECT_TRUE(isRound(step)) << extent << " -> " << step;
    EXPECT_LE(step, extent) << extent;
    EXPECT_GE(step, extent / 5) << extent;
  }
}

TEST(NiceStep, AnOrbitOfFourHundredMicrometresGetsTicsEveryTwoHundred) {
  // The case that had one tic: 1.05 x 407 um after a drop on tolerance rings.
  EXPECT_EQ(niceStep(427.692), 200);
  // The paper cases' panels (1.15 c, c = 250 um) keep theirs.
  EXPECT_EQ(niceStep(287.5), 200);
}

}  // namespace
}  // namespace rotordrop
