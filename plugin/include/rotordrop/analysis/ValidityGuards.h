#pragma once
// The checks that tell a result outside the model's range of validity from
// one that can be trusted: they run after every run, on the model, the
// trajectory with its step history, and the metrics, and say what tripped
// with the numbers and the limit (docs/metrics.md, "Validity guards").

#include <vector>

#include "rotordrop/analysis/DropMetrics.h"

namespace rotordrop {

/// The warnings, in a fixed order of checks. Codes:
///   penetration_beyond_limit  a contact's deepest penetration exceeds
///                             limits.max_penetration_fraction of its clearance
///   race_beyond_support_range a race moved further from the housing centre
///                             than limits.max_race_displacement_fraction of its
///                             contact's clearance: its linear support law no
///                             longer describes a real housing
///   station_beyond_range      a station moved further than
///                             limits.max_station_radius_fraction of the
///                             clearance of its contact
///   energy_balance_residual   kinetic energy gained minus the work of all
///                             applied forces exceeds
///                             limits.max_energy_residual_fraction of the
///                             energy exchanged: the integration is not accurate
///   shaft_chains_meet         a station belongs to two <shaft> chains, which
///                             couple no bending across it (a hinge)
///   impacts_between_samples   the output interval is longer than the shortest
///                             impact: trajectory.csv and the figures do not
///                             resolve the impacts (the metrics do)
///   failure_after_end         a failure is scheduled at or after the end time
///                             and never acts: the run has no drop
/// history is the one the metrics were computed from (the trajectory's own,
/// or the one derived from its samples), so guards and metrics agree.
std::vector<ValidityWarning> checkValidity(const ModelDescription& model,
                                           const Trajectory& trajectory,
                                           const StepHistory& history,
                                           const DropMetrics& metrics);

}  // namespace rotordrop
