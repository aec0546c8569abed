#include "rotordrop/direct/BalancedEigenvalues.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace rotordrop::direct {

Eigen::VectorXd balancingScales(const Eigen::MatrixXd& matrix) {
  const Eigen::Index n = matrix.rows();
  if (matrix.cols() != n) throw std::invalid_argument("balancing needs a square matrix");
  Eigen::MatrixXd a = matrix;
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(n);
  // Powers of the radix 2, so that scaling is exact.
  constexpr double kRadix = 2, kRadixSquared = kRadix * kRadix;
  bool balanced = false;
  // Each pass scales a row and its column only if that lowers their norm
  // sum by 5 % or more, so the sweep ends (a bounded number of passes in
  // practice; the cap is a guard).
  for (int pass = 0; !balanced && pass < 1000; ++pass) {
    balanced = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double column = a.col(i).lpNorm<1>() - std::abs(a(i, i));
      const double row = a.row(i).lpNorm<1>() - std::abs(a(i, i));
      if (column == 0 || row == 0) continue;
      double c = column, f = 1;
      const double sum = column + row;
      while (c < row / kRadix) {
        f *= kRadix;
        c *= kRadixSquared;
      }
      while (c >= row * kRadix) {
        f /= kRadix;
        c /= kRadixSquared;
      }
      if ((c + row) / f < 0.95 * sum) {
        balanced = false;
        scales[i] *= f;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  return scales;
}

Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& matrix) {
  const Eigen::VectorXd d = balancingScales(matrix);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * matrix * d.asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(balanced, false);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the eigenvalues of the linearised machine did not converge");
  return solver.eigenvalues();
}

}  // namespace rotordrop::direct
