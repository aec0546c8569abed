#pragma once
// Static equilibrium and numerical linearisation of a Simbody system about a
// state, on a chosen list of generalized coordinates (qdot = u for each).

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "rotordrop/simbody/RotorNodeBody.h"

namespace rotordrop {

struct StaticEquilibriumOptions {
  int max_iterations = 50;
  /// Converged when the largest Newton correction is below this [m or rad].
  double tolerance = 1e-13;
  /// Central-difference step of the Jacobian [m or rad].
  double step = 1e-9;
};

struct StaticEquilibriumResult {
  bool converged = false;
  int iterations = 0;
  /// Largest |udot| of the listed coordinates at the result.
  double residual = 0;
};

/// Moves the listed coordinates of state to where their generalized
/// accelerations vanish, every other variable (speeds, spin angles, the
/// elements' own Z states, failure flags) as it is: Newton's method on
/// udot(q) = 0 with a central-difference Jacobian evaluated through Simbody
/// (so every force element, gravity, unbalance and velocity-dependent force
/// at the state's speeds takes part), each step halved until the residual
/// decreases (contacts make udot piecewise smooth). Leaves state realized to
/// Stage::Acceleration at the result.
StaticEquilibriumResult solveStaticEquilibrium(const SimTK::MultibodySystem& system,
                                               SimTK::State& state,
                                               const std::vector<GeneralizedCoordinate>& coordinates,
                                               const StaticEquilibriumOptions& options = {});
/// The same with element Z states as unknowns too (global indices into
/// State::getZ(); e.g. a controlled AMB's integral and coil currents), each
/// moved to where its zdot vanishes: the closed-loop equilibrium of a
/// levitated rotor. With an empty list, exactly the function above.
StaticEquilibriumResult solveStaticEquilibrium(const SimTK::MultibodySystem& system,
                                               SimTK::State& state,
                                               const std::vector<GeneralizedCoordinate>& coordinates,
                                               const std::vector<SimTK::ZIndex>& element_states,
                                               const StaticEquilibriumOptions& options = {});

/// The linearisation x_dot = A x of the listed coordinates about a state:
/// x = [q; u] of the n coordinates, A = d[qdot; udot]/d[q; u] (2n x 2n) by
/// central differences. Everything not listed is held at its value in the
/// state: that is how spin angles (cyclic) and spin rates (parameters of the
/// gyroscopic coupling) are excluded, and the contacts' friction anchors.
struct LinearizedSystem {
  Eigen::MatrixXd A;
  /// Row/column i < n is q of coordinates[i]; n + i is its u; 2n + k (the
  /// overload with element states) is element_states[k].
  std::vector<GeneralizedCoordinate> coordinates;
  std::vector<SimTK::ZIndex> element_states;
};

struct LinearizationOptions {
  double position_step = 1e-9;  // [m or rad]
  double speed_step = 1e-6;     // [m/s or rad/s]
  /// For the listed Z states; a controlled AMB's are in units of its bias
  /// current, of order 1 at most, so this is a millionth of their range.
  double element_state_step = 1e-6;  // [the Z state's unit]
};

LinearizedSystem linearize(const SimTK::MultibodySystem& system, const SimTK::State& state,
                           const std::vector<GeneralizedCoordinate>& coordinates,
                           const LinearizationOptions& options = {});

/// The same with element Z states in the state (global indices into
/// State::getZ(), e.g. SimbodyRotorModel::equilibriumElementStates): x =
/// [q; u; z] of the n coordinates and the m Z states, A = d[qdot; udot;
/// zdot]/dx ((2n + m) x (2n + m)) by central differences. The Z states not
/// listed are held like the other unlisted variables. With an empty list,
/// exactly the function above (the same A to the last bit).
LinearizedSystem linearize(const SimTK::MultibodySystem& system, const SimTK::State& state,
                           const std::vector<GeneralizedCoordinate>& coordinates,
                           const std::vector<SimTK::ZIndex>& element_states,
                           const LinearizationOptions& options = {});

}  // namespace rotordrop
