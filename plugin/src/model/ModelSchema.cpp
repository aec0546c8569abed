#include "rotordrop/model/ModelSchema.h"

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

std::vector<ElementSchema> buildSchema() {
  std::vector<ElementSchema> schema;

  schema.push_back({"rotordrop", false, true,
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

  schema.push_back({"station", true, false,
                    {nameAttribute(), required("mass", K::Mass, "lumped mass, > 0"),
                     required("polar_inertia", K::PolarInertia,
                              "polar moment of inertia about the centre of mass, > 0"),
                     optional("unbalance", K::Length, "0",
                              "eccentricity e_u of the centre of mass, >= 0"),
                     required("shaft_radius", K::Length,
                              "radius of the shaft surface that touches rings, > 0"),
                     optional("spin", K::AngularSpeed, "0", "initial spin about +z")},
                    "rigid rotor station (lumped shaft mass) with x, y and spin"});

  schema.push_back({"race", true, false,
                    {nameAttribute(), required("mass", K::Mass, "mass, > 0"),
                     required("polar_inertia", K::PolarInertia, "polar moment of inertia, > 0"),
                     optional("spin", K::AngularSpeed, "0", "initial spin about +z")},
                    "auxiliary-bearing inner race: a free body with x, y and spin"});

  schema.push_back({"shaft", true, false,
                    {nameAttribute(),
                     required("stations", K::NameList,
                              "ordered station names, at least two, no repeats"),
                     required("bending_stiffness", K::Stiffness, "Ks, >= 0"),
                     optional("bending_damping", K::Damping, "0", "Cs, >= 0"),
                     required("torsional_stiffness", K::TorsionalStiffness, "Ks_theta, >= 0"),
                     optional("torsional_damping", K::TorsionalDamping, "0", "Cs_theta, >= 0")},
                    "elastic shaft coupling a chain of stations (bending and torsion)"});

  schema.push_back({"magnetic_bearing", true, false,
                    {nameAttribute(), required("station", K::Reference, "supported station"),
                     required("stiffness", K::Stiffness, "Km, >= 0"),
                     optional("damping", K::Damping, "0", "Cm, >= 0")},
                    "active magnetic bearing: isotropic spring-damper to the housing"});

  {
    ElementSchema fluid_film{"fluid_film_bearing", true, false,
                             {nameAttribute(),
                              required("station", K::Reference, "supported station")},
                             "eight-coefficient linearized fluid-film (journal) bearing"};
    for (const char* direct : {"kxx", "kyy"})
      fluid_film.attributes.push_back(required(direct, K::Stiffness, "direct stiffness, >= 0"));
    for (const char* cross : {"kxy", "kyx"})
      fluid_film.attributes.push_back(
          required(cross, K::Stiffness, "cross-coupled stiffness, any sign"));
    for (const char* direct : {"cxx", "cyy"})
      fluid_film.attributes.push_back(required(direct, K::Damping, "direct damping, >= 0"));
    for (const char* cross : {"cxy", "cyx"})
      fluid_film.attributes.push_back(
          required(cross, K::Damping, "cross-coupled damping, any sign"));
    schema.push_back(fluid_film);
  }

  schema.push_back(
      {"race_support", true, false,
       {nameAttribute(), required("race", K::Reference, "supported race"),
        required("stiffness", K::Stiffness, "Kb, >= 0"),
        optional("damping", K::Damping, "0", "Cb, >= 0"),
        optional("torsional_damping", K::TorsionalDamping, "0",
                 "Cb_theta, viscous drag on race spin, >= 0"),
        optional("drag_coefficient", K::Dimensionless, "0",
                 "mu_brg of the rolling drag torque mu_brg N R on race spin (N: support load), >= 0"),
        derived("drag_radius", K::Length,
                "the ring radius (shaft radius + clearance) of the first ring_contact on this race",
                "R of the drag torque, > 0; needed when drag_coefficient > 0")},
       "support of a race in the housing (rolling elements)"});

  schema.push_back(
      {"ring_contact", true, false,
       {nameAttribute(), required("station", K::Reference, "station whose shaft is inside the ring"),
        derived("race", K::Reference, "absent: the ring is fixed in the housing",
                "race that forms the ring"),
        required("clearance", K::Length, "radial clearance c, > 0"),
        required("stiffness", K::ContactStiffness, "Kc in N/m^n, > 0 (SI number, no suffix)"),
        optional("damping", K::Damping, "0", "Cc, >= 0 (laws linear and hertz)"),
        choice("law", keywords(kNormalForceLaws), "normal force law"),
        derived("exponent", K::Dimensionless, "1 for linear, 1.5 otherwise",
                "n of Kc d^n, >= 1; linear requires 1"),
        optional("hunt_crossley_damping", K::InverseVelocity, "0",
                 "alpha, >= 0 (law hunt-crossley only)"),
        choice("friction", keywords(kFrictionLaws), "tangential friction law"),
        derived("static_friction", K::Dimensionless, "required unless friction is none",
                "mu_s, >= 0"),
        derived("kinetic_friction", K::Dimensionless, "required unless friction is none",
                "mu_d, >= 0 and <= mu_s"),
        optional("stick_stiffness", K::Stiffness, "1e8", "bristle stiffness k_t, > 0 (stick-slip)"),
        optional("stick_damping", K::Damping, "3e4", "bristle damping c_t, > 0 (stick-slip)"),
        optional("slip_transition_time", K::Time, "1e-4",
                 "time constant tau of the static-to-kinetic switch, > 0 (stick-slip)"),
        optional("stribeck_velocity", K::Velocity, "0.01", "v_st, > 0 (stribeck)")},
       "compliant contact of a station's shaft inside a ring"});

  schema.push_back({"failure", false, false,
                    {required("time", K::Time, "failure time, >= 0"),
                     required("elements", K::NameList,
                              "force elements that stop producing force at that time")},
                    "scheduled loss of force elements (the drop)"});

  schema.push_back({"perturbation", false, false,
                    {required("time", K::Time, "time of the displacement, >= 0"),
                     required("body", K::Reference, "station or race moved"),
                     optional("dx", K::Length, "0", "displacement along x"),
                     optional("dy", K::Length, "0", "displacement along y")},
                    "moves a body's centre at a time without changing its velocity"});

  schema.push_back(
      {"simulation", false, true,
       {optional("end_time", K::Time, "0.3", "end of the simulation, > 0"),
        optional("output_interval", K::Time, "1e-4", "reporting interval, > 0 and <= end_time"),
        choice("integrator", keywords(kIntegratorKinds),
               "time integrator"),
        optional("accuracy", K::Dimensionless, "1e-6",
                 "relative accuracy of the adaptive integrators, > 0"),
        optional("step", K::Time, "1e-5", "step of the fixed-step integrators, > 0")},
       "integration settings"});

  return schema;
}

}  // namespace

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
