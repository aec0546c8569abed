#pragma once
// A ring contact between a rotor station and a ring (a race, or a ring fixed
// in a housing or the ground): its normal law, its friction law and, for
// the elastic stick-slip law, its two internal states (bristle deflection s
// and sliding state sigma). docs/theory.md gives the laws.

#include "rotordrop/direct/ContactEvaluation.h"
#include "rotordrop/direct/DirectElement.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::direct {

class ElementSetUp;

/// One ring contact of the direct engine.
class RingContactElement final : public DirectElement {
 public:
  RingContactElement(const ElementSetUp& setup, const RingContactDescription& contact);

  /// The contact's kinematics and, unless failed, its forces and the rates
  /// of its internal states.
  ContactEvaluation evaluate(const ElementStateView& state) const;
  /// evaluate()'s penetration alone, bit for bit, from the positions: whether
  /// the contact touches (its normal force is zero unless this is positive),
  /// for the step history's onset and release search.
  double penetration(const ElementStateView& state) const;
  /// The sampled part of what the last addForces() evaluated (evaluate() at
  /// that call's state): only the caller knows whether that is the state it
  /// asks about (DirectFormulation checks it bit for bit before it uses this).
  const ContactSample& lastSample() const { return last_sample_; }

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
  /// The shaft centre relative to the ring centre, (x, y).
  Eigen::Vector2d relativeCentre(const ElementStateView& state) const;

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
  // Written by addForces (const: a record of the evaluation, not a state of
  // the law), so that a step end's sample need not evaluate again. Only the
  // four sampled values: a whole ContactEvaluation costs more to store.
  mutable ContactSample last_sample_;
};

}  // namespace rotordrop::direct
