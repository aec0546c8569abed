#pragma once
// The eigenvalues of a badly scaled real matrix, such as the state matrix
// of a machine in SI units (positions in m, rates in m/s, stiffness over
// mass of 1e12 1/s^2 beside controller states of order 1): the matrix is
// first balanced, a diagonal similarity by powers of two that makes each
// row and its column of comparable norm (Parlett & Reinsch 1969, "Balancing
// a matrix for calculation of eigenvalues and eigenvectors", Numer. Math.
// 13, 293-304), done by LAPACK's dgebal without its permutations, which
// changes no eigenvalue and no bit of the entries' mantissas, and then solved by
// Eigen's real Schur form. Unbalanced, the QR iteration's backward error is
// of order eps times the largest entry, which on the compressor on
// controlled AMBs moves the lower poles by a few 1e-6 of |lambda|; balanced,
// by about 1e-10.

#include <Eigen/Core>

namespace rotordrop::direct {

/// The diagonal D (powers of two) with D^-1 A D balanced (LAPACK dgebal,
/// job 'S'). A row or column that is zero off the diagonal is left unscaled
/// (its diagonal entry is an eigenvalue whatever the scaling).
Eigen::VectorXd balancingScales(const Eigen::MatrixXd& matrix);

/// The eigenvalues of matrix (square, finite), computed after balancing.
/// Throws std::runtime_error if the eigenvalue iteration does not converge.
Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& matrix);

}  // namespace rotordrop::direct
