#pragma once
// Polynomials in s for the tests' closed-form characteristic equations:
// products and sums of coefficient lists, and the roots as the eigenvalues
// of the companion matrix (an independent route to the poles a test checks).

#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Eigenvalues>

namespace rotordrop::test {

using Polynomial = std::vector<double>;  // ascending powers of s

inline Polynomial times(const Polynomial& a, const Polynomial& b) {
  Polynomial product(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) product[i + j] += a[i] * b[j];
  return product;
}

inline Polynomial plus(Polynomial a, const Polynomial& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}

inline std::vector<std::complex<double>> roots(const Polynomial& p) {
  const int degree = static_cast<int>(p.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (int i = 0; i < degree; ++i) companion(0, i) = -p[degree - 1 - i] / p[degree];
  for (int i = 1; i < degree; ++i) companion(i, i - 1) = 1;
  const Eigen::VectorXcd values = Eigen::EigenSolver<Eigen::MatrixXd>(companion).eigenvalues();
  return {values.data(), values.data() + values.size()};
}

}  // namespace rotordrop::test
