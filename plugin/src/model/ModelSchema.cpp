#include "rotordrop/model/ModelSchema.h"

#include <sstream>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {
namespace {

using K = QuantityKind;

AttributeSchema required(std::string name, QuantityKind kind, std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.required = true;
  attribute.doc = std::move(doc);
  return attribute;
}

AttributeSchema optional(std::string name, QuantityKind kind, std::string default_value,
                         std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.default_value = std::move(default_value);
  attribute.doc = std::move(doc);
  return attribute;
}

AttributeSchema derived(std::string name, QuantityKind kind, std::string default_note,
                        std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = kind;
  attribute.default_note = std::move(default_note);
  attribute.doc = std::move(doc);
  return attribute;
}

// The keywords of an enum's values, the first being the default.
template <class Enum, std::size_t N>
std::vector<std::string> keywords(const Enum (&values)[N]) {
  std::vector<std::string> words;
  for (const Enum value : values) words.push_back(keyword(value));
  return words;
}

AttributeSchema choice(std::string name, std::vector<std::string> choices, std::string doc) {
  AttributeSchema attribute;
  attribute.name = std::move(name);
  attribute.kind = K::Choice;
  attribute.default_value = choices.front();
  attribute.choices = std::move(choices);
  attribute.doc = std::move(doc);
  return attribute;
}

AttributeSchema nameAttribute() {
  return required("name", K::Name, "unique name across all elements");
}

// Ranges. Lower bounds: 0 where a zero coefficient switches a term off
// (stiffness, damping, unbalance, friction), exclusive 0 where the model
// divides by the value or a body would be massless. Upper bounds only where
// the physics or a solver sets one.
using B = ValueRange::Bound;
const ValueRange kAnySign{};
const ValueRange kNonNegative{B::Inclusive, 0, B::None, 0};
const ValueRange kPositive{B::Exclusive, 0, B::None, 0};
// A relative accuracy of 1 or more means no error control (Simbody's
// integrators abort on it).
const ValueRange kRelativeAccuracy{B::Exclusive, 0, B::Exclusive, 1};
// Hertz: 1.5 for a point contact, about 1.1 for a line contact; empirical
// fits of rolling-element and polymer contacts stay below 3. Below 1 the
// contact stiffness dN/dd is infinite at first touch.
const ValueRange kContactExponent{B::Inclusive, 1, B::Inclusive, 3};
// Dry friction of auxiliary-bearing material pairs is 0.05..0.6; clean metals
// in vacuum reach about 1.5. Above 2 it is a misplaced decimal point.
const ValueRange kFrictionCoefficient{B::Inclusive, 0, B::Inclusive, 2};
// Rolling-bearing friction coefficients are 0.001..0.01; 1 would be a
// sliding contact, not a rolling element bearing.
const ValueRange kRollingDragCoefficient{B::Inclusive, 0, B::Inclusive, 1};

AttributeSchema ranged(AttributeSchema attribute, const ValueRange& range,
                       std::string phrase = "") {
  attribute.range = range;
  attribute.phrase = std::move(phrase);
  return attribute;
}

std::vector<ElementSchema> buildSchema() {
  std::vector<ElementSchema> schema;

  schema.push_back(
      {"rotordrop", false, true,
       {required("format", K::FormatVersion, "model format version; must be 1"),
        derived("title", K::Text, "the included base's title, else empty",
                "human-readable title; a case's title replaces its base's")},
       "root element of every model file"});

  schema.push_back({"include", false, false,
                    {required("file", K::Text,
                              "path of the base model, relative to the including file")},
                    "brings in all children of another model file at this point"});

  schema.push_back({"set", false, false,
                    {required("path", K::Text,
                              "element name + '.' + attribute, or gravity.X / simulation.X"),
                     required("value", K::Text, "new value, as it would be written in the element")},
                    "overrides one attribute of an element defined anywhere in the model"});

  schema.push_back({"gravity", false, true,
                    {optional("x", K::Acceleration, "9.81",
                              "x component; x is vertical, downward, in the paper's rig"),
                     optional("y", K::Acceleration, "0", "y component")},
                    "uniform gravity in the x-y plane"});

  // A massless or inertia-less free body makes the mass matrix singular.
  schema.push_back(
      {"station", true, false,
       {nameAttribute(), ranged(required("mass", K::Mass, "lumped mass"), kPositive),
        ranged(required("polar_inertia", K::PolarInertia,
                        "polar moment of inertia about the centre of mass"),
               kPositive),
        ranged(optional("unbalance", K::Length, "0", "eccentricity e_u of the centre of mass"),
               kNonNegative, "an unbalance eccentricity"),
        ranged(required("shaft_radius", K::Length, "radius of the shaft surface that touches rings"),
               kPositive, "a shaft radius"),
        optional("spin", K::AngularSpeed, "0", "initial spin about +z")},
       "rigid rotor station (lumped shaft mass) with x, y and spin"});

  schema.push_back({"race", true, false,
                    {nameAttribute(), ranged(required("mass", K::Mass, "mass"), kPositive),
                     ranged(required("polar_inertia", K::PolarInertia, "polar moment of inertia"),
                            kPositive),
                     optional("spin", K::AngularSpeed, "0", "initial spin about +z")},
                    "auxiliary-bearing inner race: a free body with x, y and spin"});

  schema.push_back(
      {"shaft", true, false,
       {nameAttribute(),
        required("stations", K::NameList, "ordered station names, at least two, no repeats"),
        ranged(required("bending_stiffness", K::Stiffness, "Ks"), kNonNegative),
        ranged(optional("bending_damping", K::Damping, "0", "Cs"), kNonNegative),
        ranged(required("torsional_stiffness", K::TorsionalStiffness, "Ks_theta"), kNonNegative),
        ranged(optional("torsional_damping", K::TorsionalDamping, "0", "Cs_theta"), kNonNegative)},
       "elastic shaft coupling a chain of stations (bending and torsion)"});

  // The AMB is its closed-loop equivalent spring-damper, so its stiffness is
  // not the negative open-loop stiffness of the magnet.
  schema.push_back({"magnetic_bearing", true, false,
                    {nameAttribute(), required("station", K::Reference, "supported station"),
                     ranged(required("stiffness", K::Stiffness, "Km"), kNonNegative),
                     ranged(optional("damping", K::Damping, "0", "Cm"), kNonNegative)},
                    "active magnetic bearing: isotropic spring-damper to the housing"});

  {
    // Only the direct terms must be >= 0; the cross-coupled terms of a
    // journal bearing can have either sign (Table 1 has Cyx = -210 N*s/m).
    ElementSchema fluid_film{"fluid_film_bearing", true, false,
                             {nameAttribute(),
                              required("station", K::Reference, "supported station")},
                             "eight-coefficient linearized fluid-film (journal) bearing"};
    for (const char* direct : {"kxx", "kyy"})
      fluid_film.attributes.push_back(ranged(required(direct, K::Stiffness, "direct stiffness"),
                                             kNonNegative, "a direct stiffness"));
    for (const char* cross : {"kxy", "kyx"})
      fluid_film.attributes.push_back(required(cross, K::Stiffness, "cross-coupled stiffness"));
    for (const char* direct : {"cxx", "cyy"})
      fluid_film.attributes.push_back(ranged(required(direct, K::Damping, "direct damping"),
                                             kNonNegative, "a direct damping coefficient"));
    for (const char* cross : {"cxy", "cyx"})
      fluid_film.attributes.push_back(required(cross, K::Damping, "cross-coupled damping"));
    schema.push_back(fluid_film);
  }

  schema.push_back(
      {"race_support", true, false,
       {nameAttribute(), required("race", K::Reference, "supported race"),
        ranged(required("stiffness", K::Stiffness, "Kb"), kNonNegative),
        ranged(optional("damping", K::Damping, "0", "Cb"), kNonNegative),
        ranged(optional("torsional_damping", K::TorsionalDamping, "0",
                        "Cb_theta, viscous drag on race spin"),
               kNonNegative),
        ranged(optional("drag_coefficient", K::Dimensionless, "0",
                        "mu_brg of the rolling drag torque mu_brg N R on race spin (N: support load)"),
               kRollingDragCoefficient, "a drag coefficient"),
        // A zero moment arm would silently cancel the drag coefficient.
        ranged(derived("drag_radius", K::Length,
                       "the ring radius (shaft radius + clearance) of the first ring_contact on "
                       "this race",
                       "R of the drag torque; needed when drag_coefficient > 0"),
               kPositive, "a drag radius")},
       "support of a race in the housing (rolling elements)"});

  schema.push_back(
      {"ring_contact", true, false,
       {nameAttribute(), required("station", K::Reference, "station whose shaft is inside the ring"),
        derived("race", K::Reference, "absent: the ring is fixed in the housing",
                "race that forms the ring"),
        ranged(required("clearance", K::Length, "radial clearance c"), kPositive,
               "a radial clearance"),
        ranged(required("stiffness", K::ContactStiffness, "Kc in N/m^n (SI number, no suffix)"),
               kPositive, "a contact stiffness"),
        ranged(optional("damping", K::Damping, "0", "Cc (laws linear and hertz)"), kNonNegative),
        choice("law", keywords(kNormalForceLaws), "normal force law"),
        ranged(derived("exponent", K::Dimensionless, "1 for linear, 1.5 otherwise",
                       "n of Kc d^n; linear requires 1"),
               kContactExponent, "a contact exponent"),
        ranged(optional("hunt_crossley_damping", K::InverseVelocity, "0",
                        "alpha (law hunt-crossley only)"),
               kNonNegative, "a Hunt-Crossley damping"),
        choice("friction", keywords(kFrictionLaws), "tangential friction law"),
        ranged(derived("static_friction", K::Dimensionless, "required unless friction is none",
                       "mu_s"),
               kFrictionCoefficient, "a friction coefficient"),
        ranged(derived("kinetic_friction", K::Dimensionless, "required unless friction is none",
                       "mu_d, <= mu_s"),
               kFrictionCoefficient, "a friction coefficient"),
        // The bristle law divides by k_t and c_t, the sliding state by tau,
        // the Stribeck law by v_st.
        ranged(optional("stick_stiffness", K::Stiffness, "1e8", "bristle stiffness k_t (stick-slip)"),
               kPositive),
        ranged(optional("stick_damping", K::Damping, "3e4", "bristle damping c_t (stick-slip)"),
               kPositive),
        ranged(optional("slip_transition_time", K::Time, "1e-4",
                        "time constant tau of the static-to-kinetic switch (stick-slip)"),
               kPositive),
        ranged(optional("stribeck_velocity", K::Velocity, "0.01", "v_st (stribeck)"), kPositive)},
       "compliant contact of a station's shaft inside a ring"});

  schema.push_back({"failure", false, false,
                    {ranged(required("time", K::Time, "failure time"), kNonNegative, "a failure time"),
                     required("elements", K::NameList,
                              "force elements that stop producing force at that time")},
                    "scheduled loss of force elements (the drop)"});

  schema.push_back({"perturbation", false, false,
                    {ranged(required("time", K::Time, "time of the displacement"), kNonNegative,
                            "a perturbation time"),
                     required("body", K::Reference, "station or race moved"),
                     optional("dx", K::Length, "0", "displacement along x"),
                     optional("dy", K::Length, "0", "displacement along y")},
                    "moves a body's centre at a time without changing its velocity"});

  schema.push_back(
      {"simulation", false, true,
       {ranged(optional("end_time", K::Time, "0.3", "end of the simulation"), kPositive,
               "an end time"),
        ranged(optional("output_interval", K::Time, "1e-4",
                        "reporting interval, <= end_time; (end_time / output_interval + 1) "
                        "samples must fit the output limits"),
               kPositive, "an output interval"),
        choice("integrator", keywords(kIntegratorKinds), "time integrator"),
        ranged(optional("accuracy", K::Dimensionless, "1e-6",
                        "relative accuracy of the adaptive integrators"),
               kRelativeAccuracy, "an accuracy"),
        ranged(optional("step", K::Time, "1e-5",
                        "step of the fixed-step integrators, <= output_interval for rk3, "
                        "rk-merson-fixed and rk4"),
               kPositive, "a step")},
       "integration settings"});

  return schema;
}

}  // namespace

