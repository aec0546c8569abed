#include "rotordrop/simbody/SimbodyLinearization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace rotordrop {

using namespace SimTK;

namespace {

struct Indices {
  std::vector<QIndex> q;
  std::vector<UIndex> u;
};

Indices systemIndices(const MultibodySystem& system, const State& state,
                      const std::vector<GeneralizedCoordinate>& coordinates) {
  system.realize(state, Stage::Model);
  Indices out;
  for (const auto& c : coordinates) {
    if (c.q >= c.body.getNumQ(state) || c.u >= c.body.getNumU(state) || c.q < 0 || c.u < 0)
      throw std::invalid_argument("coordinate '" + c.label + "' is not one of its body's");
    out.q.push_back(QIndex(c.body.getFirstQIndex(state) + c.q));
    out.u.push_back(UIndex(c.body.getFirstUIndex(state) + c.u));
  }
  return out;
}

Eigen::VectorXd accelerations(const MultibodySystem& system, const State& state,
                              const Indices& indices) {
  system.realize(state, Stage::Acceleration);
  const Vector& udot = state.getUDot();
  Eigen::VectorXd out(indices.u.size());
  for (std::size_t i = 0; i < indices.u.size(); ++i) out[i] = udot[indices.u[i]];
  return out;
}

}  // namespace

StaticEquilibriumResult solveStaticEquilibrium(const MultibodySystem& system, State& state,
                                               const std::vector<GeneralizedCoordinate>& coordinates,
                                               const StaticEquilibriumOptions& options) {
  return solveStaticEquilibrium(system, state, coordinates, {}, options);
}

StaticEquilibriumResult solveStaticEquilibrium(const MultibodySystem& system, State& state,
                                               const std::vector<GeneralizedCoordinate>& coordinates,
                                               const std::vector<SimTK::ZIndex>& element_states,
                                               const StaticEquilibriumOptions& options) {
  const Indices indices = systemIndices(system, state, coordinates);
  const int nq = static_cast<int>(coordinates.size());
  const int n = nq + static_cast<int>(element_states.size());
  // Unknown j < nq is q of coordinate j (residual its udot), the others the
  // listed Z states (residual their zdot).
  auto residualOf = [&](const State& s) {
    Eigen::VectorXd out = accelerations(system, s, indices);
    if (element_states.empty()) return out;
    out.conservativeResize(n);
    const Vector& zdot = s.getZDot();
    for (int k = nq; k < n; ++k) out[k] = zdot[element_states[k - nq]];
    return out;
  };
  auto unknown = [&](State& s, int j) -> Real& {
    return j < nq ? s.updQ()[indices.q[j]] : s.updZ()[element_states[j - nq]];
  };
  StaticEquilibriumResult result;
  Eigen::VectorXd residual = residualOf(state);
  if (n == 0) {
    result.converged = true;
    return result;
  }
  State work = state;
  Eigen::MatrixXd jacobian(n, n);
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    for (int j = 0; j < n; ++j) {
      const Real q0 = j < nq ? state.getQ()[indices.q[j]] : state.getZ()[element_states[j - nq]];
      unknown(work, j) = q0 + options.step;
      const Eigen::VectorXd plus = residualOf(work);
      unknown(work, j) = q0 - options.step;
      const Eigen::VectorXd minus = residualOf(work);
      unknown(work, j) = q0;
      jacobian.col(j) = (plus - minus) / (2 * options.step);
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(jacobian);
    if (lu.rank() < n)
      throw std::runtime_error(
          "static equilibrium: the stiffness seen by the listed coordinates is singular "
          "(a coordinate without any elastic support?)");
    Eigen::VectorXd correction = lu.solve(-residual);
    // Halve the step until the residual decreases (at most 30 times).
    Vector q_start = state.getQ();
    Vector z_start = state.getZ();
    const double start_norm = residual.norm();
    Eigen::VectorXd trial_residual;
    for (int halving = 0;; ++halving) {
      work.updQ() = q_start;
      if (!element_states.empty()) work.updZ() = z_start;
      for (int j = 0; j < n; ++j) unknown(work, j) += correction[j];
      trial_residual = residualOf(work);
      if (trial_residual.norm() < start_norm || halving == 30 ||
          correction.lpNorm<Eigen::Infinity>() <= options.tolerance)
        break;
      correction /= 2;
    }
    state.updQ() = work.getQ();
    if (!element_states.empty()) state.updZ() = work.getZ();
    residual = trial_residual;
    if (correction.lpNorm<Eigen::Infinity>() <= options.tolerance) {
      result.converged = true;
      break;
    }
  }
  result.iterations = std::min(result.iterations, options.max_iterations);
  system.realize(state, Stage::Acceleration);
  result.residual = residualOf(state).lpNorm<Eigen::Infinity>();
  return result;
}

LinearizedSystem linearize(const MultibodySystem& system, const State& state,
                           const std::vector<GeneralizedCoordinate>& coordinates,
                           const LinearizationOptions& options) {
  return linearize(system, state, coordinates, {}, options);
}

LinearizedSystem linearize(const MultibodySystem& system, const State& state,
                           const std::vector<GeneralizedCoordinate>& coordinates,
                           const std::vector<ZIndex>& element_states,
                           const LinearizationOptions& options) {
  const Indices indices = systemIndices(system, state, coordinates);
  const int n = static_cast<int>(coordinates.size());
  const int m = static_cast<int>(element_states.size());
  const int size = 2 * n + m;
  for (const ZIndex z : element_states)
    if (!z.isValid() || z >= state.getNZ())
      throw std::invalid_argument("element state " + std::to_string(int(z)) +
                                  " is not one of the state's " + std::to_string(state.getNZ()) +
                                  " Z states");
  LinearizedSystem out;
  out.coordinates = coordinates;
  out.element_states = element_states;
  out.A.resize(size, size);
  State work = state;
  auto rates = [&](const State& s) {
    system.realize(s, Stage::Acceleration);
    Eigen::VectorXd x(size);
    const Vector& qdot = s.getQDot();
    const Vector& udot = s.getUDot();
    for (int i = 0; i < n; ++i) {
      x[i] = qdot[indices.q[i]];
      x[n + i] = udot[indices.u[i]];
    }
    if (m > 0) {
      const Vector& zdot = s.getZDot();
      for (int k = 0; k < m; ++k) x[2 * n + k] = zdot[element_states[k]];
    }
    return x;
  };
  // Looked up again after each rates() call: realizing may not move the
  // state's storage, but nothing promises that it does not.
  auto variable = [&](int j) -> Real& {
    if (j < n) return work.updQ()[indices.q[j]];
    if (j < 2 * n) return work.updU()[indices.u[j - n]];
    return work.updZ()[element_states[j - 2 * n]];
  };
  for (int j = 0; j < size; ++j) {
    const double h = j < n ? options.position_step
                           : (j < 2 * n ? options.speed_step : options.element_state_step);
    const Real original = variable(j);
    variable(j) = original + h;
    const Eigen::VectorXd plus = rates(work);
    variable(j) = original - h;
    const Eigen::VectorXd minus = rates(work);
    variable(j) = original;
    out.A.col(j) = (plus - minus) / (2 * h);
  }
  return out;
}

}  // namespace rotordrop
