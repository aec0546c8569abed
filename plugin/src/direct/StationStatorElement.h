#pragma once
// The shape the direct engine's bearing-like elements share: a planar force
// between one rotor station and its stator, the ground or the point of a
// housing at the station's axial position.

#include <string>
#include <vector>

#include "DirectElementFactory.h"

namespace rotordrop::direct {

/// A PlanarForceElement on a station (its body, resolved by name) with its
/// stator: its law's force() acts on the station and its reaction on the
/// housing point (the ground takes it when there is no housing). A law
/// writes force(), potentialEnergy() and what else it has.
class StationStatorElement : public PlanarForceElement {
 public:
  StationStatorElement(const ElementSetUp& setup, const std::string& name,
                       const std::string& station, const std::string& housing)
      : PlanarForceElement(name),
        body_(setup.station(station, name)),
        stator_(setup.housingPoint(housing, setup.model().stations[body_].position_m)) {}

  void addForces(const ElementStateView& state, const ElementForceView& forces) const override {
    double fx, fy;
    force(state, fx, fy);
    forces.addBodyForce(body_, fx, fy, 0.0);
    if (stator_.housing >= 0) forces.addHousingForce(stator_, -fx, -fy);
  }
  void actedOnBodies(std::vector<int>& bodies) const override { bodies.push_back(body_); }

 protected:
  int body() const { return body_; }
  /// (x, y, xdot, ydot) of the station relative to its stator.
  Eigen::Vector4d relativeMotion(const ElementStateView& state) const {
    return state.relativeToStator(body_, stator_);
  }

 private:
  int body_;
  HousingPoint stator_;
};

}  // namespace rotordrop::direct
