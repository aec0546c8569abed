#pragma once
// The checks between the attributes of one description (kinetic friction not
// above static, a coefficient the chosen law ignores, balls that fit on their
// pitch circle, a stop with its clearance), and the ranges of the derived
// members the schema does not bind (a drag radius that is 0 when unused).
// Said once, for both ways a description is made: the reader reports a
// problem at the file and line of the attribute, quoting values as they
// were written (ModelReader.cpp); requireDeclaredRanges (DeclaredRanges.h)
// reports it with the element's kind and name, quoting values in SI.
//
// What is about the file's form rather than the description stays in the
// reader: a coefficient that must be written, a value that must be a whole
// number, an attribute given with a form that derives it.

#include <optional>
#include <string>
#include <typeindex>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {

/// The first problem a check finds: the attribute it is about, named as in
/// the file, and the rest of the sentence after that attribute ("is 0.5,
/// greater than static_friction 0.3; expected kinetic friction <= static
/// friction"). The reader writes "attribute 'kinetic_friction' " before it,
/// code "<ring_contact> 'c': kinetic_friction ".
struct DescriptionProblem {
  std::string attribute;
  std::string message;
};

/// How a check quotes the values in its messages.
class QuotedValues {
 public:
  virtual ~QuotedValues() = default;
  /// The attribute's value, whose member holds value_si: as written in the
  /// file ("2 mm"), or in SI with its unit ("0.002 m").
  virtual std::string value(const std::string& attribute, double value_si) const = 0;
  /// Where an absent derived attribute would have been taken from ("<ring_contact>
  /// on race 'R'"), for "there is no drag_radius and no <ring_contact> on race
  /// 'R' to take it from"; empty when nothing would have given it (code).
  virtual std::string source(const std::string& attribute) const;
};

/// Values in SI with their units, for descriptions built in code: the
/// attribute's kind is looked up in the schema of `element` ("ring_contact").
class SiValues : public QuotedValues {
 public:
  explicit SiValues(std::string element);
  std::string value(const std::string& attribute, double value_si) const override;

 private:
  std::string element_;
};

/// formatQuantity, or "nan", "inf", "-inf" for a value that is not finite.
std::string quotedSi(double value_si, QuantityKind kind);

// One check per description kind that has checks of its own. Each assumes
// that the bound attributes are in their declared ranges (the reader's
// conversion and requireDeclaredRanges check those first).

/// exponent 1 with law linear; damping 0 with law hunt-crossley;
/// hunt_crossley_damping only with hunt-crossley; kinetic_friction <=
/// static_friction unless friction is none.
std::optional<DescriptionProblem> checkRingContact(const RingContactDescription& contact,
                                                   const QuotedValues& quoted);
/// pitch_diameter > ball_diameter; Z D < pi d_m; bore_diameter 0 (unused) or
/// in its range, and > 0 when friction_coefficient > 0.
std::optional<DescriptionProblem> checkBallBearing(const BallBearingDescription& bearing,
                                                   const QuotedValues& quoted);
/// drag_radius and stop_clearance 0 (unused) or in their ranges; a drag
/// coefficient needs a drag radius; a stop (stop_stiffness > 0) needs its
/// clearance, and a clearance or a stop damping needs a stop.
std::optional<DescriptionProblem> checkRaceSupport(const RaceSupportDescription& support,
                                                   const QuotedValues& quoted);
/// end_torque finite, and different from torque only with ramp_time > 0.
std::optional<DescriptionProblem> checkDrive(const DriveDescription& drive,
                                             const QuotedValues& quoted);
/// A shear modulus above E / 3 (Poisson's ratio below 0.5), finite.
std::optional<DescriptionProblem> checkMaterial(const MaterialDescription& material,
                                                const QuotedValues& quoted);
/// inner_diameter < outer_diameter; elements in its range.
std::optional<DescriptionProblem> checkSection(const ShaftSectionDescription& section,
                                               const QuotedValues& quoted);
/// mass, polar and diametral inertia in their ranges (the reader derives
/// them from the geometry form).
std::optional<DescriptionProblem> checkDisk(const DiskDescription& disk, const QuotedValues& quoted);
/// The magnet's four constants and the proportional gain and current limit
/// in their ranges; with law nonlinear, current_limit <= bias_current; the
/// chosen controller's parameters and no other's (the PID's gains, or a
/// proper transfer function with a_n != 0, of order at most
/// kMaxTransferFunctionOrder, not all zero, without a common factor s).
std::optional<DescriptionProblem> checkControlledMagneticBearing(
    const ControlledMagneticBearingDescription& amb, const QuotedValues& quoted);
/// A scheduled failure's time, a triggered one's level in their ranges; a
/// mode's parameters are 0 unless the failure has that mode.
std::optional<DescriptionProblem> checkFailure(const FailureEvent& failure, const QuotedValues& quoted);
/// output_interval <= end_time.
std::optional<DescriptionProblem> checkSimulation(const SimulationSettings& simulation,
                                                  const QuotedValues& quoted);

/// beam_moments only on a model with beam elements (a flexible rotor's
/// mesh): on the lumped form it would add nothing, which is refused rather
/// than passed silently. A check across the settings and the rotor, so not
/// one of checkDescription's.
std::optional<DescriptionProblem> checkBeamMoments(const ModelDescription& model);

/// The check of descriptions of type `owner` applied to `description`; no
/// problem for a type without checks of its own.
std::optional<DescriptionProblem> checkDescription(std::type_index owner, const void* description,
                                                   const QuotedValues& quoted);

}  // namespace rotordrop
