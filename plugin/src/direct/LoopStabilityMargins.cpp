#include "rotordrop/direct/LoopStabilityMargins.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "rotordrop/direct/BalancedEigenvalues.h"
#include "rotordrop/direct/ClosedLoopPoles.h"

namespace rotordrop::direct {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kPi = 3.14159265358979323846;

// A pole whose damping ratio is below this makes a resonance narrower than
// a log grid of a few hundred points per decade resolves: its damped
// frequency and a few points about it join the grid.
constexpr double kLightlyDamped = 0.2;

/// Root of a function with opposite signs at two frequencies, by bisection
/// in log f (the crossings of a loop's response spread evenly in log f).
double bisect(const std::function<double(double)>& g, double a_Hz, double b_Hz) {
  double ga = g(a_Hz);
  for (int i = 0; i < 200 && b_Hz - a_Hz > 1e-13 * b_Hz; ++i) {
    const double mid = std::sqrt(a_Hz * b_Hz);
    const double gm = g(mid);
    if (gm == 0) return mid;
    if ((gm < 0) == (ga < 0)) {
      a_Hz = mid;
      ga = gm;
    } else {
      b_Hz = mid;
    }
  }
  return std::sqrt(a_Hz * b_Hz);
}

/// Maximum of a function on [a, b] (one peak inside) by golden-section
/// search in log f; returns the frequency.
double goldenMaximum(const std::function<double(double)>& g, double a_Hz, double b_Hz) {
  const double ratio = 0.61803398874989484820;
  double a = std::log(a_Hz), b = std::log(b_Hz);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double gc = g(std::exp(c)), gd = g(std::exp(d));
  for (int i = 0; i < 200 && b - a > 1e-13; ++i) {
    if (gc > gd) {
      b = d;
      d = c;
      gd = gc;
      c = b - ratio * (b - a);
      gc = g(std::exp(c));
    } else {
      a = c;
      c = d;
      gc = gd;
      d = a + ratio * (b - a);
      gd = g(std::exp(d));
    }
  }
  return std::exp(0.5 * (a + b));
}

/// arg L + 180 deg wrapped to (-180, 180] [deg].
double phaseFromMinusOne_deg(std::complex<double> open_loop) {
  double phase = std::arg(open_loop) + kPi;  // (0, 2 pi]
  if (phase > kPi) phase -= 2 * kPi;
  return phase * 180 / kPi;
}

/// The grid's frequencies: the log points, and about each lightly damped
/// pole (sigma + j omega) its damped frequency and the points omega +-
/// {1/2, 1, 2, 4} |sigma|, all within [from, to], ascending.
std::vector<double> gridFrequencies(const FrequencyGrid& grid, const std::vector<Eigen::VectorXcd>& poles) {
  std::vector<double> f;
  const double ratio = std::log(grid.to_Hz / grid.from_Hz);
  for (int i = 0; i < grid.points; ++i)
    f.push_back(grid.from_Hz * std::exp(ratio * i / (grid.points - 1)));
  f.back() = grid.to_Hz;
  for (const auto& set : poles)
    for (Eigen::Index i = 0; i < set.size(); ++i) {
      const std::complex<double> p = set[i];
      if (!(p.imag() > 0) || !(std::abs(p.real()) < kLightlyDamped * std::abs(p))) continue;
      const double centre = p.imag() / kTwoPi, width = std::abs(p.real()) / kTwoPi;
      for (double k : {-4.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 4.0}) {
        const double at = centre + k * width;
        if (at > grid.from_Hz && at < grid.to_Hz) f.push_back(at);
      }
    }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

LoopMargins loopMargins(const LoopFrequencyResponse& response, int l, const std::vector<double>& f,
                        const FrequencyGrid& grid) {
  LoopMargins margins;
  margins.element = response.loop(l).element;
  margins.axis = response.loop(l).axis;

  std::vector<std::complex<double>> open(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) open[i] = response.openLoop(l, f[i]);
  const auto imaginary = [&](double at) { return response.openLoop(l, at).imag(); };
  const auto logMagnitude = [&](double at) { return std::log(std::abs(response.openLoop(l, at))); };

  // Phase crossovers: L real and negative. Each is a gain k = 1 / |L| at
  // which 1 + k L has a root on the imaginary axis; the nominal closed loop
  // being stable, it stays so for k between the nearest ones below and
  // above 1, since its poles move continuously with k.
  std::vector<std::pair<double, double>> phase_crossovers;  // (1 / |L|, f)
  // At 0 Hz a real system's L is real: negative and finite when the loop
  // has no integral action (its phase then tends to -180 deg). Seen at a
  // hundredth of the grid's start, where the phase has settled to its limit.
  const std::complex<double> dc = response.openLoop(l, 1e-2 * grid.from_Hz);
  if (dc.real() < 0 && std::abs(dc.imag()) < 1e-3 * std::abs(dc))
    phase_crossovers.push_back({1 / std::abs(dc), 0.0});
  int gain_crossovers = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    const std::complex<double> a = open[i], b = open[i + 1];
    if ((a.imag() < 0) != (b.imag() < 0)) {
      const double at = bisect(imaginary, f[i], f[i + 1]);
      const std::complex<double> crossing = response.openLoop(l, at);
      if (crossing.real() < 0) phase_crossovers.push_back({1 / std::abs(crossing), at});
    }
    if ((std::abs(a) < 1) != (std::abs(b) < 1)) {
      const double at = bisect(logMagnitude, f[i], f[i + 1]);
      const double phase = phaseFromMinusOne_deg(response.openLoop(l, at));
      ++gain_crossovers;
      if (!margins.phase_margin_deg.found || std::abs(phase) < std::abs(margins.phase_margin_deg.value))
        margins.phase_margin_deg = {true, phase, at};
    }
  }
  margins.gain_crossover_count = gain_crossovers;
  margins.phase_crossover_count = static_cast<int>(phase_crossovers.size());
  for (const auto& [gain, at] : phase_crossovers) {
    const double dB = 20 * std::log10(gain);
    Margin& margin = gain < 1 ? margins.gain_reduction_dB : margins.gain_increase_dB;
    if (!margin.found || std::abs(dB) < std::abs(margin.value)) margin = {true, dB, at};
  }

  // The sensitivity peak: the largest grid value, refined between its
  // neighbours (the points added about the poles keep a narrow peak from
  // falling between two points).
  std::size_t peak = 0;
  double peak_value = 0;
  margins.sensitivity_magnitude.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double s = std::abs(1.0 / (1.0 + open[i]));
    margins.sensitivity_magnitude[i] = s;
    if (s > peak_value) {
      peak_value = s;
      peak = i;
    }
  }
  margins.peak_sensitivity_frequency_Hz = f[peak];
  if (peak > 0 && peak + 1 < f.size()) {
    const auto magnitude = [&](double at) { return std::abs(response.sensitivity(l, at)); };
    const double at = goldenMaximum(magnitude, f[peak - 1], f[peak + 1]);
    if (magnitude(at) > peak_value) {
      peak_value = magnitude(at);
      margins.peak_sensitivity_frequency_Hz = at;
    }
  }
  margins.peak_sensitivity = peak_value;
  margins.zone = sensitivityZone(peak_value);
  return margins;
}

}  // namespace

