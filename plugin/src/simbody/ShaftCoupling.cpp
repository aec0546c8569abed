#include "rotordrop/simbody/ShaftCoupling.h"

#include <stdexcept>
#include <string>

#include "AxialFrameKinematics.h"
#include "ValidatedDescription.h"

namespace rotordrop {

using namespace SimTK;

namespace {

// Checked while the implementation is made, before it is handed to the force
// subsystem, so that a refused coupling adds nothing to the system.
std::vector<MobilizedBody> coupledStations(std::vector<MobilizedBody> stations) {
  if (stations.size() < 2)
    throw std::invalid_argument("ShaftCoupling needs at least two stations, got " +
                                std::to_string(stations.size()));
  return stations;
}

class ShaftCouplingImplementation : public FailableForceImplementation {
 public:
  ShaftCouplingImplementation(const GeneralForceSubsystem& forces,
                              std::vector<MobilizedBody> stations,
                              const ShaftCouplingDescription& description)
      : FailableForceImplementation(forces),
        stations_(coupledStations(std::move(stations))),
        d_(detail::validated(description)) {}

 protected:
  void calcWorkingForce(const State& state, Vector_<SpatialVec>& bodyForces) const override {
    const double ks = d_.bending_stiffness_N_m;
    const double cs = d_.bending_damping_N_s_m;
    // Each station's kinematics is read once and kept while the three-station
    // window of the curvature law and the pair of the torsion law use it.
    detail::BodyMotion first(state, stations_[0]), second(state, stations_[1]);
    for (std::size_t i = 0;; ++i) {
      torsion(first, second, bodyForces);
      if (i + 2 >= stations_.size()) break;
      const detail::BodyMotion third(state, stations_[i + 2]);
      const Vec2 curvature = lateral(first.origin()) - 2 * lateral(second.origin()) +
                             lateral(third.origin());
      const Vec2 curvature_rate = lateral(first.originVelocity()) -
                                  2 * lateral(second.originVelocity()) +
                                  lateral(third.originVelocity());
      const Vec2 bending = ks * curvature + cs * curvature_rate;
      first.applyForceToBodyPoint(Vec3(0), detail::spatial(-bending), bodyForces);
      second.applyForceToBodyPoint(Vec3(0), detail::spatial(2 * bending), bodyForces);
      third.applyForceToBodyPoint(Vec3(0), detail::spatial(-bending), bodyForces);
      first = second;
      second = third;
    }
  }

  Real calcWorkingPotentialEnergy(const State& state) const override {
    Real energy = 0;
    for (std::size_t i = 0; i + 2 < stations_.size(); ++i) {
      const Vec2 curvature = position(state, i) - 2 * position(state, i + 1) + position(state, i + 2);
      energy += 0.5 * d_.bending_stiffness_N_m * curvature.normSqr();
    }
    for (std::size_t i = 0; i + 1 < stations_.size(); ++i)
      energy += 0.5 * d_.torsional_stiffness_N_m_rad * square(twist(state, i));
    return energy;
  }

 private:
  Vec2 position(const State& state, std::size_t i) const {
    return detail::lateral(stations_[i].getBodyOriginLocation(state));
  }
  // Rotation of station i relative to station i+1 about z, in (-pi, pi].
  double twist(const State& state, std::size_t i) const {
    return twist(stations_[i].getBodyRotation(state), stations_[i + 1].getBodyRotation(state));
  }
  static double twist(const Rotation& station, const Rotation& next) {
    const Rotation relative = ~next * station;
    const Mat33& m = relative.asMat33();
    return std::atan2(m(1, 0), m(0, 0));
  }
  // The torsion law between a station and the next.
  void torsion(const detail::BodyMotion& station, const detail::BodyMotion& next,
               Vector_<SpatialVec>& bodyForces) const {
    const double torque =
        -d_.torsional_stiffness_N_m_rad * twist(station.rotation(), next.rotation()) -
        d_.torsional_damping_N_m_s_rad *
            (station.angularVelocity()[2] - next.angularVelocity()[2]);
    station.applyBodyTorque(Vec3(0, 0, torque), bodyForces);
    next.applyBodyTorque(Vec3(0, 0, -torque), bodyForces);
  }
  static Vec2 lateral(const Vec3& v) { return detail::lateral(v); }

  std::vector<MobilizedBody> stations_;
  ShaftCouplingDescription d_;
};

}  // namespace

ShaftCoupling::ShaftCoupling(GeneralForceSubsystem& forces,
                             const std::vector<MobilizedBody>& stations,
                             const ShaftCouplingDescription& description)
    : FailableForce(forces, new ShaftCouplingImplementation(forces, stations, description)) {}

}  // namespace rotordrop
