#pragma once
// The paper's integrator: classical fixed-step fourth-order Runge-Kutta.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

namespace rotordrop::direct {

/// Classical RK4 on an Eigen state vector. The stage vectors are allocated
/// once in the constructor, so stepping does not allocate. advanceTo() cuts
/// the span into the smallest number of equal steps not longer than the
/// nominal step, so that intervals end exactly on failure and output times.
///
/// System: any callable f(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt).
class RungeKutta4 {
 public:
  RungeKutta4(Eigen::Index state_size, double nominal_step_s)
      : step_s_(nominal_step_s),
        k1_(state_size), k2_(state_size), k3_(state_size), k4_(state_size), stage_(state_size) {
    if (!(nominal_step_s > 0)) throw std::invalid_argument("RK4 step must be positive");
  }

  double nominalStep() const { return step_s_; }
  long long steps() const { return steps_; }
  long long rhsEvaluations() const { return rhs_evaluations_; }

  /// One RK4 step of size h from (t, y); y is overwritten with y(t + h).
  template <class System>
  void step(System& f, double t, double h, Eigen::VectorXd& y) {
    f(t, y, k1_);
    stage_ = y + (0.5 * h) * k1_;
    f(t + 0.5 * h, stage_, k2_);
    stage_ = y + (0.5 * h) * k2_;
    f(t + 0.5 * h, stage_, k3_);
    stage_ = y + h * k3_;
    f(t + h, stage_, k4_);
    y += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    rhs_evaluations_ += 4;
    ++steps_;
  }

  /// Integrates from t to t_end (t is set to t_end exactly on return).
  template <class System>
  void advanceTo(System& f, double& t, Eigen::VectorXd& y, double t_end) {
    const double span = t_end - t;
    // A sliver left by rounding of two stop times that are equal in exact
    // arithmetic (e.g. 50000 * 2e-6 and 0.1) is not a step.
    if (!(span > 1e-13 * std::max(1.0, std::abs(t_end)))) {
      t = std::max(t, t_end);
      return;
    }
    // 1e-9 guards against 0.1/1e-5 = 10000.000000000002 producing an extra step.
    const long long count = std::max<long long>(1, static_cast<long long>(std::ceil(span / step_s_ - 1e-9)));
    const double t0 = t, h = span / static_cast<double>(count);
    for (long long i = 0; i < count; ++i) step(f, t0 + static_cast<double>(i) * h, h, y);
    t = t_end;
  }

  /// Nothing is carried between steps; present for symmetry with DormandPrince54.
  void stateChanged() {}

 private:
  double step_s_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, stage_;
  long long steps_ = 0;
  long long rhs_evaluations_ = 0;
};

}  // namespace rotordrop::direct
