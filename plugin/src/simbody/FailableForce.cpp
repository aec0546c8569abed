#include "rotordrop/simbody/FailableForce.h"

#include <stdexcept>

namespace rotordrop {

using namespace SimTK;

bool FailableForceImplementation::isFailed(const State& state) const {
  // Asked in every evaluation of every element: the variable is this
  // element's own Value<bool> (realizeTopology), so the checked downcast, a
  // dynamic_cast in a Simbody built without NDEBUG, would buy nothing.
  return static_cast<const Value<bool>&>(
             state.getDiscreteVariable(subsystemIndex(), failed_index_)).get();
}

void FailableForceImplementation::setFailed(State& state, bool failed) const {
  Value<bool>::updDowncast(state.updDiscreteVariable(subsystemIndex(), failed_index_)) = failed;
}

void FailableForceImplementation::applyFailure(State& state, const FailureEvent&) const {
  setFailed(state, true);
}

void FailableForceImplementation::realizeTopology(State& state) const {
  failed_index_ = state.allocateDiscreteVariable(subsystemIndex(), Stage::Dynamics,
                                                 new Value<bool>(false));
  allocateElementState(state);
}

void FailableForceImplementation::calcForce(const State& state,
                                            Vector_<SpatialVec>& bodyForces,
                                            Vector_<Vec3>&, Vector&) const {
  if (isFailed(state)) {
    calcFailedForce(state, bodyForces);
    return;
  }
  calcWorkingForce(state, bodyForces);
}

Real FailableForceImplementation::calcPotentialEnergy(const State& state) const {
  return isFailed(state) ? 0 : calcWorkingPotentialEnergy(state);
}

bool FailableForce::isInstance(const Force& force) {
  if (!Force::Custom::isInstanceOf(force)) return false;
  // Handles carry no data, so viewing any Custom handle as a FailableForce is
  // layout-safe; the implementation's dynamic type decides what it really is.
  const auto& handle = static_cast<const FailableForce&>(force);
  return dynamic_cast<const FailableForceImplementation*>(&handle.getImplementation()) != nullptr;
}

const FailableForce& FailableForce::downcast(const Force& force) {
  if (!isInstance(force))
    throw std::invalid_argument("force is not a rotordrop failable force element");
  return static_cast<const FailableForce&>(force);
}

const FailableForceImplementation& FailableForce::failableImplementation() const {
  return static_cast<const FailableForceImplementation&>(getImplementation());
}

bool FailableForce::isFailed(const State& state) const {
  return failableImplementation().isFailed(state);
}

void FailableForce::setFailed(State& state, bool failed) const {
  failableImplementation().setFailed(state, failed);
}

void FailableForce::applyFailure(State& state, const FailureEvent& failure) const {
  failableImplementation().applyFailure(state, failure);
}

}  // namespace rotordrop
