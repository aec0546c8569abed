#pragma once
// Physical quantities in model files: a number with an optional unit suffix,
// converted to SI. The unit table here is the single source of the suffixes
// the reader accepts and docs/model-format.md lists.

#include <stdexcept>
#include <string>
#include <vector>

namespace rotordrop {

/// What an attribute's value is. The numeric kinds carry a physical dimension
/// and a list of accepted unit suffixes; the others are text of some shape.
enum class QuantityKind {
  // Numeric, dimensioned or not.
  Dimensionless,       // friction coefficients, exponents, accuracy
  Length,              // m
  Time,                // s
  AngularSpeed,        // rad/s
  Mass,                // kg
  PolarInertia,        // kg*m^2
  Stiffness,           // N/m
  Damping,             // N*s/m
  TorsionalStiffness,  // N*m/rad
  TorsionalDamping,    // N*m*s/rad
  Acceleration,        // m/s^2
  Velocity,            // m/s
  InverseVelocity,     // s/m (Hunt-Crossley alpha)
  Modulus,             // Pa (Young's and shear moduli)
  Density,             // kg/m^3
  Angle,               // rad
  Unbalance,           // kg*m (mass times eccentricity)
  ContactStiffness,    // N/m^n: its dimension depends on the exponent n, so
                       // it takes no suffix (SI numbers only)
  Current,             // A (coil currents)
  ForcePerCurrent,     // N/A (an AMB's current stiffness ki)
  MagnetConstant,      // N*m^2/A^2 (an electromagnet's k_m in F = k_m i^2/g^2)
  CurrentPerLength,    // A/m (a controller's proportional gain)
  CurrentPerLengthTime,  // A/(m*s) (integral gain)
  CurrentTimePerLength,  // A*s/m (derivative gain)
  CurrentRate,         // A/s (an amplifier's slew rate)
  Torque,              // N*m
  WindageCoefficient,  // N*m*s^2/rad^2 (torque per squared spin)
  // Text.
  Text,           // free text (a title, a file path, a set path or value)
  Name,           // an element name: letters, digits, '_' and '-'
  NameList,       // whitespace-separated element names
  NumberList,     // whitespace-separated plain numbers in SI (a transfer
                  // function's coefficients, each of its own dimension)
  Reference,      // the name of another element
  Choice,         // one of a fixed set of words
  FormatVersion,  // the model format version number
};

/// One accepted unit suffix and its factor to SI (value_SI = value * factor).
struct UnitSuffix {
  std::string suffix;
  double to_si;
};

/// The dimension of a numeric kind: its SI unit, a phrase for messages ("a
/// length") and all accepted suffixes (the SI one first).
struct QuantityDimension {
  QuantityKind kind;
  std::string phrase;   // "a length"
  std::string si_unit;  // "m"; empty for dimensionless quantities
  std::vector<UnitSuffix> units;
};

/// True for the kinds whose values are numbers.
bool isNumericKind(QuantityKind kind);
/// The dimension of a numeric kind; throws std::logic_error for text kinds.
const QuantityDimension& quantityDimension(QuantityKind kind);
/// All numeric kinds with their units, in a fixed order (for docs and tests).
const std::vector<QuantityDimension>& allQuantityDimensions();

/// A problem with a single value, without location; the reader adds file:line.
class QuantityError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A parsed numeric value.
struct Quantity {
  double value_si = 0;
  /// The value as written, with the SI unit appended when no suffix was
  /// given, for messages: "-3 kg", "22000 rpm".
  std::string as_written;
};

/// Parses "<number>[whitespace]<unit>" for a numeric kind. Throws
/// QuantityError for a non-number, a number outside the range of a double, an
/// unknown unit or a unit of another kind (naming the allowed units), and for
/// a value that is not finite or is subnormal after conversion to SI
/// ("1e303 N/um", "1e-320"); zero is accepted.
Quantity parseQuantity(const std::string& text, QuantityKind kind);

/// The inverse of parseQuantity for a value in SI: the shortest number that
/// reads back to exactly value_si, followed by the SI unit of the kind
/// ("0.00025 m", "1.5e-05 s", "0.3" for dimensionless kinds and contact
/// stiffnesses). What the model writer puts in every numeric attribute.
std::string formatQuantity(double value_si, QuantityKind kind);

/// "m, mm, um, µm": the accepted suffixes of a numeric kind, for messages.
std::string allowedUnitsText(QuantityKind kind);

}  // namespace rotordrop
