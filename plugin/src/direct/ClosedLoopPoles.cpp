#include "rotordrop/direct/ClosedLoopPoles.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "rotordrop/direct/BalancedEigenvalues.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/direct/LevitatedLinearisation.h"

namespace rotordrop::direct {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
// A damped frequency below this fraction of the natural one (a damping
// ratio within 5e-13 of 1) is rounding of a real pole, not a resonance.
constexpr double kRealPoleRelativeImaginary = 1e-6;
}

ClosedLoopPoles closedLoopPoles(const ModelDescription& model, double speed_rad_s) {
  const LevitatedLinearisation linearisation = linearisedLevitatedMachine(model, speed_rad_s);
  // Balanced first: A mixes SI units whose entries span twelve decades, and
  // unbalanced the QR iteration alone moved the compressor's poles by 1e-5
  // of |lambda| (BalancedEigenvalues.h).
  return closedLoopPolesOf(balancedEigenvalues(linearisation.state_matrix), speed_rad_s);
}

ClosedLoopPoles closedLoopPolesWithSpinsHeld(const ModelDescription& model, double speed_rad_s) {
  ModelDescription frictionless = model;
  for (auto& contact : frictionless.ring_contacts) contact.friction_law = FrictionLaw::None;
  const LevitatedLinearisation linearisation =
      linearisedLevitatedMachine(frictionless, speed_rad_s);
  const DirectFormulation formulation(frictionless);
  std::vector<bool> held(formulation.stateSize(), false);
  for (int k = 0; k < formulation.bodyCount(); ++k) {
    held[formulation.positionOffset(k) + 2] = true;
    held[formulation.velocityOffset(k) + 2] = true;
  }
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < formulation.stateSize(); ++i)
    if (!held[i]) kept.push_back(i);
  Eigen::MatrixXd reduced(kept.size(), kept.size());
  for (std::size_t r = 0; r < kept.size(); ++r)
    for (std::size_t c = 0; c < kept.size(); ++c)
      reduced(r, c) = linearisation.state_matrix(kept[r], kept[c]);
  return closedLoopPolesOf(balancedEigenvalues(reduced), speed_rad_s);
}

std::vector<PolePair> matchPoles(const ClosedLoopPoles& reference, const ClosedLoopPoles& other) {
  std::vector<PolePair> pairs;
  std::vector<bool> taken(other.poles.size(), false);
  for (std::size_t r = 0; r < reference.poles.size() && pairs.size() < other.poles.size(); ++r) {
    const std::complex<double> lambda = reference.poles[r].eigenvalue_1_s;
    std::size_t nearest = 0;
    double distance = HUGE_VAL;
    for (std::size_t o = 0; o < other.poles.size(); ++o)
      if (!taken[o] && std::abs(other.poles[o].eigenvalue_1_s - lambda) < distance) {
        distance = std::abs(other.poles[o].eigenvalue_1_s - lambda);
        nearest = o;
      }
    taken[nearest] = true;
    pairs.push_back({r, nearest, distance / std::abs(lambda)});
  }
  return pairs;
}

ClosedLoopPoles closedLoopPolesOf(const Eigen::VectorXcd& eigenvalues, double speed_rad_s) {
  const Eigen::Index n = eigenvalues.size();
  ClosedLoopPoles result;
  result.speed_rad_s = speed_rad_s;
  result.state_count = static_cast<int>(n);
  // A zero eigenvalue of A (a free spin angle and rate, a state nothing
  // restores) comes out as rounding noise of the order of eps |A|, and a
  // pair of them (a Jordan block theta' = w, w' = 0) as its square root
  // (seen up to about 1e-3 1/s on the compressor); a rate of 1e-2 1/s, a
  // time constant of 100 s, is no pole of a machine on its bearings.
  const double largest = eigenvalues.cwiseAbs().maxCoeff();
  result.neutral_threshold_1_s = std::max(1e-2, 100 * std::sqrt(1e-16 * largest));
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    const std::complex<double> lambda = eigenvalues[i];
    const double magnitude = std::abs(lambda);
    if (magnitude < result.neutral_threshold_1_s) {
      ++result.neutral_count;
      continue;
    }
    // A double real pole (the x and y axes of a symmetric machine have the
    // same ones) comes out of the QR iteration as a pair split by rounding,
    // real +- i of order sqrt(eps) |lambda|: it is two real poles, not one
    // complex pair whose conjugate stands for it.
    const bool real = std::abs(lambda.imag()) <= kRealPoleRelativeImaginary * magnitude;
    if (!real && lambda.imag() < 0) continue;  // its conjugate stands for the pair
    ClosedLoopPole pole;
    pole.eigenvalue_1_s = real ? std::complex<double>(lambda.real(), 0.0) : lambda;
    pole.natural_frequency_Hz = magnitude / kTwoPi;
    pole.damped_frequency_Hz = lambda.imag() / kTwoPi;
    pole.damping_ratio = -lambda.real() / magnitude;
    pole.stable = lambda.real() < 0;
    result.poles.push_back(pole);
  }
  std::sort(result.poles.begin(), result.poles.end(),
            [](const ClosedLoopPole& a, const ClosedLoopPole& b) {
              return a.natural_frequency_Hz < b.natural_frequency_Hz;
            });
  return result;
}

}  // namespace rotordrop::direct
