#pragma once
// Elastic shaft between lumped rotor stations: bending and torsion.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <vector>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"

namespace rotordrop {

/// Shaft through an ordered chain of station bodies (their origins are the
/// shaft centre line). For every consecutive triple (a, b, c) the discrete
/// curvature k = r_a - 2 r_b + r_c gives
///   F_a = F_c = -(Ks k + Cs k_dot),  F_b = +2 (Ks k + Cs k_dot)
/// i.e. Ks [1 -2 1]^T [1 -2 1], the three-mass beam matrix of the seed paper
/// (eq. 1). Between neighbours (a, b) the twist phi = angle of a relative to b
/// about z (taken from the relative rotation, so it never wraps) gives
///   T_a = -Kst phi - Cst (w_a - w_b),  T_b = -T_a.
/// PE = sum 1/2 Ks |k|^2 + sum 1/2 Kst phi^2.
/// Ks, Cs, Kst and Cst are the description's (ShaftCouplingDescription, held
/// to the schema's declared ranges at construction: std::invalid_argument
/// otherwise); the caller resolves its station names into the chain of
/// bodies given here, in the description's order.
class ShaftCoupling : public FailableForce {
 public:
  ShaftCoupling(SimTK::GeneralForceSubsystem& forces,
                const std::vector<SimTK::MobilizedBody>& stations,
                const ShaftCouplingDescription& description);
  ShaftCoupling() = default;
};

}  // namespace rotordrop
