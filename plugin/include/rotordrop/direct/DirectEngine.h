#pragma once
// Runs a model description through the independent direct formulation (the
// paper's state-space equations, no Simbody).

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// Integrates the model from rest to model.simulation.end_time_s with the
/// model's integrator (direct kinds: rk4 fixed step, dormand-prince adaptive;
/// a Simbody-only kind falls back to dormand-prince) and samples every output
/// interval. Integration intervals end exactly at failure times.
Trajectory simulateDirect(const ModelDescription& model,
                          const ProgressCallback& progress = {});

}  // namespace rotordrop
