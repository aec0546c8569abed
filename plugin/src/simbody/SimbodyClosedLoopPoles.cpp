#include "rotordrop/simbody/SimbodyClosedLoopPoles.h"

#include <stdexcept>
#include <string>

#include "LevitatedAtRest.h"
#include "rotordrop/direct/BalancedEigenvalues.h"

namespace rotordrop {

using namespace SimTK;

SimbodyClosedLoopModel::SimbodyClosedLoopModel(const ModelDescription& model) {
  simbody_ = std::make_unique<SimbodyRotorModel>(detail::levitatedAtRest(model));
  equilibrium_ = simbody_->makeInitialState();
  // A lumped rotor without a controlled AMB is not moved to its equilibrium
  // by makeInitialState; every machine is linearised about one here.
  if (!simbody_->description().hasFlexibleRotor() &&
      simbody_->description().controlled_magnetic_bearings.empty()) {
    const StaticEquilibriumResult result = simbody_->findStaticEquilibrium(equilibrium_);
    if (!result.converged)
      throw std::runtime_error("the static equilibrium of the machine did not converge in " +
                               std::to_string(result.iterations) + " Newton iterations");
  }
  simbody_->system().realize(equilibrium_, Stage::Acceleration);
  detail::requireOpenContacts(*simbody_, equilibrium_, "its linearisation");
  coordinates_ = simbody_->equilibriumCoordinates();
  element_states_ = simbody_->equilibriumElementStates(equilibrium_);
}

SimbodyClosedLoopModel::~SimbodyClosedLoopModel() = default;

int SimbodyClosedLoopModel::stateCount() const {
  return static_cast<int>(2 * coordinates_.size() + element_states_.size());
}

LinearizedSystem SimbodyClosedLoopModel::linearization(double spin_rad_s) const {
  State state = equilibrium_;
  for (const auto& node : simbody_->nodes()) node.setU(state, RotorNodeBody::Spin, spin_rad_s);
  // A lumped station's Planar mobilizer: u = (spin rate, xdot, ydot).
  for (const auto& station : simbody_->stations())
    state.updU()[station.getFirstUIndex(state)] = spin_rad_s;
  simbody_->system().realize(state, Stage::Velocity);
  return linearize(simbody_->system(), state, coordinates_, element_states_);
}

direct::ClosedLoopPoles SimbodyClosedLoopModel::poles(double spin_rad_s) const {
  const LinearizedSystem linear = linearization(spin_rad_s);
  if (!linear.A.allFinite())
    throw std::runtime_error("the Simbody linearisation of the levitated machine is not finite");
  // Balanced: A's entries range from 1 (the qdot = u block) to the stiff
  // beams' k/m of 1e12 1/s^2 (BalancedEigenvalues.h).
  return direct::closedLoopPolesOf(direct::balancedEigenvalues(linear.A), spin_rad_s);
}

}  // namespace rotordrop
