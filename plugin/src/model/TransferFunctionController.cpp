#include "rotordrop/model/TransferFunctionController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotordrop {

TransferFunctionController::TransferFunctionController(const std::vector<double>& numerator,
                                                       const std::vector<double>& denominator,
                                                       double output_unit,
                                                       double fallback_rate_1_s) {
  if (denominator.empty() || denominator.front() == 0 || numerator.empty() ||
      numerator.size() > denominator.size())
    throw std::invalid_argument("transfer function: needs a_n != 0 and a proper C(s) (m <= n)");
  n_ = static_cast<int>(denominator.size()) - 1;
  const double a_n = denominator.front();
  // Coefficient of s^k, k = 0 ... n (the files list them highest first).
  std::vector<double> alpha(n_ + 1, 0.0), beta(n_ + 1, 0.0);
  for (int k = 0; k <= n_; ++k) alpha[k] = denominator[n_ - k] / a_n;
  const int m = static_cast<int>(numerator.size()) - 1;
  for (int k = 0; k <= m; ++k) beta[k] = numerator[m - k] / a_n;
  d_ = beta[n_];
  omega_ = 0;
  for (int k = 0; k < n_; ++k) omega_ = std::max(omega_, std::pow(std::abs(alpha[k]), 1.0 / (n_ - k)));
  if (!(omega_ > 0)) omega_ = fallback_rate_1_s;
  alpha_.assign(alpha.begin(), alpha.begin() + n_);
  input_gain_.resize(n_);
  unit_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    input_gain_[k] = beta[k] - d_ * alpha[k];
    unit_[k] = output_unit * std::pow(omega_, n_ - 1 - k);
  }
}

double TransferFunctionController::output(const double* state, double input) const {
  if (n_ == 0) return d_ * input;
  return unit_[n_ - 1] * state[n_ - 1] + d_ * input;
}

void TransferFunctionController::rates(const double* state, double input, double* rate) const {
  if (n_ == 0) return;
  const double last = unit_[n_ - 1] * state[n_ - 1];  // w_{n-1}
  for (int i = 0; i < n_; ++i) {
    double w_dot = -alpha_[i] * last + input_gain_[i] * input;
    if (i > 0) w_dot += unit_[i - 1] * state[i - 1];
    rate[i] = w_dot / unit_[i];
  }
}

}  // namespace rotordrop
