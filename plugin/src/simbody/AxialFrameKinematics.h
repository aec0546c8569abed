#pragma once
// Lateral kinematics of body points relative to an axial reference frame,
// shared by the force elements. A ring, stator or housing body defines the
// frame: its z axis is the axis the element acts around, its centre point the
// origin of the lateral plane. Lateral quantities are the components
// perpendicular to that axis; spin rates are angular-velocity components
// along it. Everything is expressed in Ground.
//
// For the paper's planar rig (every body on a MobilizedBody::Planar from
// Ground, axes along Ground z, rotations about z only) the axis is exactly
// (0, 0, 1), so removing the axial part and projecting onto it only adds
// exact zeros: the results are bit-identical to taking Ground x-y components,
// which keeps chaotic drop trajectories unchanged.

#include <Simbody.h>

namespace rotordrop::detail {

inline SimTK::Vec2 lateral(const SimTK::Vec3& v) { return {v[0], v[1]}; }
inline SimTK::Vec3 spatial(const SimTK::Vec2& v) { return {v[0], v[1], 0}; }

/// The part of v perpendicular to the unit vector axis.
inline SimTK::Vec3 perpendicular(const SimTK::Vec3& v, const SimTK::Vec3& axis) {
  return v - (~v * axis) * axis;
}

/// One body's pose (Position stage), read from the State once for all the
/// uses an element makes of it in one evaluation: every MobilizedBody
/// accessor looks the State's cache up anew, which a Simbody built without
/// NDEBUG (Debian's) pays with dynamic_casts, about 240 instructions a call.
/// The station helpers repeat MobilizedBody's own expressions term by term
/// (findStationLocationInGround, findStationAtGroundPoint,
/// applyForceToBodyPoint, applyBodyTorque), so they give the same bits. The
/// references point into the State's cache: use it within one evaluation.
/// Ground is not looked up: its pose is the identity and its velocity zero,
/// exactly what Simbody's cache holds for it.
class BodyPose {
 public:
  BodyPose(const SimTK::State& state, const SimTK::MobilizedBody& body)
      : index_(body.getMobilizedBodyIndex()),
        X_GB_(isGround() ? &groundPose() : &body.getBodyTransform(state)) {}

  bool isGround() const { return index_ == SimTK::GroundIndex; }

  const SimTK::Rotation& rotation() const { return X_GB_->R(); }
  const SimTK::Vec3& origin() const { return X_GB_->p(); }
  SimTK::Vec3 stationLocation(const SimTK::Vec3& station_in_body) const {
    return *X_GB_ * station_in_body;
  }
  SimTK::Vec3 stationAtGroundPoint(const SimTK::Vec3& point_in_ground) const {
    return ~*X_GB_ * point_in_ground;
  }
  void applyForceToBodyPoint(const SimTK::Vec3& point_in_body, const SimTK::Vec3& force_in_ground,
                             SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
    body_forces[index_] +=
        SimTK::SpatialVec((rotation() * point_in_body) % force_in_ground, force_in_ground);
  }
  void applyBodyTorque(const SimTK::Vec3& torque_in_ground,
                       SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
    body_forces[index_][0] += torque_in_ground;
  }

 private:
  static const SimTK::Transform& groundPose() {
    static const SimTK::Transform identity;
    return identity;
  }

  SimTK::MobilizedBodyIndex index_;
  const SimTK::Transform* X_GB_;
};

/// A body's pose and velocity (Velocity stage), read once, like BodyPose;
/// stationVelocity is MobilizedBody::findStationVelocityInGround's expression.
class BodyMotion : public BodyPose {
 public:
  BodyMotion(const SimTK::State& state, const SimTK::MobilizedBody& body)
      : BodyPose(state, body), V_GB_(isGround() ? &groundVelocity() : &body.getBodyVelocity(state)) {}

  const SimTK::Vec3& angularVelocity() const { return (*V_GB_)[0]; }
  const SimTK::Vec3& originVelocity() const { return (*V_GB_)[1]; }
  SimTK::Vec3 stationVelocity(const SimTK::Vec3& station_in_body) const {
    const SimTK::Vec3 r = rotation() * station_in_body;
    return originVelocity() + angularVelocity() % r;
  }

