#pragma once
// The largest integration step a model allows, from its contacts alone, so
// that no engine steps over a whole impact. It depends only on the model,
// never on the output interval.

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// Period of the contact oscillator of one ring contact: 2 pi sqrt(m / k) with
/// m the reduced mass of the station and its race (the station's mass for a
/// fixed ring) and k the contact stiffness (for a Hertz law the tangent
/// stiffness n Kc delta^(n-1) at a penetration of kReferencePenetrationFraction
/// of the clearance).
double contactPeriod(const ModelDescription& model, const RingContactDescription& contact);

/// A tenth of the clearance: the penetration at which docs/metrics.md's
/// validity guard starts to warn, so the stiffest state a valid run reaches.
inline constexpr double kReferencePenetrationFraction = 0.1;

/// A quarter of the shortest contact period: an impact lasts about half a
/// period, so every impact spans at least two steps. +infinity for a model
/// without contacts.
double maximumStepSize(const ModelDescription& model);

}  // namespace rotordrop