LoopFrequencyResponse::LoopFrequencyResponse(LevitatedLinearisation linearisation)
    : linearisation_(std::move(linearisation)) {
  // A = D A' D^-1 balanced, A' = U R U^*: C (s - A)^-1 B = (C D U) (s - R)^-1 (U^* D^-1 B).
  // Balanced first (BalancedEigenvalues.h): the entries span twenty orders
  // of magnitude, and an orthogonal reduction's error of eps |A| would
  // swamp the small ones.
  const Eigen::VectorXd d = balancingScales(linearisation_.state_matrix);
  const Eigen::MatrixXd balanced =
      d.cwiseInverse().asDiagonal() * linearisation_.state_matrix * d.asDiagonal();
  const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(balanced.cast<std::complex<double>>());
  if (schur.info() != Eigen::Success)
    throw std::runtime_error("the Schur form of the linearised machine did not converge");
  triangular_ = schur.matrixT();
  const Eigen::MatrixXd scaled_inputs = d.cwiseInverse().asDiagonal() * linearisation_.input_matrix;
  const Eigen::MatrixXd scaled_outputs = linearisation_.output_matrix * d.asDiagonal();
  inputs_ = schur.matrixU().adjoint() * scaled_inputs.cast<std::complex<double>>();
  outputs_ = scaled_outputs.cast<std::complex<double>>() * schur.matrixU();
  eigenvalues_ = triangular_.diagonal();
}

