// Balancing before the eigenvalues (BalancedEigenvalues.h): a matrix with
// known eigenvalues, made badly scaled by a diagonal similarity (which keeps
// them), gives them back to rounding, and the scales are exact powers of two.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "rotordrop/direct/BalancedEigenvalues.h"

namespace rotordrop {
namespace {

// Upper block-triangular: the eigenvalues are those of the diagonal blocks,
// real -1 .. -4 and the pair -2 +- 30 i of a 2 x 2 oscillator block, with
// entries of order one above them; then D T D^-1 with D spanning twelve
// decades (like m beside m/s and k/m of 1e12 1/s^2 in a machine's A).
struct Scaled {
  Eigen::MatrixXd matrix;
  std::vector<std::complex<double>> eigenvalues;
};

Scaled badlyScaled() {
  const int n = 6;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) t(i, j) = 1.0 + 0.1 * (i + 2 * j);
  for (int i = 0; i < 4; ++i) t(i, i) = -(i + 1.0);
  // The block [[-2, 30], [-30, -2]] (eigenvalues -2 +- 30 i) at 4..5.
  t(4, 4) = -2;
  t(4, 5) = 30;
  t(5, 4) = -30;
  t(5, 5) = -2;
  Eigen::VectorXd d(n);
  d << 1e-6, 3e3, 1e6, 7e-3, 1e-5, 2e5;
  Scaled out;
  out.matrix = d.asDiagonal() * t * d.cwiseInverse().asDiagonal();
  out.eigenvalues = {-1.0, -2.0, -3.0, -4.0, {-2.0, 30.0}, {-2.0, -30.0}};
  return out;
}

TEST(BalancedEigenvalues, BadlyScaledMatrixGivesBackTheEigenvaluesOfItsUnscaledForm) {
  const Scaled scaled = badlyScaled();
  const Eigen::VectorXcd computed = direct::balancedEigenvalues(scaled.matrix);
  ASSERT_EQ(computed.size(), 6);
  std::vector<bool> used(6, false);
  for (const auto& expected : scaled.eigenvalues) {
    int best = -1;
    double distance = HUGE_VAL;
    for (int i = 0; i < 6; ++i)
      if (!used[i] && std::abs(computed[i] - expected) < distance) {
        distance = std::abs(computed[i] - expected);
        best = i;
      }
    used[best] = true;
    EXPECT_LT(distance, 1e-10 * std::abs(expected)) << expected;
  }
}

TEST(BalancedEigenvalues, ScalesArePowersOfTwoThatShrinkTheMatrixNorm) {
  const Scaled scaled = badlyScaled();
  const Eigen::VectorXd d = direct::balancingScales(scaled.matrix);
  for (int i = 0; i < d.size(); ++i) {
    int exponent = 0;
    EXPECT_EQ(std::frexp(d[i], &exponent), 0.5) << i;  // exactly a power of two
  }
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * scaled.matrix * d.asDiagonal();
  // What balancing is for: the QR iteration's backward error is eps times
  // the norm, which the similarity brings from the scales' 1e12 spread down
  // toward the unscaled matrix's (entries of order one to 30).
  EXPECT_GT(scaled.matrix.norm(), 1e6);
  EXPECT_LT(balanced.norm(), 1e3) << balanced;
}

TEST(BalancedEigenvalues, AlreadyBalancedMatrixIsLeftAsItIs) {
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, -1, 0;  // eigenvalues +- i
  EXPECT_EQ(direct::balancingScales(a), Eigen::VectorXd::Ones(2));
}

}  // namespace
}  // namespace rotordrop
