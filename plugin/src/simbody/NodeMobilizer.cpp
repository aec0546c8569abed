#include "rotordrop/simbody/NodeMobilizer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotordrop {

using namespace SimTK;

namespace {

constexpr int kN = NodeMobilizerImplementation::kMobilityCount;

void checkCount(int n, const char* what) {
  if (n != kN)
    throw std::logic_error(std::string("NodeMobilizer: ") + what + " has " + std::to_string(n) +
                           " entries, not 5");
}

// The spin axis z (the third column of R_FM) and the second tilt's axis
// n = (z x e_x) / |z x e_x|, which is Rx(theta_x) e_y for |theta_y| < 90 deg.
struct Axes {
  Vec3 n, z;
  double cos2_tilt2 = 1;  // cos^2 theta_y = 1 - z_x^2
};

Axes axesOf(const Rotation& R_FM) {
  Axes a;
  a.z = Vec3(R_FM.z());
  a.cos2_tilt2 = a.z[1] * a.z[1] + a.z[2] * a.z[2];
  const double cos_tilt2 = std::sqrt(a.cos2_tilt2);
  a.n = Vec3(0, a.z[2] / cos_tilt2, -a.z[1] / cos_tilt2);
  return a;
}

}  // namespace

NodeMobilizerImplementation::NodeMobilizerImplementation(SimbodyMatterSubsystem& matter)
    : Implementation(matter, kN, kN, 0) {}

NodeMobilizerImplementation::RotatingAxes NodeMobilizerImplementation::rotatingAxes(
    const Rotation& R_FM, const Vec3& w_FM) {
  const Axes a = axesOf(R_FM);
  // w = thetadot_x e_x + thetadot_y n + spindot z with n orthogonal to e_x and
  // z: dotting with e_x and z leaves two equations in thetadot_x and spindot.
  const double sin_tilt2 = a.z[0];
  const double thetadot_x = (w_FM[0] - sin_tilt2 * dot(w_FM, a.z)) / a.cos2_tilt2;
  RotatingAxes out;
  out.tilt2_axis = a.n;
  out.spin_axis = a.z;
  // n turns with the first tilt only (it is fixed in the universal's cross);
  // z is fixed in M and turns with all of w.
  out.tilt2_axis_rate = thetadot_x * Vec3(0, -a.n[2], a.n[1]);  // thetadot_x e_x x n
  out.spin_axis_rate = cross(w_FM, a.z);
  return out;
}

Transform NodeMobilizerImplementation::calcMobilizerTransformFromQ(const State&, int nq,
                                                                  const Real* q) const {
  checkCount(nq, "q");
  const Rotation R_FM(BodyRotationSequence, q[2], XAxis, q[3], YAxis, q[4], ZAxis);
  return Transform(R_FM, Vec3(q[0], q[1], 0));
}

SpatialVec NodeMobilizerImplementation::multiplyByHMatrix(const State& state, int nu,
                                                         const Real* u) const {
  checkCount(nu, "u");
  // Simbody forms H one unit u at a time: the first three columns are
  // constant, so only the last two need X_FM (a State cache look-up).
  const SpatialVec constant_part(Vec3(u[2], 0, 0), Vec3(u[0], u[1], 0));
  if (u[3] == 0 && u[4] == 0) return constant_part;
  const Axes a = axesOf(getMobilizerTransform(state).R());
  return SpatialVec(constant_part[0] + u[3] * a.n + u[4] * a.z, constant_part[1]);
}

void NodeMobilizerImplementation::multiplyByHTranspose(const State& state, const SpatialVec& F,
                                                       int nu, Real* f) const {
  checkCount(nu, "f");
  const Axes a = axesOf(getMobilizerTransform(state).R());
  f[0] = F[1][0];
  f[1] = F[1][1];
  f[2] = F[0][0];
  f[3] = dot(F[0], a.n);
  f[4] = dot(F[0], a.z);
}

SpatialVec NodeMobilizerImplementation::multiplyByHDotMatrix(const State& state, int nu,
                                                            const Real* u) const {
  checkCount(nu, "u");
  // As for H: the first three columns of HDot are zero.
  if (u[3] == 0 && u[4] == 0) return SpatialVec(Vec3(0), Vec3(0));
  const RotatingAxes r =
      rotatingAxes(getMobilizerTransform(state).R(), getMobilizerVelocity(state)[0]);
  return SpatialVec(u[3] * r.tilt2_axis_rate + u[4] * r.spin_axis_rate, Vec3(0));
}

void NodeMobilizerImplementation::multiplyByHDotTranspose(const State& state,
                                                          const SpatialVec& F, int nu,
                                                          Real* f) const {
  checkCount(nu, "f");
  const RotatingAxes r =
      rotatingAxes(getMobilizerTransform(state).R(), getMobilizerVelocity(state)[0]);
  f[0] = f[1] = f[2] = 0;
  f[3] = dot(F[0], r.tilt2_axis_rate);
  f[4] = dot(F[0], r.spin_axis_rate);
}

void NodeMobilizerImplementation::setQToFitTransform(const State&, const Transform& X_FM, int nq,
                                                     Real* q) const {
  checkCount(nq, "q");
  const Vec3 angles = X_FM.R().convertRotationToBodyFixedXYZ();
  q[0] = X_FM.p()[0];
  q[1] = X_FM.p()[1];
  q[2] = angles[0];
  q[3] = angles[1];
  q[4] = angles[2];
}

void NodeMobilizerImplementation::setUToFitVelocity(const State& state, const SpatialVec& V_FM,
                                                    int nu, Real* u) const {
  checkCount(nu, "u");
  const Axes a = axesOf(getMobilizerTransform(state).R());
  const Vec3& w = V_FM[0];
  const double sin_tilt2 = a.z[0];
  u[0] = V_FM[1][0];
  u[1] = V_FM[1][1];
  u[2] = (w[0] - sin_tilt2 * dot(w, a.z)) / a.cos2_tilt2;
  u[3] = dot(w, a.n);
  u[4] = (dot(w, a.z) - sin_tilt2 * w[0]) / a.cos2_tilt2;
}

NodeMobilizer::NodeMobilizer(MobilizedBody& parent, const Transform& X_PF, const Body& body,
                             const Transform& X_BM)
    : MobilizedBody::Custom(parent, new NodeMobilizerImplementation(parent.updMatterSubsystem()),
                            X_PF, body, X_BM) {}

const NodeMobilizerImplementation& NodeMobilizer::implementationOf(const MobilizedBody& body) {
  const auto* implementation =
      MobilizedBody::Custom::isInstanceOf(body)
          ? dynamic_cast<const NodeMobilizerImplementation*>(
                &static_cast<const NodeMobilizer&>(MobilizedBody::Custom::downcast(body))
                     .getImplementation())
          : nullptr;
  if (!implementation) throw std::invalid_argument("NodeMobilizer: not a rotor-node mobilizer");
  return *implementation;
}

}  // namespace rotordrop
