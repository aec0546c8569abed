#include "rotordrop/simbody/TimoshenkoBeam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "AxialFrameKinematics.h"

namespace rotordrop {

using namespace SimTK;

namespace {

/// Kinematics of one node in the reference frame R (all vectors in R).
struct NodeKinematics {
  Vec3 position;  // of the node origin relative to R's origin
  Vec3 velocity;  // its rate as seen in R
  Vec3 axis;      // the node's z axis n
  Vec3 angular_velocity;  // relative to R
  // Slopes, their gradients with respect to n, and their rates.
  double slope_x = 0, slope_y = 0;
  Vec3 grad_x, grad_y;
  double slope_x_rate = 0, slope_y_rate = 0;
};

class TimoshenkoBeamImplementation : public Force::Custom::Implementation {
 public:
  TimoshenkoBeamImplementation(const MobilizedBody& a, const MobilizedBody& b,
                               const MobilizedBody& reference,
                               const TimoshenkoBeam::Properties& properties)
      : a_(a), b_(b), reference_(reference), properties_(properties),
        bending_(TimoshenkoBeam::bendingStiffness(properties)),
        torsion_(TimoshenkoBeam::torsionalStiffness(properties)) {}

  // Each body is read from the State once per evaluation (BodyPose,
  // BodyMotion): a beam element used about 25 lookups of its three bodies.
  NodeKinematics kinematics(const detail::BodyPose& reference, const detail::BodyPose& node) const {
    const Rotation& R_GR = reference.rotation();
    NodeKinematics k;
    k.position = ~R_GR * (node.origin() - reference.origin());
    k.axis = ~R_GR * Vec3(node.rotation().z());
    const Vec3& n = k.axis;
    // s_x = asin(n_x): d/dn = (1/sqrt(1 - n_x^2), 0, 0)
    const double nx = std::clamp(n[0], -1.0, 1.0);
    k.slope_x = std::asin(nx);
    k.grad_x = Vec3(1 / std::sqrt(1 - nx * nx), 0, 0);
    // s_y = atan2(n_y, n_z): d/dn = (0, n_z, -n_y) / (n_y^2 + n_z^2)
    k.slope_y = std::atan2(n[1], n[2]);
    k.grad_y = Vec3(0, n[2], -n[1]) / (n[1] * n[1] + n[2] * n[2]);
    return k;
  }
  NodeKinematics kinematics(const detail::BodyMotion& reference,
                            const detail::BodyMotion& node) const {
    NodeKinematics k = kinematics(static_cast<const detail::BodyPose&>(reference),
                                  static_cast<const detail::BodyPose&>(node));
    const Rotation& R_GR = reference.rotation();
    const Vec3 offset_G = node.origin() - reference.origin();
    const Vec3& w_R = reference.angularVelocity();
    k.velocity = ~R_GR * (node.originVelocity() - reference.originVelocity() - w_R % offset_G);
    k.angular_velocity = ~R_GR * (node.angularVelocity() - w_R);
    const Vec3 axis_rate = k.angular_velocity % k.axis;
    k.slope_x_rate = ~k.grad_x * axis_rate;
    k.slope_y_rate = ~k.grad_y * axis_rate;
    return k;
  }

  struct Twist {
    double angle = 0;
    Vec3 gradient_in_a;  // d(angle) / d(rotation vector of b) in a's frame
  };
  static Twist twist(const Rotation& R_Ga, const Rotation& R_Gb) {
    const Mat33 M = (~R_Ga * R_Gb).asMat33();
    const double S = M(1, 0) - M(0, 1), C = M(0, 0) + M(1, 1);
    Twist t;
    t.angle = std::atan2(S, C);
    // With w the virtual rotation of b in a's frame, dM = [w]x M gives
    // dS = w . (-M20, -M21, C) and dC = w . (-M21, M20, -S).
    t.gradient_in_a =
        (C * Vec3(-M(2, 0), -M(2, 1), C) - S * Vec3(-M(2, 1), M(2, 0), -S)) / (S * S + C * C);
    return t;
  }

  TimoshenkoBeam::Deformation deformation(const State& state) const {
    const detail::BodyPose reference(state, reference_), a(state, a_), b(state, b_);
    const NodeKinematics ka = kinematics(reference, a), kb = kinematics(reference, b);
    TimoshenkoBeam::Deformation d;
    d.xz = Vec4(ka.position[0], ka.slope_x, kb.position[0], kb.slope_x);
    d.yz = Vec4(ka.position[1], ka.slope_y, kb.position[1], kb.slope_y);
    d.twist_rad = twist(a.rotation(), b.rotation()).angle;
    return d;
  }

  void calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    const double beta = properties_.stiffness_damping_s;
    const detail::BodyMotion reference(state, reference_), a(state, a_), b(state, b_);
    const NodeKinematics ka = kinematics(reference, a), kb = kinematics(reference, b);
    const Vec4 d_xz(ka.position[0], ka.slope_x, kb.position[0], kb.slope_x);
    const Vec4 d_yz(ka.position[1], ka.slope_y, kb.position[1], kb.slope_y);
    const Vec4 rate_xz(ka.velocity[0], ka.slope_x_rate, kb.velocity[0], kb.slope_x_rate);
    const Vec4 rate_yz(ka.velocity[1], ka.slope_y_rate, kb.velocity[1], kb.slope_y_rate);
    const Vec4 Q_xz = -(bending_ * (d_xz + beta * rate_xz));
    const Vec4 Q_yz = -(bending_ * (d_yz + beta * rate_yz));

