#pragma once
// Writing a resolved model back to the XML format (docs/model-format.md,
// "Writing a model back"): one file, no <include> or <set>, every attribute
// written explicitly (defaults too) as an SI number with its SI unit, so that
// reading the file gives a description equal to the one written
// (modelDifference in ModelComparison.h is empty).

#include <ostream>
#include <string>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// Writes the model as XML. A flexible rotor is written in its source form:
/// materials (with shear_modulus, not poisson_ratio), the rotor with its mesh
/// controls, sections in axial order and disks by mass and inertias (the
/// geometry form's derived values); elements on it by rotor= and position=
/// (their node's position), never by the generated node station names,
/// which the reader derives again from the same mesh. Attributes with an
/// "absent" meaning (housing, race, a drag_radius derived as 0) are left out
/// when the description has that meaning. Throws std::invalid_argument for a
/// description the format cannot express (a station that is not a node of
/// the flexible rotor in a flexible model, a non-finite value).
void writeModelXml(const ModelDescription& model, std::ostream& out);

/// writeModelXml into a string.
std::string modelXml(const ModelDescription& model);

}  // namespace rotordrop
