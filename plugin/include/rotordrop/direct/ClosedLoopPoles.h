#pragma once
// The closed-loop poles of a levitated machine: the eigenvalues of the
// Jacobian A = df/dy of the direct formulation's first-order system
// dy/dt = f(t, y) (DirectFormulation.h) at its levitated static equilibrium,
// so that every element's internal states - a controlled magnetic bearing's
// integrals and coil currents - are in it beside the bodies' coordinates.
// A is taken by central differences, which needs nothing of an element but
// its f: the poles then include the controller's, and a loop that does not
// hold the rotor shows up as a pole with a positive real part
// (docs/modes.md, "Machines on controlled AMBs").

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::direct {

/// One eigenvalue of the linearised closed loop. Of a complex pair only the
/// one with Im >= 0 is listed.
struct ClosedLoopPole {
  std::complex<double> eigenvalue_1_s;
  /// |lambda| / (2 pi) [Hz].
  double natural_frequency_Hz = 0;
  /// Im(lambda) / (2 pi) [Hz]; 0 for a real pole.
  double damped_frequency_Hz = 0;
  /// -Re(lambda) / |lambda| [-]: 1 for a decaying real pole, -1 for a growing one.
  double damping_ratio = 0;
  /// Re(lambda) < 0.
  bool stable = false;
};

/// The poles of a machine at one spin speed, and the neutral ones left out.
struct ClosedLoopPoles {
  double speed_rad_s = 0;
  /// Ascending natural frequency; every pole with |lambda| above the
  /// neutral threshold.
  std::vector<ClosedLoopPole> poles;
  /// Eigenvalues with |lambda| below neutral_threshold_1_s, counted but not
  /// listed: the free spin angle and spin rate of each body (a rigid
  /// rotation, lambda = 0 twice) and any state nothing restores (a friction
  /// state of an open contact). Complex pairs count twice.
  int neutral_count = 0;
  double neutral_threshold_1_s = 0;
  /// Size of the linearised state (the direct formulation's).
  int state_count = 0;
};

/// The closed-loop poles of model (validated by the reader) with every
/// station spinning at speed_rad_s, linearised about the levitated static
/// equilibrium (DirectFormulation::staticEquilibrium: every element working,
/// rates zero, the controllers' integrals carrying the static load, the
/// one the engines start from with start="equilibrium"); races keep their
/// own initial spin. The unbalance is left out (a forcing, not part of the
/// poles), and so are failures (the machine before anything fails).
/// Each state is stepped by 1e-6 of its scale (DirectFormulation::stateScales)
/// both ways. Throws std::runtime_error if a contact is closed at that
/// equilibrium (the machine rests on it, it is not levitated) or if there is
/// no equilibrium.
/// (The linearisation is LevitatedLinearisation.h's.)
ClosedLoopPoles closedLoopPoles(const ModelDescription& model, double speed_rad_s);

/// The same closed loop with every body's spin angle and rate held and the
/// contacts frictionless (no friction states): the state set the Simbody
/// plugin's linearisation takes (SimbodyClosedLoopModel), so that the two
/// engines' poles correspond one to one (`rotordrop modes --engine both`).
/// It lacks the torsion modes and the neutral spin eigenvalues.
ClosedLoopPoles closedLoopPolesWithSpinsHeld(const ModelDescription& model, double speed_rad_s);

/// One pole of a reference set and the pole of another set it is paired
/// with, and |lambda_other - lambda_reference| / |lambda_reference|.
struct PolePair {
  std::size_t reference = 0;
  std::size_t other = 0;
  double relative_difference = 0;
};

/// Pairs each pole of `reference`, in its order, with the nearest pole of
/// `other` not yet taken (the two engines' poles of one machine, whose
/// differences are far below the poles' spacing; the x and y axes' double
/// poles pair either way round). Pairs min(sizes) poles; a pole left over on
/// either side means the sets differ.
std::vector<PolePair> matchPoles(const ClosedLoopPoles& reference, const ClosedLoopPoles& other);

/// The poles of a linearised machine from the eigenvalues of its A (all of
/// them, n = the state count): the neutral ones counted, the rest listed as
/// above. What closedLoopPoles does after the linearisation, for whoever
/// has the eigenvalues already (LoopStabilityMargins.h).
ClosedLoopPoles closedLoopPolesOf(const Eigen::VectorXcd& eigenvalues, double speed_rad_s);

}  // namespace rotordrop::direct
