// A shaft coupling of the lumped rotor: a curvature spring-damper on every
// three consecutive stations of its chain (bending, [1 -2 1]) and a
// torsional spring-damper between neighbours.

#include <algorithm>

#include "DirectElementFactory.h"

namespace rotordrop::direct {
namespace {

class ShaftCouplingElement final : public DirectElement {
 public:
  ShaftCouplingElement(const ElementSetUp& setup, const ShaftCouplingDescription& c)
      : DirectElement(c.name),
        ks_(c.bending_stiffness_N_m),
        cs_(c.bending_damping_N_s_m),
        kt_(c.torsional_stiffness_N_m_rad),
        ct_(c.torsional_damping_N_m_s_rad) {
    for (const auto& station : c.stations) {
      chain_.push_back(setup.station(station, c.name));
      // The curvature spring [1 -2 1] has the eigenvalue 6 Ks.
      rate_1_s_ = std::max(rate_1_s_, oscillatorRate_1_s(6 * ks_, 6 * cs_,
                                                         setup.bodyMass_kg(chain_.back())));
    }
  }

  const char* modelElement() const override { return "shaft"; }
  void addForces(const ElementStateView& s, const ElementForceView& forces) const override {
    const std::size_t n = chain_.size();
    for (std::size_t i = 0; i + 2 < n; ++i) {  // bending on consecutive triples
      const int a = chain_[i], b = chain_[i + 1], e = chain_[i + 2];
      const double fx = ks_ * (s.x(a) - 2 * s.x(b) + s.x(e)) + cs_ * (s.vx(a) - 2 * s.vx(b) + s.vx(e));
      const double fy = ks_ * (s.y(a) - 2 * s.y(b) + s.y(e)) + cs_ * (s.vy(a) - 2 * s.vy(b) + s.vy(e));
      forces.addBodyForce(a, -fx, -fy, 0.0);
      forces.addBodyForce(b, 2 * fx, 2 * fy, 0.0);
      forces.addBodyForce(e, -fx, -fy, 0.0);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {  // torsion between neighbours
      const int a = chain_[i], b = chain_[i + 1];
      const double torque_a = -kt_ * (s.angle(a) - s.angle(b)) - ct_ * (s.spin(a) - s.spin(b));
      forces.addBodyForce(a, 0.0, 0.0, torque_a);
      forces.addBodyForce(b, 0.0, 0.0, -torque_a);
    }
  }
  double potentialEnergy(const ElementStateView& s) const override {
    double energy_J = 0;
    for (std::size_t i = 0; i + 2 < chain_.size(); ++i) {
      const int a = chain_[i], b = chain_[i + 1], e = chain_[i + 2];
      const double kx = s.x(a) - 2 * s.x(b) + s.x(e), ky = s.y(a) - 2 * s.y(b) + s.y(e);
      energy_J += 0.5 * ks_ * (kx * kx + ky * ky);
    }
    for (std::size_t i = 0; i + 1 < chain_.size(); ++i) {
      const double twist = s.angle(chain_[i]) - s.angle(chain_[i + 1]);
      energy_J += 0.5 * kt_ * twist * twist;
    }
    return energy_J;
  }
  void actedOnBodies(std::vector<int>& bodies) const override {
    bodies.insert(bodies.end(), chain_.begin(), chain_.end());
  }
  double fastestRate_1_s() const override { return rate_1_s_; }

 private:
  std::vector<int> chain_;
  double ks_, cs_, kt_, ct_;
  double rate_1_s_ = 0;
};

}  // namespace

std::unique_ptr<DirectElement> makeShaftCoupling(const ElementSetUp& setup,
                                                 const ShaftCouplingDescription& coupling) {
  return std::make_unique<ShaftCouplingElement>(setup, coupling);
}

}  // namespace rotordrop::direct
