#pragma once
// Lateral (x-y) kinematics of body points, shared by the force elements.
// Rotor axis is Ground z; lateral quantities are Ground x-y components.

#include <Simbody.h>

namespace rotordrop::detail {

struct PlanarPointMotion {
  SimTK::Vec2 position;  // relative to the reference point
  SimTK::Vec2 velocity;
};

inline SimTK::Vec2 lateral(const SimTK::Vec3& v) { return {v[0], v[1]}; }
inline SimTK::Vec3 spatial(const SimTK::Vec2& v) { return {v[0], v[1], 0}; }

inline PlanarPointMotion planarMotion(const SimTK::State& state,
                                      const SimTK::MobilizedBody& body,
                                      const SimTK::Vec3& station_in_body,
                                      const SimTK::Vec3& reference_in_ground) {
  return {lateral(body.findStationLocationInGround(state, station_in_body) -
                  reference_in_ground),
          lateral(body.findStationVelocityInGround(state, station_in_body))};
}

inline double spinRate(const SimTK::State& state, const SimTK::MobilizedBody& body) {
  return body.getBodyAngularVelocity(state)[2];
}

}  // namespace rotordrop::detail
