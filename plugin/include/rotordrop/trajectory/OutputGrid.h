#pragma once
// The output times of a run and the rule both engines use to take them from
// their steps: samples at k * output_interval (by multiplication, so they do
// not drift) up to the end time, each taken from the step that contains it.

#include <algorithm>
#include <cmath>

namespace rotordrop {

/// Output times 0, dt, 2 dt, ... up to the end (the end itself is sampled
/// by the engine if it is off the grid).
class OutputGrid {
 public:
  OutputGrid(double end_time_s, double output_interval_s)
      : end_s_(end_time_s),
        interval_s_(output_interval_s),
        count_(static_cast<long long>(std::floor(end_time_s / output_interval_s + 1e-9)) + 1) {}

  long long count() const { return count_; }
  double time(long long k) const { return std::min(end_s_, static_cast<double>(k) * interval_s_); }
  /// Progress is reported about every hundredth sample.
  bool reportsProgress(long long k) const { return k % std::max<long long>(1, count_ / 100) == 0; }

  /// Two stop times equal up to the rounding of their arithmetic: an output
  /// time within that of a step end is the step end, so the sample at an
  /// event time is the state just before the event.
  static bool sameTime(double a, double b) {
    return std::abs(a - b) <= 1e-13 * std::max(1.0, std::abs(b));
  }

  /// Calls take(k, t_output, at_step_end) for each output time not yet taken
  /// up to a step that ends at step_end_s: at_step_end says the sample is the
  /// step end's state itself, otherwise it is to be interpolated.
  template <class Take>
  void takeUpTo(double step_end_s, Take&& take) {
    while (next_ < count_ && (time(next_) <= step_end_s || sameTime(time(next_), step_end_s))) {
      const double t_output = time(next_);
      take(next_, t_output, sameTime(t_output, step_end_s) || t_output >= step_end_s);
      ++next_;
    }
  }

 private:
  double end_s_, interval_s_;
  long long count_;
  long long next_ = 0;
};

/// Weights of the cubic Hermite interpolant at s = (t - t0) / h in [0, 1]:
/// y(t) = h00 y0 + h10 h y0' + h01 y1 + h11 h y1'. Third order; what
/// Simbody's integrators and the RK4 engine interpolate with.
struct CubicHermiteWeights {
  double h00, h10, h01, h11;
};

inline CubicHermiteWeights cubicHermiteWeights(double s) {
  return {(1 + 2 * s) * (1 - s) * (1 - s), s * (1 - s) * (1 - s), s * s * (3 - 2 * s),
          s * s * (s - 1)};
}

}  // namespace rotordrop