std::complex<double> LoopFrequencyResponse::closedLoop(int l, double frequency_Hz) const {
  // (s - R) x = U^* b by back substitution, column by column (R is stored
  // by columns), then T = (C U) x.
  const std::complex<double> s(0, kTwoPi * frequency_Hz);
  const Eigen::Index n = triangular_.rows();
  Eigen::VectorXcd x = inputs_.col(l);
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    x[j] /= s - triangular_(j, j);
    const std::complex<double> xj = x[j];
    for (Eigen::Index i = 0; i < j; ++i) x[i] += triangular_(i, j) * xj;
  }
  return outputs_.row(l) * x;
}

std::complex<double> LoopFrequencyResponse::openLoop(int l, double frequency_Hz) const {
  const std::complex<double> t = closedLoop(l, frequency_Hz);
  return -t / (1.0 + t);
}

std::complex<double> LoopFrequencyResponse::sensitivity(int l, double frequency_Hz) const {
  return 1.0 + closedLoop(l, frequency_Hz);
}

Eigen::VectorXcd LoopFrequencyResponse::openLoopEigenvalues(int l) const {
  const Eigen::MatrixXd open = linearisation_.state_matrix -
                               linearisation_.input_matrix.col(l) * linearisation_.output_matrix.row(l);
  return balancedEigenvalues(open);
}

char sensitivityZone(double peak_sensitivity) {
  if (peak_sensitivity <= 3) return 'A';
  if (peak_sensitivity <= 4) return 'B';
  if (peak_sensitivity <= 5) return 'C';
  return 'D';
}

StabilityMargins stabilityMargins(const LoopFrequencyResponse& response, const FrequencyGrid& grid) {
  if (!(grid.from_Hz > 0) || !(grid.to_Hz > grid.from_Hz) || grid.points < 2)
    throw std::invalid_argument("stability margins: the frequency grid needs 0 < from < to and 2 points or more");
  StabilityMargins result;
  result.speed_rad_s = response.linearisation().speed_rad_s;
  result.grid = grid;
  const ClosedLoopPoles poles = closedLoopPolesOf(response.closedLoopEigenvalues(), result.speed_rad_s);
  result.closed_loop_stable = true;
  for (const auto& pole : poles.poles)
    if (!pole.stable) {
      result.closed_loop_stable = false;
      result.unstable_eigenvalue_count += pole.damped_frequency_Hz > 0 ? 2 : 1;
    }
  std::vector<Eigen::VectorXcd> pole_sets{response.closedLoopEigenvalues()};
  if (result.closed_loop_stable)
    for (int l = 0; l < response.loopCount(); ++l) pole_sets.push_back(response.openLoopEigenvalues(l));
  const std::vector<double> f = gridFrequencies(grid, pole_sets);
  result.evaluated_frequencies = static_cast<int>(f.size());
  if (result.closed_loop_stable) result.frequencies_Hz = f;
  for (int l = 0; l < response.loopCount(); ++l) {
    if (result.closed_loop_stable) {
      result.loops.push_back(loopMargins(response, l, f, grid));
    } else {
      LoopMargins unstable;
      unstable.element = response.loop(l).element;
      unstable.axis = response.loop(l).axis;
      result.loops.push_back(unstable);
    }
  }
  return result;
}

StabilityMargins loopStabilityMargins(const ModelDescription& model, double speed_rad_s,
                                      const FrequencyGrid& grid) {
  if (model.controlled_magnetic_bearings.empty())
    throw std::invalid_argument(
        "stability margins: the model has no control loop (no <controlled_magnetic_bearing>)");
  return stabilityMargins(LoopFrequencyResponse(linearisedLevitatedMachine(model, speed_rad_s)), grid);
}

}  // namespace rotordrop::direct
