#pragma once
// Equality of model descriptions, field by field, for the writer's round
// trip (read -> write -> read) and for anyone who needs to know whether two
// models are the same machine and run.

#include <string>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// The first field in which the two descriptions differ, as
/// "ring_contacts[1] (aux_contact).stick_stiffness_N_m: 1e+08 != 2e+08";
/// empty when they are equal. Numbers are compared exactly. Where a value
/// came from is not part of the model: source_file and every source_line
/// are ignored. The derived parts (the flexible rotor's node stations, race
/// positions, the mesh's node positions and element count) are compared,
/// since the engines use them.
std::string modelDifference(const ModelDescription& a, const ModelDescription& b);

}  // namespace rotordrop
