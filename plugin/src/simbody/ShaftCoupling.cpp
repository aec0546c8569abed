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
    for (std::size_t i = 0; i + 2 < stations_.size(); ++i) {
      const Vec2 curvature = position(state, i) - 2 * position(state, i + 1) + position(state, i + 2);
      const Vec2 curvature_rate = velocity(state, i) - 2 * velocity(state, i + 1) + velocity(state, i + 2);
      const Vec2 bending = ks * curvature + cs * curvature_rate;
      applyAtOrigin(state, i, -bending, bodyForces);
      applyAtOrigin(state, i + 1, 2 * bending, bodyForces);
      applyAtOrigin(state, i + 2, -bending, bodyForces);
    }
    for (std::size_t i = 0; i + 1 < stations_.size(); ++i) {
      const double torque =
          -d_.torsional_stiffness_N_m_rad * twist(state, i) -
          d_.torsional_damping_N_m_s_rad *
              (detail::spinRate(state, stations_[i]) - detail::spinRate(state, stations_[i + 1]));
      stations_[i].applyBodyTorque(state, Vec3(0, 0, torque), bodyForces);
      stations_[i + 1].applyBodyTorque(state, Vec3(0, 0, -torque), bodyForces);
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
  Vec2 velocity(const State& state, std::size_t i) const {
    return detail::lateral(stations_[i].getBodyOriginVelocity(state));
  }
  void applyAtOrigin(const State& state, std::size_t i, const Vec2& force,
                     Vector_<SpatialVec>& bodyForces) const {
    stations_[i].applyForceToBodyPoint(state, Vec3(0), detail::spatial(force), bodyForces);
  }
  // Rotation of station i relative to station i+1 about z, in (-pi, pi].
  double twist(const State& state, std::size_t i) const {
    const Rotation relative = ~stations_[i + 1].getBodyRotation(state) *
                              stations_[i].getBodyRotation(state);
    const Mat33& m = relative.asMat33();
    return std::atan2(m(1, 0), m(0, 0));
  }

  std::vector<MobilizedBody> stations_;
  ShaftCouplingDescription d_;
};

}  // namespace

ShaftCoupling::ShaftCoupling(GeneralForceSubsystem& forces,
                             const std::vector<MobilizedBody>& stations,
                             const ShaftCouplingDescription& description)
    : FailableForce(forces, new ShaftCouplingImplementation(forces, stations, description)) {}

}  // namespace rotordrop