 private:
  static const SimTK::SpatialVec& groundVelocity() {
    static const SimTK::SpatialVec rest(SimTK::Vec3(0), SimTK::Vec3(0));
    return rest;
  }

  const SimTK::SpatialVec* V_GB_;
};

/// A reference body's axis (its z axis) and centre point, in Ground.
struct AxialFrame {
  SimTK::Rotation orientation;  // R_GR
  SimTK::Vec3 centre;           // in Ground
  SimTK::Vec3 centre_velocity;  // in Ground
  SimTK::Vec3 angular_velocity;  // of the reference body, in Ground
  SimTK::Vec3 axis() const { return SimTK::Vec3(orientation.z()); }
};

inline AxialFrame axialFrame(const BodyMotion& body, const SimTK::Vec3& centre_in_body) {
  return {body.rotation(), body.stationLocation(centre_in_body),
          body.stationVelocity(centre_in_body), body.angularVelocity()};
}
inline AxialFrame axialFrame(const SimTK::State& state, const SimTK::MobilizedBody& body,
                             const SimTK::Vec3& centre_in_body) {
  return axialFrame(BodyMotion(state, body), centre_in_body);
}
/// Position-stage version (velocities left zero), for potential energies
/// and position-only laws.
inline AxialFrame axialFramePosition(const BodyPose& body, const SimTK::Vec3& centre_in_body) {
  return {body.rotation(), body.stationLocation(centre_in_body), SimTK::Vec3(0), SimTK::Vec3(0)};
}
inline AxialFrame axialFramePosition(const SimTK::State& state, const SimTK::MobilizedBody& body,
                                     const SimTK::Vec3& centre_in_body) {
  return {body.getBodyRotation(state), body.findStationLocationInGround(state, centre_in_body),
          SimTK::Vec3(0), SimTK::Vec3(0)};
}

/// A body point's lateral position and velocity in a reference frame's own
/// x-y coordinates (what a spring-damper fixed in that frame sees): the
/// position r = R^T (p - c) and its time derivative R^T (v_p - v_c - w x (p - c)).
struct FrameLateralMotion {
  SimTK::Vec2 position;
  SimTK::Vec2 velocity;
};

inline FrameLateralMotion frameLateralMotion(const BodyMotion& body,
                                             const SimTK::Vec3& station_in_body,
                                             const AxialFrame& frame) {
  const SimTK::Vec3 offset = body.stationLocation(station_in_body) - frame.centre;
  const SimTK::Vec3 rate = body.stationVelocity(station_in_body) - frame.centre_velocity -
                           frame.angular_velocity % offset;
  return {lateral(~frame.orientation * offset), lateral(~frame.orientation * rate)};
}

inline SimTK::Vec2 frameLateralPosition(const BodyPose& body, const SimTK::Vec3& station_in_body,
                                        const AxialFrame& frame) {
  return lateral(~frame.orientation * (body.stationLocation(station_in_body) - frame.centre));
}
inline SimTK::Vec2 frameLateralPosition(const SimTK::State& state,
                                        const SimTK::MobilizedBody& body,
                                        const SimTK::Vec3& station_in_body,
                                        const AxialFrame& frame) {
  return lateral(~frame.orientation *
                 (body.findStationLocationInGround(state, station_in_body) - frame.centre));
}

/// Applies a force (in Ground) at a body station and its reaction on the
/// stator at the same point: Ground discards it, a moving stator (a
/// housing) feels it.
inline void applyWithReaction(const BodyPose& body, const SimTK::Vec3& station_in_body,
                              const BodyPose& stator, const SimTK::Vec3& force_in_ground,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
  body.applyForceToBodyPoint(station_in_body, force_in_ground, body_forces);
  if (stator.isGround()) return;
  const SimTK::Vec3 point = body.stationLocation(station_in_body);
  stator.applyForceToBodyPoint(stator.stationAtGroundPoint(point), -force_in_ground, body_forces);
}

/// A lateral vector given in the frame's x-y coordinates, in Ground.
inline SimTK::Vec3 toGround(const AxialFrame& frame, const SimTK::Vec2& lateral_in_frame) {
  return frame.orientation * spatial(lateral_in_frame);
}

}  // namespace rotordrop::detail
