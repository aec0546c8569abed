#include "rotordrop/simbody/RingContact.h"

#include <algorithm>
#include <cmath>

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {


class RingContactImplementation : public FailableForceImplementation {
 public:
  RingContactImplementation(const GeneralForceSubsystem& forces, const MobilizedBody& shaft,
                            const Vec3& shaft_centre, double shaft_radius_m,
                            const MobilizedBody& ring, const Vec3& ring_centre,
                            const RingContactDescription& d)
      : FailableForceImplementation(forces), shaft_(shaft), shaft_centre_(shaft_centre),
        shaft_radius_m_(shaft_radius_m), ring_(ring), ring_centre_(ring_centre),
        d_(detail::validated(d)) {}

  struct Evaluation {
    RingContact::Report report;
    Vec3 contact_point_in_ground;
    double anchor_rate_m_s = 0;
    double sliding_rate_1_s = 0;
  };

  // The anchor deflection is stored in units of the radial clearance.
  // Simbody's error control treats a change of 1 in a z as significant, so
  // this resolves the anchor on the same scale as the lateral positions (the
  // model sets the system length scale to the smallest clearance): finer
  // would force tiny steps on a state that only sets the friction force
  // (measured: 30 % more force evaluations in a drop with micrometres), and
  // metres would leave it unresolved.
  double anchorUnit_m() const { return d_.radial_clearance_m; }

  double anchorDeflection(const State& state) const {
    return state.getZ(subsystemIndex())[z_index_] * anchorUnit_m();
  }
  double slidingState(const State& state) const {
    return state.getZ(subsystemIndex())[z_index_ + 1];
  }

  // The shaft centre's offset from the ring centre, in the ring's lateral
  // plane: one expression for the force and for the penetration alone, so
  // that the two agree to the bit.
  Vec3 lateralOffset(const detail::BodyPose& ring, const Vec3& axis,
                     const Vec3& shaft_centre) const {
    return detail::perpendicular(shaft_centre - ring.stationLocation(ring_centre_), axis);
  }

  double penetration(const State& state) const {
    const detail::BodyPose shaft(state, shaft_), ring(state, ring_);
    const Vec3 axis(ring.rotation().z());
    const Vec3 shaft_centre = shaft.stationLocation(shaft_centre_);
    return lateralOffset(ring, axis, shaft_centre).norm() - d_.radial_clearance_m;
  }

  Evaluation evaluate(const State& state) const {
    return evaluate(state, detail::BodyMotion(state, shaft_), detail::BodyMotion(state, ring_));
  }

  Evaluation evaluate(const State& state, const detail::BodyMotion& shaft,
                      const detail::BodyMotion& ring) const {
    const auto& p = d_;
    Evaluation e;
    auto& report = e.report;
    // Lateral quantities live in the plane perpendicular to the ring's axis
    // (its body z) through the ring centre; the axial offset between the
    // shaft point and the ring centre is ignored.
    const Vec3 axis(ring.rotation().z());
    const Vec3 shaft_centre = shaft.stationLocation(shaft_centre_);
    const Vec3 relative_velocity =
        shaft.stationVelocity(shaft_centre_) - ring.stationVelocity(ring_centre_);
    const Vec3 offset = lateralOffset(ring, axis, shaft_centre);
    const double distance = offset.norm();
    if (distance > 0) report.normal = offset / distance;
    const Vec3& n = report.normal;
    const Vec3 t = axis % n;

    const double delta = distance - p.radial_clearance_m;
    report.penetration_m = delta;
    report.penetration_rate_m_s = ~n * relative_velocity;
    report.shaft_arm_m = shaft_radius_m_ - 0.5 * delta;
    report.ring_arm_m = shaft_radius_m_ + p.radial_clearance_m + 0.5 * delta;
    report.slip_velocity_m_s = ~t * relative_velocity +
                               (~shaft.angularVelocity() * axis) * report.shaft_arm_m -
                               (~ring.angularVelocity() * axis) * report.ring_arm_m;
    e.contact_point_in_ground = shaft_centre + report.shaft_arm_m * n;

    if (delta > 0) {
      const double rate = report.penetration_rate_m_s;
      double normal = 0;
      switch (p.normal_law) {
        case NormalForceLaw::LinearSpringDamper:
          normal = p.contact_stiffness * delta + p.contact_damping_N_s_m * rate;
          break;
        case NormalForceLaw::HertzViscous:
          normal = p.contact_stiffness * std::pow(delta, p.hertz_exponent) +
                   p.contact_damping_N_s_m * rate;
          break;
        case NormalForceLaw::HertzHuntCrossley:
          normal = p.contact_stiffness * std::pow(delta, p.hertz_exponent) *
                   (1 + 1.5 * p.hunt_crossley_damping_s_m * rate);
          break;
      }
      report.normal_force_N = std::max(0.0, normal);
    }

    const double N = report.normal_force_N;
    const double v = report.slip_velocity_m_s;
    switch (p.friction_law) {
      case FrictionLaw::None:
        break;
      case FrictionLaw::Stribeck: {
        const double ratio = v / p.stribeck_velocity_m_s;
        report.friction_force_N =
            -N * std::tanh(4 * ratio) *
            (p.kinetic_friction + (p.static_friction - p.kinetic_friction) * std::exp(-ratio * ratio));
        break;
      }
      case FrictionLaw::ElasticStickSlip: {
        const double s = anchorDeflection(state);
        const double sigma = slidingState(state);
        const double limit =
            (p.static_friction - (p.static_friction - p.kinetic_friction) * sigma) * N;
        const double demand = p.stick_stiffness_N_m * s + p.stick_damping_N_s_m * v;
        const double held = std::clamp(demand, -limit, limit);
        report.friction_force_N = -held;
        e.anchor_rate_m_s = (held - p.stick_stiffness_N_m * s) / p.stick_damping_N_s_m;
        const double sliding_target = std::abs(demand) > limit ? 1.0 : 0.0;
        e.sliding_rate_1_s = (sliding_target - sigma) / p.slip_transition_time_s;
        break;
      }
    }
    return e;
  }

 protected:
  void allocateElementState(State& state) const override {
    z_index_ = state.allocateZ(subsystemIndex(), Vector(2, 0.0));
  }

  void freezeElementState(const State& state) const override {
    Vector& zdot = state.updZDot(subsystemIndex());
    zdot[z_index_] = zdot[z_index_ + 1] = 0;
  }

  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const detail::BodyMotion shaft(state, shaft_), ring(state, ring_);
    const Evaluation e = evaluate(state, shaft, ring);
    Vector& zdot = state.updZDot(subsystemIndex());
    zdot[z_index_] = e.anchor_rate_m_s / anchorUnit_m();
    zdot[z_index_ + 1] = e.sliding_rate_1_s;
    const auto& r = e.report;
    if (r.normal_force_N == 0 && r.friction_force_N == 0) return;
    const Vec3 axis(ring.rotation().z());
    const Vec3 on_shaft = -r.normal_force_N * r.normal + r.friction_force_N * (axis % r.normal);
    const Vec3& point = e.contact_point_in_ground;
    shaft.applyForceToBodyPoint(shaft.stationAtGroundPoint(point), on_shaft, bodyForces);
    ring.applyForceToBodyPoint(ring.stationAtGroundPoint(point), -on_shaft, bodyForces);
  }

  // Energies need only positions (Stage::Position), unlike evaluate().
  Real calcWorkingPotentialEnergy(const State& state) const override {
    const auto& p = d_;
    Real energy = 0;
    const Vec3 offset = detail::perpendicular(
        shaft_.findStationLocationInGround(state, shaft_centre_) -
            ring_.findStationLocationInGround(state, ring_centre_),
        Vec3(ring_.getBodyRotation(state).z()));
    const double delta = offset.norm() - p.radial_clearance_m;
    if (delta > 0) {
      const double exponent =
          p.normal_law == NormalForceLaw::LinearSpringDamper ? 1.0 : p.hertz_exponent;
      energy += p.contact_stiffness * std::pow(delta, exponent + 1) / (exponent + 1);
    }
    if (p.friction_law == FrictionLaw::ElasticStickSlip)
      energy += 0.5 * p.stick_stiffness_N_m * square(anchorDeflection(state));
    return energy;
  }

 private:
  MobilizedBody shaft_;
  Vec3 shaft_centre_;
  double shaft_radius_m_;  // R, not a description field
  MobilizedBody ring_;
  Vec3 ring_centre_;
  RingContactDescription d_;
  mutable ZIndex z_index_;
};


}  // namespace

RingContact::RingContact(GeneralForceSubsystem& forces, const MobilizedBody& shaft,
                         const Vec3& shaft_centre_in_shaft, double shaft_radius_m,
                         const MobilizedBody& ring, const Vec3& ring_centre_in_ring,
                         const RingContactDescription& description)
    : FailableForce(forces, new RingContactImplementation(forces, shaft, shaft_centre_in_shaft,
                                                          shaft_radius_m, ring, ring_centre_in_ring,
                                                          description)) {}

RingContact::Report RingContact::calcReport(const State& state) const {
  const auto& impl = static_cast<const RingContactImplementation&>(getImplementation());
  RingContact::Report report = impl.evaluate(state).report;
  if (impl.isFailed(state)) report.normal_force_N = report.friction_force_N = 0;
  return report;
}

double RingContact::calcPenetration(const State& state) const {
  return static_cast<const RingContactImplementation&>(getImplementation()).penetration(state);
}

double RingContact::getAnchorDeflection(const State& state) const {
  return static_cast<const RingContactImplementation&>(getImplementation()).anchorDeflection(state);
}

double RingContact::getSlidingState(const State& state) const {
  return static_cast<const RingContactImplementation&>(getImplementation()).slidingState(state);
}

}  // namespace rotordrop