    const Rotation& R_GR = reference.rotation();
    auto apply = [&](const detail::BodyMotion& node, const NodeKinematics& k, double Fx, double Fy,
                     double Q_sx, double Q_sy) {
      node.applyForceToBodyPoint(Vec3(0), R_GR * Vec3(Fx, Fy, 0), bodyForces);
      const Vec3 moment = Q_sx * (k.axis % k.grad_x) + Q_sy * (k.axis % k.grad_y);
      node.applyBodyTorque(R_GR * moment, bodyForces);
    };
    apply(a, ka, Q_xz[0], Q_yz[0], Q_xz[1], Q_yz[1]);
    apply(b, kb, Q_xz[2], Q_yz[2], Q_xz[3], Q_yz[3]);

    const Twist t = twist(a.rotation(), b.rotation());
    const Vec3 gradient_G = a.rotation() * t.gradient_in_a;
    const double twist_rate = ~gradient_G * (b.angularVelocity() - a.angularVelocity());
    const Vec3 torque_on_b = -torsion_ * (t.angle + beta * twist_rate) * gradient_G;
    b.applyBodyTorque(torque_on_b, bodyForces);
    a.applyBodyTorque(-torque_on_b, bodyForces);
  }

  TimoshenkoBeam::EndMoments endMoments(const State& state) const {
    const TimoshenkoBeam::Deformation d = deformation(state);
    const Vec4 f_xz = bending_ * d.xz, f_yz = bending_ * d.yz;
    return {std::hypot(f_xz[1], f_yz[1]), std::hypot(f_xz[3], f_yz[3])};
  }

  Real calcPotentialEnergy(const State& state) const override {
    const TimoshenkoBeam::Deformation d = deformation(state);
    return 0.5 * (~d.xz * (bending_ * d.xz) + ~d.yz * (bending_ * d.yz)) +
           0.5 * torsion_ * d.twist_rad * d.twist_rad;
  }

 private:
  MobilizedBody a_, b_, reference_;
  TimoshenkoBeam::Properties properties_;
  Mat44 bending_;
  double torsion_;
};

}  // namespace

TimoshenkoBeam::Properties TimoshenkoBeam::fromMesh(const BeamElementMesh& element) {
  const auto& p = element.properties;
  Properties out;
  out.length_m = element.length_m;
  out.youngs_modulus_Pa = p.youngs_modulus_Pa;
  out.shear_modulus_Pa = p.shear_modulus_Pa;
  out.area_m2 = p.area_m2;
  out.second_moment_m4 = p.second_moment_m4;
  out.polar_moment_m4 = p.polar_moment_m4;
  out.shear_coefficient = p.shear_coefficient;
  out.stiffness_damping_s = p.stiffness_damping_s;
  return out;
}

double TimoshenkoBeam::shearParameter(const Properties& p) {
  return 12 * p.youngs_modulus_Pa * p.second_moment_m4 /
         (p.shear_coefficient * p.shear_modulus_Pa * p.area_m2 * p.length_m * p.length_m);
}

Mat44 TimoshenkoBeam::bendingStiffness(const Properties& p) {
  const double L = p.length_m, phi = shearParameter(p);
  const double scale = p.youngs_modulus_Pa * p.second_moment_m4 / ((1 + phi) * L * L * L);
  const double L2 = L * L;
  return scale * Mat44(12, 6 * L, -12, 6 * L,                              //
                       6 * L, (4 + phi) * L2, -6 * L, (2 - phi) * L2,      //
                       -12, -6 * L, 12, -6 * L,                            //
                       6 * L, (2 - phi) * L2, -6 * L, (4 + phi) * L2);
}

namespace {
void checkProperties(const TimoshenkoBeam::Properties& p) {
  if (!(p.length_m > 0) || !(p.youngs_modulus_Pa > 0) || !(p.shear_modulus_Pa > 0) ||
      !(p.area_m2 > 0) || !(p.second_moment_m4 > 0) || !(p.shear_coefficient > 0) ||
      !(p.polar_moment_m4 >= 0) || !(p.stiffness_damping_s >= 0))
    throw std::invalid_argument(
        "TimoshenkoBeam needs a positive length, E, G, A, I and shear coefficient");
}
}  // namespace

TimoshenkoBeam::TimoshenkoBeam(GeneralForceSubsystem& forces, const MobilizedBody& node_a,
                               const MobilizedBody& node_b, const Properties& properties)
    : TimoshenkoBeam(forces, node_a, node_b, node_a.getMatterSubsystem().getGround(),
                     properties) {}

TimoshenkoBeam::TimoshenkoBeam(GeneralForceSubsystem& forces, const MobilizedBody& node_a,
                               const MobilizedBody& node_b, const MobilizedBody& reference,
                               const Properties& properties)
    : Force::Custom(forces, (checkProperties(properties),
                             new TimoshenkoBeamImplementation(node_a, node_b, reference,
                                                              properties))) {}

TimoshenkoBeam::Deformation TimoshenkoBeam::calcDeformation(const State& state) const {
  return static_cast<const TimoshenkoBeamImplementation&>(getImplementation()).deformation(state);
}

TimoshenkoBeam::EndMoments TimoshenkoBeam::calcEndMoments(const State& state) const {
  return static_cast<const TimoshenkoBeamImplementation&>(getImplementation()).endMoments(state);
}

double TimoshenkoBeam::calcPotentialEnergy(const State& state) const {
  return static_cast<const TimoshenkoBeamImplementation&>(getImplementation())
      .calcPotentialEnergy(state);
}

}  // namespace rotordrop
