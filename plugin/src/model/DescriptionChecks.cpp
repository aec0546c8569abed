#include "rotordrop/model/DescriptionChecks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "MessageNumbers.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/TransferFunctionController.h"

namespace rotordrop {
namespace {

using Problem = std::optional<DescriptionProblem>;

const AttributeSchema& declared(const char* element, const char* attribute) {
  const ElementSchema* schema = findElementSchema(element);
  const AttributeSchema* found = schema ? schema->attribute(attribute) : nullptr;
  if (!found)
    throw std::logic_error(std::string("description checks: the schema has no <") + element +
                           "> attribute '" + attribute + "'");
  return *found;
}

std::string phraseOf(const AttributeSchema& attribute) {
  return attribute.phrase.empty() ? quantityDimension(attribute.kind).phrase : attribute.phrase;
}

/// A derived member the schema cannot bind (the reader computes it, or its
/// absent value 0 is outside its range): finite and in the attribute's
/// declared range, or 0 where 0 means the term is unused. Worded as
/// requireDeclaredRanges words a bound attribute; the reader has checked
/// the range of a given value before, so only code gets here.
Problem derivedInRange(const char* element, const char* attribute, double value,
                       const QuotedValues& quoted, bool zero_when_unused = false) {
  const AttributeSchema& schema = declared(element, attribute);
  const bool finite = std::isfinite(value);
  if (finite && (schema.range.contains(value) || (zero_when_unused && value == 0))) return std::nullopt;
  const std::string expected = finite ? schema.range.text() : std::string("a finite number");
  return DescriptionProblem{attribute, "is " + quoted.value(attribute, value) + "; expected " +
                                           expected + " (" + phraseOf(schema) + ")" +
                                           (zero_when_unused && finite ? ", or 0 when unused" : "")};
}

/// " and no <ring_contact> on race 'R' to take it from", or nothing.
std::string takenFrom(const QuotedValues& quoted, const std::string& attribute) {
  const std::string source = quoted.source(attribute);
  return source.empty() ? "" : " and no " + source + " to take it from";
}

}  // namespace

std::string QuotedValues::source(const std::string&) const { return ""; }

SiValues::SiValues(std::string element) : element_(std::move(element)) {}

std::string SiValues::value(const std::string& attribute, double value_si) const {
  const ElementSchema* schema = findElementSchema(element_);
  const AttributeSchema* found = schema ? schema->attribute(attribute) : nullptr;
  const QuantityKind kind =
      found && isNumericKind(found->kind) ? found->kind : QuantityKind::Dimensionless;
  return quotedSi(value_si, kind);
}

std::string quotedSi(double value_si, QuantityKind kind) {
  if (!std::isfinite(value_si)) {
    std::ostringstream text;
    text << value_si;
    return text.str();
  }
  return formatQuantity(value_si, kind);
}

Problem checkRingContact(const RingContactDescription& contact, const QuotedValues& quoted) {
  const bool hunt_crossley = contact.normal_law == NormalForceLaw::HertzHuntCrossley;
  if (contact.normal_law == NormalForceLaw::LinearSpringDamper && contact.hertz_exponent != 1.0)
    return DescriptionProblem{"exponent", "is " + quoted.value("exponent", contact.hertz_exponent) +
                                              " but law is linear; expected exponent 1 for the "
                                              "linear law (or law=\"hertz\" for n != 1)"};
  // A coefficient the chosen law ignores is a silent mistake: reject it.
  if (hunt_crossley && contact.contact_damping_N_s_m != 0)
    return DescriptionProblem{"damping", "is " + quoted.value("damping", contact.contact_damping_N_s_m) +
                                             " but law hunt-crossley does not use it; expected "
                                             "damping 0 with hunt_crossley_damping for that law"};
  if (!hunt_crossley && contact.hunt_crossley_damping_s_m != 0)
    return DescriptionProblem{
        "hunt_crossley_damping",
        "is " + quoted.value("hunt_crossley_damping", contact.hunt_crossley_damping_s_m) +
            " but law is " + keyword(contact.normal_law) +
            "; expected it only with law=\"hunt-crossley\""};
  // Both laws move the friction limit from mu_s down to mu_d as slip sets
  // in; with friction none the coefficients are unused, not wrong.
  if (contact.friction_law != FrictionLaw::None && contact.kinetic_friction > contact.static_friction)
    return DescriptionProblem{
        "kinetic_friction",
        "is " + quoted.value("kinetic_friction", contact.kinetic_friction) +
            ", greater than static_friction " + quoted.value("static_friction", contact.static_friction) +
            "; expected kinetic friction <= static friction"};
  return std::nullopt;
}

Problem checkBallBearing(const BallBearingDescription& bearing, const QuotedValues& quoted) {
  if (Problem bore = derivedInRange("ball_bearing", "bore_diameter", bearing.bore_diameter_m, quoted, true))
    return bore;
  if (!(bearing.pitch_diameter_m > bearing.ball_diameter_m))
    return DescriptionProblem{"pitch_diameter",
                              "is " + quoted.value("pitch_diameter", bearing.pitch_diameter_m) +
                                  ", not greater than ball_diameter " +
                                  quoted.value("ball_diameter", bearing.ball_diameter_m) +
                                  "; expected pitch diameter > ball diameter (the balls sit on a "
                                  "circle around the inner race)"};
  // The balls must fit on the pitch circle: Z D < pi d_m.
  if (!(bearing.ball_count * bearing.ball_diameter_m < M_PI * bearing.pitch_diameter_m))
    return DescriptionProblem{"balls", "is " + quoted.value("balls", bearing.ball_count) +
                                           ", but that many balls of diameter " +
                                           quoted.value("ball_diameter", bearing.ball_diameter_m) +
                                           " do not fit on the pitch circle; expected Z D < pi d_m"};
  if (bearing.friction_coefficient > 0 && !(bearing.bore_diameter_m > 0))
    return DescriptionProblem{"friction_coefficient",
                              "is " + quoted.value("friction_coefficient", bearing.friction_coefficient) +
                                  " but there is no bore_diameter" + takenFrom(quoted, "bore_diameter") +
                                  "; expected a bore_diameter"};
  return std::nullopt;
}

Problem checkRaceSupport(const RaceSupportDescription& support, const QuotedValues& quoted) {
  // A zero moment arm would silently cancel the drag coefficient.
  if (Problem radius = derivedInRange("race_support", "drag_radius", support.drag_radius_m, quoted, true))
    return radius;
  if (Problem clearance =
          derivedInRange("race_support", "stop_clearance", support.stop_clearance_m, quoted, true))
    return clearance;
  if (support.drag_coefficient > 0 && !(support.drag_radius_m > 0))
    return DescriptionProblem{"drag_coefficient",
                              "is " + quoted.value("drag_coefficient", support.drag_coefficient) +
                                  " but there is no drag_radius" + takenFrom(quoted, "drag_radius") +
                                  "; expected a drag_radius"};
  if (support.hasStop() && support.stop_clearance_m == 0)
    return DescriptionProblem{"stop_stiffness",
                              "is " + quoted.value("stop_stiffness", support.stop_stiffness_N_m) +
                                  " but there is no stop_clearance; expected the radial travel at "
                                  "which the race meets the stop, stop_clearance " +
                                  declared("race_support", "stop_clearance").range.text()};
  if (!support.hasStop() && (support.stop_clearance_m != 0 || support.stop_damping_N_s_m != 0))
    return DescriptionProblem{support.stop_clearance_m != 0 ? "stop_clearance" : "stop_damping",
                              "gives a housing stop without stop_stiffness; expected stop_stiffness "
                              "> 0 with stop_clearance (and optionally stop_damping), or none of "
                              "them"};
  return std::nullopt;
}

Problem checkDrive(const DriveDescription& drive, const QuotedValues& quoted) {
  if (Problem end = derivedInRange("drive", "end_torque", drive.end_torque_N_m, quoted)) return end;
  // Without a ramp the drive torque is `torque` throughout: a different end
  // value would be ignored.
  if (drive.end_torque_N_m != drive.torque_N_m && !(drive.ramp_time_s > 0))
    return DescriptionProblem{"end_torque", "is " + quoted.value("end_torque", drive.end_torque_N_m) +
                                                " but there is no ramp; expected a ramp_time > 0 "
                                                "with end_torque (or only torque, for a constant "
                                                "drive)"};
  return std::nullopt;
}

Problem checkMaterial(const MaterialDescription& material, const QuotedValues& quoted) {
  const double modulus = material.youngs_modulus_Pa, shear = material.shear_modulus_Pa;
  if (Problem range = derivedInRange("material", "shear_modulus", shear, quoted)) return range;
  // nu = E / (2 G) - 1 >= 0.5: no isotropic material (its bulk modulus
  // would be infinite or negative), and the Timoshenko shear coefficient is
  // computed from this nu.
  if (!(shear > modulus / 3))
    return DescriptionProblem{"shear_modulus",
                              "is " + quoted.value("shear_modulus", shear) +
                                  ", not above youngs_modulus / 3 = " + detail::formatSi(modulus / 3, "Pa") +
                                  " (Poisson's ratio E / (2 G) - 1 would be " +
                                  detail::formatSi(modulus / (2 * shear) - 1, "") +
                                  "); expected a shear modulus > youngs_modulus / 3 for an "
                                  "isotropic material"};
  return std::nullopt;
}

Problem checkSection(const ShaftSectionDescription& section, const QuotedValues& quoted) {
  if (!(section.inner_diameter_m < section.outer_diameter_m))
    return DescriptionProblem{"inner_diameter",
                              "is " + quoted.value("inner_diameter", section.inner_diameter_m) +
                                  ", not less than outer_diameter " +
                                  quoted.value("outer_diameter", section.outer_diameter_m) +
                                  "; expected inner_diameter < outer_diameter"};
  return derivedInRange("section", "elements", section.min_elements, quoted);
}

Problem checkDisk(const DiskDescription& disk, const QuotedValues& quoted) {
  if (Problem mass = derivedInRange("disk", "mass", disk.mass_kg, quoted)) return mass;
  if (Problem polar = derivedInRange("disk", "polar_inertia", disk.polar_inertia_kg_m2, quoted))
    return polar;
  return derivedInRange("disk", "diametral_inertia", disk.diametral_inertia_kg_m2, quoted);
}

namespace {

/// The transfer function's coefficients: C(s) proper, a_n != 0, of bounded
/// order, acting, without a common factor s.
Problem checkTransferFunction(const ControlledMagneticBearingDescription& amb) {
  for (const auto& [attribute, list] : {std::pair<const char*, const std::vector<double>*>{
                                            "numerator", &amb.numerator},
                                        {"denominator", &amb.denominator}}) {
    if (list->empty())
      return DescriptionProblem{attribute, "is empty; expected the coefficients of C(s), highest "
                                           "power of s first"};
    if (!std::all_of(list->begin(), list->end(), [](double b) { return std::isfinite(b); }))
      return DescriptionProblem{attribute, "has a coefficient that is not finite; expected finite "
                                           "coefficients of C(s)"};
  }
  const std::size_t n = amb.denominator.size() - 1, m = amb.numerator.size() - 1;
  if (amb.denominator.front() == 0)
    return DescriptionProblem{"denominator", "starts with 0; expected a_n != 0 (leave out leading zeros)"};
  if (n > static_cast<std::size_t>(kMaxTransferFunctionOrder))
    return DescriptionProblem{"denominator", "is of order " + std::to_string(n) + "; expected at most " +
                                                 std::to_string(kMaxTransferFunctionOrder)};
  if (m > n)
    return DescriptionProblem{"numerator", "is of order " + std::to_string(m) +
                                               ", above the denominator's " + std::to_string(n) +
                                               "; expected a proper C(s) (m <= n)"};
  if (std::all_of(amb.numerator.begin(), amb.numerator.end(), [](double b) { return b == 0; }))
    return DescriptionProblem{"numerator", "is all zeros; expected a controller that acts (C(s) != 0)"};
  if (amb.numerator.back() == 0 && amb.denominator.back() == 0)
    return DescriptionProblem{"numerator", "and 'denominator' both end in 0 (a common factor s); "
                                           "expected C(s) with the factor cancelled (its state "
                                           "would have no equilibrium)"};
  return std::nullopt;
}

}  // namespace

Problem checkControlledMagneticBearing(const ControlledMagneticBearingDescription& amb,
                                       const QuotedValues& quoted) {
  const char* const kAmb = "controlled_magnetic_bearing";
  // The reader derives two of the magnet's four constants from the other two.
  for (const auto& [attribute, value] :
       {std::pair<const char*, double>{"current_stiffness", amb.current_stiffness_N_A},
        {"position_stiffness", amb.position_stiffness_N_m},
        {"magnet_constant", amb.magnet_constant_N_m2_A2},
        {"air_gap", amb.air_gap_m},
        {"current_limit", amb.current_limit_A}})
    if (Problem range = derivedInRange(kAmb, attribute, value, quoted)) return range;
  if (amb.law == AmbForceLaw::Nonlinear && amb.current_limit_A > amb.bias_current_A)
    return DescriptionProblem{"current_limit",
                              "is " + quoted.value("current_limit", amb.current_limit_A) +
                                  ", above the bias current; expected at most bias_current with "
                                  "law=\"nonlinear\" (a coil current i0 - ic would reverse)"};
  // The controller's own parameters and no other's: the other's would be
  // ignored.
  const std::string controller = keyword(amb.controller);
  const auto notUsed = [&](const char* attribute, const char* belongs_to) {
    return DescriptionProblem{attribute, "is given with controller=\"" + controller +
                                             "\"; expected it only with controller=\"" +
                                             belongs_to + "\""};
  };
  if (amb.controller == AmbController::Pid) {
    if (Problem gain = derivedInRange(kAmb, "proportional_gain", amb.proportional_gain_A_m, quoted))
      return gain;
    if (!amb.numerator.empty()) return notUsed("numerator", "transfer_function");
    if (!amb.denominator.empty()) return notUsed("denominator", "transfer_function");
    return std::nullopt;
  }
  if (amb.proportional_gain_A_m != 0) return notUsed("proportional_gain", "pid");
  if (amb.integral_gain_A_m_s != 0) return notUsed("integral_gain", "pid");
  if (amb.derivative_gain_A_s_m != 0) return notUsed("derivative_gain", "pid");
  return checkTransferFunction(amb);
}

Problem checkFailure(const FailureEvent& failure, const QuotedValues& quoted) {
  // A triggered failure has no time before the run (NaN).
  if (!failure.triggered()) {
    if (Problem time = derivedInRange("failure", "time", failure.time_s, quoted)) return time;
  } else if (Problem level = derivedInRange("failure", "above", failure.threshold, quoted)) {
    return level;
  }
  const std::string mode = keyword(failure.mode);
  const auto notUsed = [&](const char* attribute, const char* belongs_to) {
    return DescriptionProblem{attribute, "is given with mode=\"" + mode +
                                             "\"; expected it only with mode=\"" + belongs_to + "\""};
  };
  if (failure.mode == FailureMode::Sensor) {
    if (Problem gain = derivedInRange("failure", "sensor_gain", failure.sensor_gain, quoted)) return gain;
    if (Problem offset = derivedInRange("failure", "sensor_offset", failure.sensor_offset_m, quoted))
      return offset;
  } else {
    if (failure.sensor_gain != 0) return notUsed("sensor_gain", "sensor");
    if (failure.sensor_offset_m != 0) return notUsed("sensor_offset", "sensor");
  }
  if (failure.mode == FailureMode::Amplifier)
    return derivedInRange("failure", "current_limit", failure.current_limit_A, quoted);
  if (failure.current_limit_A != 0) return notUsed("current_limit", "amplifier");
  return std::nullopt;
}

Problem checkSimulation(const SimulationSettings& simulation, const QuotedValues& quoted) {
  // A fixed step may be longer than the output interval: the engines
  // interpolate the samples within the steps.
  if (simulation.output_interval_s > simulation.end_time_s)
    return DescriptionProblem{"output_interval",
                              "is " + quoted.value("output_interval", simulation.output_interval_s) +
                                  ", longer than end_time " +
                                  quoted.value("end_time", simulation.end_time_s) +
                                  "; expected output_interval <= end_time"};
  return std::nullopt;
}

Problem checkBeamMoments(const ModelDescription& model) {
  if (!model.simulation.beam_moments) return std::nullopt;
  for (const auto& mesh : model.rotor_meshes)
    if (!mesh.elements.empty()) return std::nullopt;
  return DescriptionProblem{"beam_moments",
                            "is \"on\", but the model has no beam elements (its rotor is the lumped "
                            "<station> form); expected beam_moments=\"off\", or a flexible <rotor>"};
}

namespace {

using TypeErasedCheck = std::function<Problem(const void*, const QuotedValues&)>;

template <class Description>
std::pair<const std::type_index, TypeErasedCheck> entry(Problem (*check)(const Description&,
                                                                          const QuotedValues&)) {
  return {std::type_index(typeid(Description)), [check](const void* description, const QuotedValues& quoted) {
            return check(*static_cast<const Description*>(description), quoted);
          }};
}

}  // namespace

Problem checkDescription(std::type_index owner, const void* description, const QuotedValues& quoted) {
  static const std::map<std::type_index, TypeErasedCheck> checks = {
      entry(&checkRingContact), entry(&checkBallBearing), entry(&checkRaceSupport),
      entry(&checkDrive),       entry(&checkMaterial),    entry(&checkSection),
      entry(&checkDisk),        entry(&checkControlledMagneticBearing),
      entry(&checkFailure),     entry(&checkSimulation)};
  const auto check = checks.find(owner);
  if (check == checks.end()) return std::nullopt;
  return check->second(description, quoted);
}

}  // namespace rotordrop
