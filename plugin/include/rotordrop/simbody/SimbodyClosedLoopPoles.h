#pragma once
// The closed-loop poles of a levitated machine as the Simbody plugin sees it:
// its system at the closed-loop static equilibrium (levitated, each
// controller's states where their rates vanish), linearised with the
// elements' Z states (SimbodyLinearization.h) at a spin speed, and the
// eigenvalues of that A classified as the direct engine's closed-loop poles
// are (ClosedLoopPoles.h). The same poles by an independent route: Simbody's
// multibody dynamics and the plugin's force elements, not the direct
// formulation. docs/modes.md, "Machines on controlled AMBs".

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <memory>
#include <vector>

#include <Simbody.h>

#include "rotordrop/direct/ClosedLoopPoles.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/SimbodyLinearization.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {

/// The Simbody system of a model's levitated machine with its control loops,
/// ready to linearise.
///
/// What is linearised: the model with nothing failing (its failures and
/// perturbations dropped) and no unbalance (a forcing, not part of the
/// homogeneous system whose poles these are), at the static equilibrium under
/// gravity found at rest with every element working, solved for the
/// coordinates and the controllers' states together
/// (SimbodyRotorModel::findStaticEquilibrium). The linearised state is
///  - every lateral and tilt coordinate and its rate
///    (SimbodyRotorModel::equilibriumCoordinates: nodes or lumped stations,
///    races, housings), and
///  - the elements' Z states the equilibrium solves for
///    (SimbodyRotorModel::equilibriumElementStates: a controlled AMB's coil
///    currents and, when its integral gain is not zero, its integrals),
///    taken generically, whatever an element's controller has.
/// Held at their equilibrium values, and so not in A, are
///  - the spin angles and rates (cyclic; the rate is the speed parameter).
///    This removes the torsion modes and the neutral spin eigenvalues that
///    the direct engine's full linearisation has;
///  - the contacts' friction anchors (no force while a contact is open,
///    checked) and any other unlisted Z state;
///  - a Z state the equilibrium does not solve for, such as the integral of
///    a controller without integral action: its rate is identically zero, so
///    its row of the full A is zero, the full A is block triangular, and
///    holding it removes exactly one zero eigenvalue and changes no other.
///    (A state whose rate depends on the others but feeds back into nothing
///    would be decoupled the other way, a zero column; the plugin's
///    controllers have none, and the equilibrium would list it.)
/// Races start at rest like the rotor (with every contact open, a race's
/// spin couples to none of the linearised states; the direct engine's
/// linearisation keeps their initial spin, and the two agree). Lumped and
/// flexible rotors alike.
class SimbodyClosedLoopModel {
 public:
  /// Builds the system and finds its equilibrium. Throws std::runtime_error
  /// if the equilibrium does not converge or a contact is closed there.
  explicit SimbodyClosedLoopModel(const ModelDescription& model);
  ~SimbodyClosedLoopModel();
  SimbodyClosedLoopModel(const SimbodyClosedLoopModel&) = delete;
  SimbodyClosedLoopModel& operator=(const SimbodyClosedLoopModel&) = delete;

  /// A = d[qdot; udot; zdot]/d[q; u; z] about the equilibrium with every
  /// station (every node of a flexible rotor) spinning at spin_rad_s.
  LinearizedSystem linearization(double spin_rad_s) const;

  /// The eigenvalues of linearization(spin_rad_s) as direct::closedLoopPolesOf
  /// lists them (natural and damped frequency, damping ratio, stable; the
  /// neutral ones counted). Throws std::runtime_error if the eigenvalues do
  /// not converge.
  direct::ClosedLoopPoles poles(double spin_rad_s) const;

  /// Size of the linearised state: 2 per coordinate, 1 per element state.
  int stateCount() const;
  /// The equilibrium state (at rest, spin 0), realized to Stage::Acceleration.
  const SimTK::State& equilibrium() const { return equilibrium_; }
  const SimbodyRotorModel& simbody() const { return *simbody_; }

 private:
  std::unique_ptr<SimbodyRotorModel> simbody_;
  SimTK::State equilibrium_;
  std::vector<GeneralizedCoordinate> coordinates_;
  std::vector<SimTK::ZIndex> element_states_;
};

}  // namespace rotordrop
