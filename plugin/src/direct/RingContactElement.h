#pragma once
// A ring contact between a rotor station and a ring (a race, or a ring fixed
// in a housing or the ground): its normal law, its friction law and, for
// the elastic stick-slip law, its two internal states (bristle deflection s
// and sliding state sigma). docs/theory.md gives the laws.

#include "rotordrop/direct/ContactEvaluation.h"
#include "rotordrop/direct/DirectElement.h"
#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::direct {

class ElementSetUp;

/// One ring contact of the direct engine.
class RingContactElement final : public DirectElement {
 public:
  RingContactElement(const ElementSetUp& setup, const RingContactDescription& contact);

  /// The contact's kinematics and, unless failed, its forces and the rates
  /// of its internal states.
  ContactEvaluation evaluate(const ElementStateView& state) const;

  const char* modelElement() const override { return "ring_contact"; }
  void addForces(const ElementStateView& state, const ElementForceView& forces) const override;
  /// The normal law's spring (integral of kc d^n) and the bristle's.
  double potentialEnergy(const ElementStateView& state) const override;
  int internalStateCount() const override { return stick_slip_ ? 2 : 0; }
  void internalStateScales(double length_m, double* scales) const override;
  void actedOnBodies(std::vector<int>& bodies) const override;
  double fastestRate_1_s() const override { return rate_1_s_; }
  /// The radial clearance [m].
  double clearance_m() const { return clearance_m_; }

 private:
  int shaft_;
  int ring_;  // -1: fixed ring in the housing (or the ground)
  HousingPoint fixed_ring_;
  double clearance_m_, shaft_radius_m_;
  NormalForceLaw normal_law_;
  double kc_, exponent_, cc_, alpha_;
  FrictionLaw friction_law_;
  bool stick_slip_;
  double mu_s_, mu_d_, kt_, ct_, tau_s_, v_stribeck_;
  double rate_1_s_ = 0;
};

}  // namespace rotordrop::direct
