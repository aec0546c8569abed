#pragma once
// A controlled AMB's transfer-function controller y = C(s) u realised as a
// state-space system that both engines integrate as element states
// (docs/theory.md, "Transfer-function controller"). Like AmbFaultState.h it
// is the one writing of a law the two engines share: the direct element
// keeps the states in y, the Simbody element in Z.

#include <vector>

namespace rotordrop {

/// The highest order n of a controller's denominator the reader accepts:
/// the engines keep each axis's states in fixed arrays (no allocation in the
/// right-hand side), and a controller beyond eighth order is a design-tool
/// export, not a model of an AMB's loop.
inline constexpr int kMaxTransferFunctionOrder = 8;

/// C(s) = (b_m s^m + ... + b_0) / (a_n s^n + ... + a_0), m <= n, a_n != 0,
/// in the observable canonical form: with alpha_k = a_k / a_n, beta_k =
/// b_k / a_n (0 above m), the feedthrough d = beta_n and w_0 ... w_{n-1},
///   w_0'  = -alpha_0 w_{n-1} + (beta_0 - d alpha_0) u
///   w_i'  = w_{i-1} - alpha_i w_{n-1} + (beta_i - d alpha_i) u
///   y     = w_{n-1} + d u.
/// The states are kept scaled, s_i = w_i / (unit omega^(n-1-i)): unit is
/// the output's scale (an AMB's bias current) and omega the controller's
/// own rate (the largest |alpha_k|^(1/(n-k)), which bounds its poles), so
/// that every state is of the output's size and the integrators and the
/// equilibrium solvers see them on one scale. A C(s) without dynamics (n =
/// 0) is a pure gain y = d u with no states.
class TransferFunctionController {
 public:
  TransferFunctionController() = default;
  /// Coefficients highest power first; fallback_rate_1_s is omega when the
  /// denominator is s^n (no alpha_k to take it from).
  TransferFunctionController(const std::vector<double>& numerator,
                             const std::vector<double>& denominator, double output_unit,
                             double fallback_rate_1_s);

  int stateCount() const { return n_; }
  /// y at the (scaled) states and input u.
  double output(const double* state, double input) const;
  /// The scaled states' rates at the states and input u.
  void rates(const double* state, double input, double* rate) const;
  /// The controller's own rate omega [1/s] (the states' time scale); its
  /// poles lie within 2 omega of the origin (Fujiwara's bound).
  double rate_1_s() const { return omega_; }
  /// The feedthrough d = C(infinity).
  double feedthrough() const { return d_; }

 private:
  int n_ = 0;
  double d_ = 0, omega_ = 1;
  std::vector<double> alpha_, input_gain_;  // alpha_k and beta_k - d alpha_k, k < n
  std::vector<double> unit_;                // w_i = unit_i s_i
};

}  // namespace rotordrop
