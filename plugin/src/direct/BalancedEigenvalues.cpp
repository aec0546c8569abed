#include "rotordrop/direct/BalancedEigenvalues.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

// LAPACK's balancing (reference LAPACK, linked through LAPACK::LAPACK).
extern "C" void dgebal_(const char* job, const int* n, double* a, const int* lda, int* ilo,
                        int* ihi, double* scale, int* info);

namespace rotordrop::direct {

Eigen::VectorXd balancingScales(const Eigen::MatrixXd& matrix) {
  if (matrix.cols() != matrix.rows()) throw std::invalid_argument("balancing needs a square matrix");
  const int n = static_cast<int>(matrix.rows());
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(n);
  if (n == 0) return scales;
  // Eigen's default storage is column-major, as LAPACK expects. Job 'S':
  // scaling only, so that D stays a diagonal similarity (no permutation).
  Eigen::MatrixXd a = matrix;
  int ilo = 0, ihi = 0, info = 0;
  dgebal_("S", &n, a.data(), &n, &ilo, &ihi, scales.data(), &info);
  if (info != 0) throw std::runtime_error("LAPACK dgebal failed (info " + std::to_string(info) + ")");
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
