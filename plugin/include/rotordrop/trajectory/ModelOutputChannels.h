#pragma once
// The output channels a model's elements report, in the order both engines
// fill them (docs/results-format.md, "Element channels").

#include <cstddef>
#include <string>
#include <vector>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/OutputChannel.h"

namespace rotordrop {

/// Every channel of the model, the one declaration both engines and the size
/// estimate use: per magnetic_bearing force_x, force_y [N] (on the rotor);
/// per fluid_film_bearing force_x, force_y [N] (on the rotor); per
/// race_support force_x, force_y [N] (on the race) and drag_torque [N m]
/// (on the race about its spin axis); per mount force_x, force_y [N] (on the
/// housing); per controlled_magnetic_bearing force_x, force_y [N] (on the
/// rotor), control_current_x, control_current_y [A] and sensed_x, sensed_y
/// [m] (the sensor point relative to the stator); per drive torque [N m]
/// (all of its torque on the station's spin), power [W] (that torque times
/// the spin: positive into the rotor) and windage_torque [N m] (its
/// -c_w |w| w part); per ball_bearing force_x, force_y [N] (on the race),
/// friction_torque [N m], max_ball_load [N], loaded_balls [1]; per
/// race_support with a housing stop stop_force [N] (the magnitude of the
/// stop's force on the race); with simulation dissipation_channels="on", per
/// race_support drag_power [W] (-torque times the race spin) and per
/// ring_contact friction_power [W] (|F_t v_slip|) and normal_force [N] and
/// per ball_bearing friction_power [W] (-friction torque times the inner
/// race's spin relative to the outer race); with simulation
/// beam_moments="on", per beam element of each flexible rotor (in mesh
/// order, owner beamElementOwner) bending_moment_a, bending_moment_b [N m]
/// (the magnitude of its elastic bending moment, both planes combined, at
/// its first and second node); per
/// housing x, y [m], tilt_x, tilt_y [rad] (its mass centre). Each group in
/// model order; forces in the stator's axes. A new element kind's group
/// goes after the last element group (before the housings, which the
/// direct engine's formulation writes itself), so that older models keep
/// their channels.
std::vector<OutputChannel> modelOutputChannels(const ModelDescription& model);

/// The owner of beam element `element` of a rotor whose mesh has node_count
/// nodes: "rotor_e03", zero-padded to the width of the node stations' names
/// ("rotor_n03"), so that element k is the one between nodes k and k + 1 and
/// the names sort in axial order. Both engines name their beams' channels
/// with it.
std::string beamElementOwner(const std::string& rotor, std::size_t element, std::size_t node_count);

/// modelOutputChannels(model).size(), without building the list.
std::size_t modelOutputChannelCount(const ModelDescription& model);

/// How many energy channels [J] a run appends after those (one per power
/// channel, StepHistoryRecorder::trackEnergies): each drive's energy, and
/// with simulation dissipation_channels each race support's drag_energy and
/// each ring contact's and ball bearing's friction_energy.
std::size_t modelEnergyChannelCount(const ModelDescription& model);

}  // namespace rotordrop