bool ValueRange::contains(double value_si) const {
  switch (lower_kind) {
    case Bound::Inclusive: if (!(value_si >= lower)) return false; break;
    case Bound::Exclusive: if (!(value_si > lower)) return false; break;
    case Bound::None: break;
  }
  switch (upper_kind) {
    case Bound::Inclusive: if (!(value_si <= upper)) return false; break;
    case Bound::Exclusive: if (!(value_si < upper)) return false; break;
    case Bound::None: break;
  }
  return true;
}

std::string ValueRange::text() const {
  std::ostringstream out;
  if (lower_kind != Bound::None && upper_kind != Bound::None) {
    out << "in " << (lower_kind == Bound::Inclusive ? "[" : "(") << lower << ", " << upper
        << (upper_kind == Bound::Inclusive ? "]" : ")");
  } else if (lower_kind != Bound::None) {
    out << (lower_kind == Bound::Inclusive ? ">= " : "> ") << lower;
  } else if (upper_kind != Bound::None) {
    out << (upper_kind == Bound::Inclusive ? "<= " : "< ") << upper;
  } else {
    out << "any";
  }
  return out.str();
}

double outputSampleBytes(std::size_t station_count, std::size_t race_count,
                         std::size_t contact_count) {
  constexpr double kDouble = sizeof(double);
  constexpr double kVectorHeader = sizeof(std::vector<double>);
  // glibc malloc: a 16-byte header per block (and 16-byte granularity).
  constexpr double kHeapBlockOverhead = 16;
  const double bodies = static_cast<double>(station_count) + static_cast<double>(race_count);
  const double payload = kDouble * (1 + 3 * bodies + 4 * static_cast<double>(contact_count));
  const int blocks = (station_count > 0) + (race_count > 0) + (contact_count > 0);
  return payload + 3 * kVectorHeader + blocks * kHeapBlockOverhead;
}

const AttributeSchema* ElementSchema::attribute(const std::string& attribute_name) const {
  for (const auto& candidate : attributes)
    if (candidate.name == attribute_name) return &candidate;
  return nullptr;
}

const std::vector<ElementSchema>& modelSchema() {
  static const std::vector<ElementSchema> schema = buildSchema();
  return schema;
}

const ElementSchema* findElementSchema(const std::string& element_name) {
  for (const auto& element : modelSchema())
    if (element.name == element_name) return &element;
  return nullptr;
}

}  // namespace rotordrop
