#pragma once
// A named quantity that a model element reports at every output sample
// (issue "Real machines": outputs owned by the elements). Both engines
// declare the same channels, in the same order, for the same model, so that
// trajectory.csv, the metrics and the figures can look a quantity up by its
// name whatever engine made it.

#include <string>

namespace rotordrop {

/// One output channel: who reports it, what it is, and its SI unit.
///
/// Naming rule, shared by both engines (docs/results-format.md lists every
/// channel): `owner` is the element's or body's name from the model;
/// `quantity` a lower-case identifier; forces and moments are those the
/// element applies to the body it is named after in the element table
/// (rotor for a bearing, race for a race support, housing for a mount), in
/// the axes of the stator's frame (Ground for the paper rig).
struct OutputChannel {
  std::string owner;     // e.g. "AMB1"
  std::string quantity;  // e.g. "force_x"
  std::string unit;      // e.g. "N"

  /// "owner.quantity", the CSV column's name before its " [unit]".
  std::string column() const { return owner + "." + quantity; }
  bool operator==(const OutputChannel& other) const {
    return owner == other.owner && quantity == other.quantity && unit == other.unit;
  }
};

}  // namespace rotordrop
