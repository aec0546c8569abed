#include "rotordrop/model/ModelSchema.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <map>
#include <utility>
#include <sstream>
#include <stdexcept>

#include "rotordrop/model/AggregateFieldCount.h"
#include "DescriptionLists.h"
#include "rotordrop/model/ElementDeclaration.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/RegisteredElements.h"

namespace rotordrop {
namespace {

using namespace declare;


AttributeSchema xmlMarkup(std::string name, std::string doc) {
  AttributeSchema attribute = derived(std::move(name), K::Text, "absent", std::move(doc));
  attribute.xml_markup = true;
  return attribute;
}

// A switch whose default is its second word ("off"): bool bindings take the
// first word for true.
AttributeSchema dissipationChannelsAttribute() {
  AttributeSchema attribute =
      choice("dissipation_channels", {"on", "off"},
             "also output each race support's drag_power, each ring contact's friction_power "
             "and normal_force, each ball bearing's friction_power, and their energies "
             "(docs/results-format.md)");
  attribute.default_value = "off";
  return attribute;
}

AttributeSchema beamMomentsAttribute() {
  AttributeSchema attribute =
      choice("beam_moments", {"on", "off"},
             "also output each beam element's bending moment at both its ends (flexible "
             "<rotor> only; docs/results-format.md)");
  attribute.default_value = "off";
  return attribute;
}

std::vector<ElementSchema> buildSchema() {
  std::vector<ElementSchema> schema;

  schema.push_back(
      {"rotordrop", false, true,
       {required("format", K::FormatVersion, "model format version; must be 1"),
        derived("title", K::Text, "the included base's title, else empty",
                "human-readable title; a case's title replaces its base's"),
        xmlMarkup("xmlns:xsi", "XML Schema instance namespace, for editors and xmllint; ignored"),
        xmlMarkup("xsi:noNamespaceSchemaLocation",
                  "location of rotordrop-model.xsd, for editors and xmllint; ignored")},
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
                    {bound(optional("x", K::Acceleration, "9.81",
                                    "x component; x is vertical, downward, in the paper's rig"),
                           &ModelDescription::gravity_m_s2, 0),
                     bound(optional("y", K::Acceleration, "0", "y component"),
                           &ModelDescription::gravity_m_s2, 1)},
                    "uniform gravity in the x-y plane"});

  // A massless or inertia-less free body makes the mass matrix singular.
  ElementSchema station = storedIn(body(lumpedRotorPart(
      {"station", true, false,
       {nameOf<StationDescription>(),
        bound(ranged(required("mass", K::Mass, "lumped mass"), kPositive), &StationDescription::mass_kg),
        bound(ranged(required("polar_inertia", K::PolarInertia,
                              "polar moment of inertia about the centre of mass"),
                     kPositive),
              &StationDescription::polar_inertia_kg_m2),
        bound(ranged(optional("unbalance", K::Length, "0", "eccentricity e_u of the centre of mass"),
                     kNonNegative, "an unbalance eccentricity"),
              &StationDescription::unbalance_eccentricity_m),
        bound(ranged(required("shaft_radius", K::Length,
                              "radius of the shaft surface that touches rings"),
                     kPositive, "a shaft radius"),
              &StationDescription::shaft_radius_m),
        bound(optional("spin", K::AngularSpeed, "0", "initial spin about +z"),
              &StationDescription::initial_spin_rad_s)},
       "rigid rotor station (lumped shaft mass) with x, y and spin"})),
      &ModelDescription::stations);
  // A flexible rotor's mesh nodes are stations too: the reader derives
  // them, with these members, from the rotor and the elements on it, and
  // the writer writes the rotor instead.
  deriveMember(station, "unbalance_phase_rad", &StationDescription::unbalance_phase_rad);
  deriveMember(station, "rotor", &StationDescription::rotor);
  deriveMember(station, "position_m", &StationDescription::position_m);
  station.storage.written_alone = [](const void* description) {
    const auto& node = *static_cast<const StationDescription*>(description);
    if (!node.rotor.empty()) return false;
    if (node.unbalance_phase_rad != 0)
      throw std::invalid_argument("model writer: lumped station '" + node.name +
                                  "' has an unbalance phase, which the format has only for disks");
    return true;
  };
  schema.push_back(std::move(station));

  ElementSchema race = storedIn(body({"race", true, false,
                    {nameOf<RaceDescription>(),
                     bound(ranged(required("mass", K::Mass, "mass"), kPositive),
                           &RaceDescription::mass_kg),
                     bound(ranged(required("polar_inertia", K::PolarInertia, "polar moment of inertia"),
                                  kPositive),
                           &RaceDescription::polar_inertia_kg_m2),
                     bound(optional("spin", K::AngularSpeed, "0", "initial spin about +z"),
                           &RaceDescription::initial_spin_rad_s)},
                    "auxiliary-bearing inner race: a free body with x, y and spin"}),
                                    &ModelDescription::races);
  // On a flexible rotor, the plane of the contact that uses it.
  deriveMember(race, "position_m", &RaceDescription::position_m);
  schema.push_back(std::move(race));

  schema.push_back(lumpedRotorPart(failing(
      {"shaft", true, false,
       {nameOf<ShaftCouplingDescription>(),
        required("stations", K::NameList, "ordered station names, at least two, no repeats"),
        bound(ranged(required("bending_stiffness", K::Stiffness, "Ks"), kNonNegative),
              &ShaftCouplingDescription::bending_stiffness_N_m),
        bound(ranged(optional("bending_damping", K::Damping, "0", "Cs"), kNonNegative),
              &ShaftCouplingDescription::bending_damping_N_s_m),
        bound(ranged(required("torsional_stiffness", K::TorsionalStiffness, "Ks_theta"), kNonNegative),
              &ShaftCouplingDescription::torsional_stiffness_N_m_rad),
        bound(ranged(optional("torsional_damping", K::TorsionalDamping, "0", "Cs_theta"), kNonNegative),
              &ShaftCouplingDescription::torsional_damping_N_m_s_rad)},
       "elastic shaft coupling a chain of stations (bending and torsion)"})));

  // The flexible rotor. Its mesh nodes become stations (ModelDescription.h).
  schema.push_back(
      {"material", true, false,
       {nameOf<MaterialDescription>(),
        bound(ranged(required("youngs_modulus", K::Modulus, "Young's modulus E"), kPositive,
                     "a Young's modulus"),
              &MaterialDescription::youngs_modulus_Pa),
        ranged(derived("shear_modulus", K::Modulus, "E / (2 (1 + poisson_ratio))",
                       "shear modulus G, > E / 3; give it or poisson_ratio, not both"),
               kPositive, "a shear modulus"),
        ranged(derived("poisson_ratio", K::Dimensionless, "E / (2 G) - 1",
                       "Poisson's ratio nu; give it or shear_modulus, not both"),
               kPoissonRatio, "a Poisson's ratio"),
        bound(ranged(required("density", K::Density, "density rho"), kPositive),
              &MaterialDescription::density_kg_m3),
        bound(ranged(optional("stiffness_damping", K::Time, "0",
                              "stiffness-proportional (Kelvin-Voigt) damping: the beam's damping "
                              "matrix is this times its stiffness matrix"),
                     kNonNegative, "a stiffness-proportional damping"),
              &MaterialDescription::stiffness_damping_s)},
       "isotropic linear-elastic material of shaft sections and disks"});

  schema.push_back(
      {"rotor", true, false,
       {nameOf<RotorDescription>(),
        bound(optional("spin", K::AngularSpeed, "0", "initial spin about +z"),
              &RotorDescription::initial_spin_rad_s),
        bound(ranged(optional("max_element_length", K::Length, "0",
                              "no beam element is longer than this; 0: no limit"),
                     kNonNegative, "a maximum element length"),
              &RotorDescription::max_element_length_m),
        bound(choice("mass", keywords(kMassDiscretisations),
                     "shaft inertia in the direct engine: lumped at the nodes (as in Simbody) or "
                     "consistent element matrices"),
              &RotorDescription::mass, kMassDiscretisations),
        bound(choice("start", {kStartAtEquilibriumKeyword, kStartCentredKeyword},
                     "initial state: static equilibrium under gravity with every bearing working, "
                     "or every node on the housing centre line"),
              &RotorDescription::start_at_equilibrium),
        bound(choice("reduction", keywords(kRotorReductions),
                     "shaft elasticity in the direct engine: every node's coordinates, or modal "
                     "reduction (free-free modes below modes_below plus static correction modes "
                     "at the nodes where elements attach); Simbody always solves the full mesh"),
              &RotorDescription::reduction, kRotorReductions),
        bound(ranged(optional("modes_below", K::AngularSpeed, "0",
                              "modal reduction: keep the free-free modes below this frequency; 0: "
                              "the fastest contact's frequency"),
                     kNonNegative, "a cut-off frequency"),
              &RotorDescription::modes_below_rad_s)},
       "flexible 3-D rotor along +z from z = 0, made of <section>s and <disk>s; at most one, "
       "and not together with <station>s or <shaft>s"});

  schema.push_back(
      {"section", true, false,
       {bound(derived("name", K::Name, "absent", "optional unique name, for messages and <set>"),
              &ShaftSectionDescription::name),
        required("rotor", K::Reference, "rotor the section is part of"),
        bound(ranged(required("length", K::Length, "axial length"), kPositive, "a section length"),
              &ShaftSectionDescription::length_m),
        bound(ranged(required("outer_diameter", K::Length, "outer diameter"), kPositive,
                     "an outer diameter"),
              &ShaftSectionDescription::outer_diameter_m),
        bound(ranged(optional("inner_diameter", K::Length, "0", "bore, < outer_diameter; 0: solid"),
                     kNonNegative, "an inner diameter"),
              &ShaftSectionDescription::inner_diameter_m),
        required("material", K::Reference, "material of the section"),
        ranged(optional("elements", K::Dimensionless, "1",
                        "at least this many beam elements (a whole number)"),
               kElementCount, "a number of elements")},
       "uniform cylindrical length of a rotor's shaft; a rotor's sections follow each other "
       "along +z from z = 0 in the order they appear"});

  // Either form, not both; the reader derives the inertias of the geometry
  // form (docs/model-format.md, Flexible rotors).
  schema.push_back(
      {"disk", true, false,
       {nameOf<DiskDescription>(), required("rotor", K::Reference, "rotor the disk is on"),
        bound(ranged(required("position", K::Length,
                              "axial position of its centre of mass, from the rotor's z = 0 end"),
                     kNonNegative, "an axial position"),
              &DiskDescription::position_m),
        ranged(derived("mass", K::Mass, "rho pi (do^2 - di^2) w / 4 from the geometry", "mass m"),
               kPositive),
        ranged(derived("polar_inertia", K::PolarInertia, "m (do^2 + di^2) / 8 from the geometry",
                       "polar moment of inertia Ip about the axis"),
               kNonNegative),
        ranged(derived("diametral_inertia", K::PolarInertia,
                       "Ip / 2 + m w^2 / 12 from the geometry",
                       "diametral moment of inertia Id about a lateral axis through the centre "
                       "of mass"),
               kNonNegative, "a diametral moment of inertia"),
        ranged(derived("width", K::Length, "absent: mass and inertias given",
                       "axial width w (geometry form)"),
               kPositive, "a disk width"),
        ranged(derived("outer_diameter", K::Length, "required with width",
                       "outer diameter do (geometry form)"),
               kPositive, "an outer diameter"),
        ranged(optional("inner_diameter", K::Length, "0",
                        "bore di, < outer_diameter (geometry form)"),
               kNonNegative, "an inner diameter"),
        derived("material", K::Reference, "required with width",
                "material whose density gives the mass (geometry form)"),
        bound(ranged(optional("unbalance", K::Unbalance, "0", "unbalance m e"), kNonNegative),
              &DiskDescription::unbalance_kg_m),
        bound(optional("unbalance_phase", K::Angle, "0",
                       "angle of the unbalance from the node's body x axis at zero spin angle"),
              &DiskDescription::unbalance_phase_rad)},
       "rigid disk on a rotor: its mass and inertias, or its geometry and material"});

  // The AMB is its closed-loop equivalent spring-damper, so its stiffness is
  // not the negative open-loop stiffness of the magnet.
  schema.push_back(storedIn(failing(attachable({"magnetic_bearing", true, false,
                    {nameOf<MagneticBearingDescription>(),
                     boundReference(required("station", K::Reference, "supported station"),
                                    &MagneticBearingDescription::station, {"station"}, "station"),
                     bound(ranged(required("stiffness", K::Stiffness, "Km"), kNonNegative),
                           &MagneticBearingDescription::stiffness_N_m),
                     bound(ranged(optional("damping", K::Damping, "0", "Cm"), kNonNegative),
                           &MagneticBearingDescription::damping_N_s_m),
                     housingAttribute("the stator", &MagneticBearingDescription::housing)},
                    "active magnetic bearing: isotropic spring-damper to the housing"},
                              "station")), &ModelDescription::magnetic_bearings));

  {
    // Only the direct terms must be >= 0; the cross-coupled terms of a
    // journal bearing can have either sign (Table 1 has Cyx = -210 N*s/m).
    ElementSchema fluid_film{"fluid_film_bearing", true, false,
                             {nameOf<FluidFilmBearingDescription>(),
                              boundReference(required("station", K::Reference, "supported station"),
                                             &FluidFilmBearingDescription::station, {"station"},
                                             "station")},
                             "eight-coefficient linearized fluid-film (journal) bearing"};
    using F = FluidFilmBearingDescription;
    using Pairs = std::initializer_list<std::pair<const char*, double F::*>>;
    for (const auto& [direct, member] : Pairs{{"kxx", &F::kxx_N_m}, {"kyy", &F::kyy_N_m}})
      fluid_film.attributes.push_back(bound(ranged(required(direct, K::Stiffness, "direct stiffness"),
                                                   kNonNegative, "a direct stiffness"),
                                            member));
    for (const auto& [cross, member] : Pairs{{"kxy", &F::kxy_N_m}, {"kyx", &F::kyx_N_m}})
      fluid_film.attributes.push_back(
          bound(required(cross, K::Stiffness, "cross-coupled stiffness"), member));
    for (const auto& [direct, member] : Pairs{{"cxx", &F::cxx_N_s_m}, {"cyy", &F::cyy_N_s_m}})
      fluid_film.attributes.push_back(bound(ranged(required(direct, K::Damping, "direct damping"),
                                                   kNonNegative, "a direct damping coefficient"),
                                            member));
    for (const auto& [cross, member] : Pairs{{"cxy", &F::cxy_N_s_m}, {"cyx", &F::cyx_N_s_m}})
      fluid_film.attributes.push_back(
          bound(required(cross, K::Damping, "cross-coupled damping"), member));
    fluid_film.attributes.push_back(housingAttribute("the bearing shell", &F::housing));
    schema.push_back(storedIn(failing(attachable(fluid_film, "station")),
                              &ModelDescription::fluid_film_bearings));
  }

  schema.push_back(failing(
      {"race_support", true, false,
       {nameOf<RaceSupportDescription>(),
        boundReference(required("race", K::Reference, "supported race"),
                       &RaceSupportDescription::race, {"race"}, "race"),
        bound(ranged(required("stiffness", K::Stiffness, "Kb"), kNonNegative),
              &RaceSupportDescription::stiffness_N_m),
        bound(ranged(optional("damping", K::Damping, "0", "Cb"), kNonNegative),
              &RaceSupportDescription::damping_N_s_m),
        bound(ranged(optional("torsional_damping", K::TorsionalDamping, "0",
                              "Cb_theta, viscous drag on race spin"),
                     kNonNegative),
              &RaceSupportDescription::torsional_damping_N_m_s_rad),
        bound(ranged(optional("drag_coefficient", K::Dimensionless, "0",
                              "mu_brg of the rolling drag torque mu_brg N R on race spin (N: "
                              "support load)"),
                     kRollingDragCoefficient, "a drag coefficient"),
              &RaceSupportDescription::drag_coefficient),
        // A zero moment arm would silently cancel the drag coefficient.
        ranged(derived("drag_radius", K::Length,
                       "the ring radius (shaft radius + clearance) of the first ring_contact on "
                       "this race",
                       "R of the drag torque; needed when drag_coefficient > 0"),
               kPositive, "a drag radius"),
        housingAttribute("the support", &RaceSupportDescription::housing),
        // The housing stop (issue 9): absent, the race may travel any distance.
        ranged(derived("stop_clearance", K::Length, "required with stop_stiffness",
                       "radial travel of the race from the housing centre at which it meets "
                       "the housing stop"),
               kPositive, "a stop clearance"),
        bound(ranged(optional("stop_stiffness", K::Stiffness, "0",
                              "k_s of the housing stop beyond stop_clearance; 0: no stop"),
                     kNonNegative, "a stop stiffness"),
              &RaceSupportDescription::stop_stiffness_N_m),
        bound(ranged(optional("stop_damping", K::Damping, "0",
                              "c_s of the housing stop (while in contact)"),
                     kNonNegative, "a stop damping"),
              &RaceSupportDescription::stop_damping_N_s_m)},
       "support of a race in the housing (rolling elements)"}));

  schema.push_back(storedIn(body(
      {"housing", true, false,
       {nameOf<HousingDescription>(),
        bound(ranged(required("mass", K::Mass, "mass of the casing"), kPositive),
              &HousingDescription::mass_kg),
        bound(ranged(required("diametral_inertia", K::PolarInertia,
                              "moment of inertia about a lateral axis through its centre of mass"),
                     kPositive, "a diametral moment of inertia"),
              &HousingDescription::diametral_inertia_kg_m2),
        bound(ranged(required("position", K::Length,
                              "axial position of its centre of mass, in the rotor's z"),
                     kAnySign, "an axial position"),
              &HousingDescription::position_m)},
       "machine casing as a rigid body (lateral x, y and tilts) on <mount>s; bearings, race "
       "supports and fixed rings that name it act on it instead of the ground"}),
                            &ModelDescription::housings));

  schema.push_back(storedIn(failing(
      {"mount", true, false,
       {nameOf<MountDescription>(),
        boundHousing(required("housing", K::Reference, "housing it carries"),
                     &MountDescription::housing),
        bound(ranged(required("position", K::Length, "axial position, in the rotor's z"), kAnySign,
                     "an axial position"),
              &MountDescription::position_m),
        bound(ranged(required("stiffness", K::Stiffness, "lateral stiffness to the ground"),
                     kPositive),
              &MountDescription::stiffness_N_m),
        bound(ranged(optional("damping", K::Damping, "0", "lateral damping to the ground"),
                     kNonNegative),
              &MountDescription::damping_N_s_m)},
       "isotropic lateral spring-damper between a housing point and the ground"}),
                            &ModelDescription::mounts));

  schema.push_back(failing(attachable(
      {"ring_contact", true, false,
       {nameOf<RingContactDescription>(),
        boundReference(required("station", K::Reference, "station whose shaft is inside the ring"),
                       &RingContactDescription::station, {"station"}, "station"),
        boundReference(derived("race", K::Reference, "absent: the ring is fixed in the housing",
                               "race that forms the ring"),
                       &RingContactDescription::race, {"race"}, "race"),
        boundHousing(derived("housing", K::Reference, "absent: the ground",
                             "<housing> a fixed ring (no race) is part of (flexible rotors)"),
                     &RingContactDescription::housing),
        bound(ranged(required("clearance", K::Length, "radial clearance c"), kPositive,
                     "a radial clearance"),
              &RingContactDescription::radial_clearance_m),
        bound(ranged(required("stiffness", K::ContactStiffness, "Kc in N/m^n (SI number, no suffix)"),
                     kPositive, "a contact stiffness"),
              &RingContactDescription::contact_stiffness),
        bound(ranged(optional("damping", K::Damping, "0", "Cc (laws linear and hertz)"), kNonNegative),
              &RingContactDescription::contact_damping_N_s_m),
        bound(choice("law", keywords(kNormalForceLaws), "normal force law"),
              &RingContactDescription::normal_law, kNormalForceLaws),
        boundByHand(ranged(derived("exponent", K::Dimensionless, "1 for linear, 1.5 otherwise",
                                   "n of Kc d^n; linear requires 1"),
                           kContactExponent, "a contact exponent"),
                    &RingContactDescription::hertz_exponent),
        bound(ranged(optional("hunt_crossley_damping", K::InverseVelocity, "0",
                              "alpha (law hunt-crossley only)"),
                     kNonNegative, "a Hunt-Crossley damping"),
              &RingContactDescription::hunt_crossley_damping_s_m),
        bound(choice("friction", keywords(kFrictionLaws), "tangential friction law"),
              &RingContactDescription::friction_law, kFrictionLaws),
        boundByHand(ranged(derived("static_friction", K::Dimensionless,
                                   "required unless friction is none", "mu_s"),
                           kFrictionCoefficient, "a friction coefficient"),
                    &RingContactDescription::static_friction),
        boundByHand(ranged(derived("kinetic_friction", K::Dimensionless,
                                   "required unless friction is none", "mu_d, <= mu_s"),
                           kFrictionCoefficient, "a friction coefficient"),
                    &RingContactDescription::kinetic_friction),
        // The bristle law divides by k_t and c_t, the sliding state by tau,
        // the Stribeck law by v_st.
        bound(ranged(optional("stick_stiffness", K::Stiffness, "1e8",
                              "bristle stiffness k_t (stick-slip)"),
                     kPositive),
              &RingContactDescription::stick_stiffness_N_m),
        bound(ranged(optional("stick_damping", K::Damping, "3e4", "bristle damping c_t (stick-slip)"),
                     kPositive),
              &RingContactDescription::stick_damping_N_s_m),
        bound(ranged(optional("slip_transition_time", K::Time, "1e-4",
                              "time constant tau of the static-to-kinetic switch (stick-slip)"),
                     kPositive),
              &RingContactDescription::slip_transition_time_s),
        bound(ranged(optional("stribeck_velocity", K::Velocity, "0.01", "v_st (stribeck)"), kPositive),
              &RingContactDescription::stribeck_velocity_m_s)},
       "compliant contact of a station's shaft inside a ring"},
      "station")));

  // Either a time or a trigger, never both; the reader checks which of the
  // trigger's attributes go with which trigger.
  schema.push_back({"failure", false, false,
                    {ranged(derived("time", K::Time, "required without a trigger",
                                    "failure time"),
                            kNonNegative, "a failure time"),
                     required("elements", K::NameList,
                              "force elements that stop producing force at that time"),
                     bound(choice("mode", keywords(kFailureModes),
                                  "power_loss: the elements stop producing force (a controlled "
                                  "AMB's coil currents decay); sensor, amplifier, sensor_stuck: "
                                  "faults of controlled AMBs only"),
                           &FailureEvent::mode, kFailureModes),
                     bound(choice("axis", keywords(kFailureAxes),
                                  "the lateral axes of the controlled AMBs it acts on (other "
                                  "elements: both)"),
                           &FailureEvent::axis, kFailureAxes),
                     derived("sensor_gain", K::Dimensionless, "0 with mode sensor",
                             "mode sensor: the sensor reads sensor_gain x + sensor_offset (0: "
                             "dead, -1: reversed)"),
                     derived("sensor_offset", K::Length, "0 with mode sensor",
                             "mode sensor: the offset of the faulty reading (a drift)"),
                     ranged(derived("current_limit", K::Current, "required with mode amplifier",
                                    "mode amplifier: the saturation of |ic| from then on (0: no "
                                    "control current)"),
                            kNonNegative, "a current limit"),
                     bound(choice("trigger", keywords(kFailureTriggers),
                                  "time: at time; displacement: when the station's radial "
                                  "displacement first reaches above; channel: when the channel's "
                                  "absolute value first reaches above (docs/theory.md, Triggered failures)"),
                           &FailureEvent::trigger, kFailureTriggers),
                     derived("station", K::Reference, "required with trigger=\"displacement\" (or rotor and position)",
                             "station whose centre's radial displacement is watched"),
                     derived("rotor", K::Reference, "absent: station instead",
                             "flexible rotor watched, at position"),
                     ranged(derived("position", K::Length, "required with rotor",
                                    "axial position on the rotor watched, from its z = 0 end"),
                            kNonNegative, "an axial position"),
                     derived("housing", K::Reference, "absent: the ground",
                             "<housing> the displacement is measured from (flexible rotors)"),
                     derived("channel", K::Text, "required with trigger=\"channel\"",
                             "output channel watched, element.quantity (docs/results-format.md)"),
                     ranged(derived("above", K::Dimensionless, "required with a trigger",
                                    "level the displacement [m] or the channel's absolute value [its unit] reaches"),
                            kPositive, "a trigger level"),
                     bound(ranged(optional("delay", K::Time, "0",
                                           "time from the condition to the failure (detection, "
                                           "switching); with a trigger"),
                                  kNonNegative, "a delay"),
                           &FailureEvent::delay_s)},
                    "loss of force elements (the drop) at a time or when a condition is met, "
                    "or a fault of controlled AMBs"});

  schema.push_back(storedIn(attachable({"perturbation", false, false,
                    {bound(ranged(required("time", K::Time, "time of the displacement"),
                                  kNonNegative, "a perturbation time"),
                           &StatePerturbation::time_s),
                     boundReference(required("body", K::Reference, "station or race moved"),
                                    &StatePerturbation::body, {"station", "race"}, "station or race"),
                     bound(optional("dx", K::Length, "0", "displacement along x"),
                           &StatePerturbation::dx_m),
                     bound(optional("dy", K::Length, "0", "displacement along y"),
                           &StatePerturbation::dy_m)},
                    "moves a body's centre at a time without changing its velocity"},
                              "body"), &ModelDescription::perturbations));

  schema.push_back(
      {"simulation", false, true,
       {bound(ranged(optional("end_time", K::Time, "0.3", "end of the simulation"), kPositive,
                     "an end time"),
              &SimulationSettings::end_time_s),
        bound(ranged(optional("output_interval", K::Time, "1e-4",
                              "reporting interval, <= end_time; (end_time / output_interval + 1) "
                              "samples must fit the output limits"),
                     kPositive, "an output interval"),
              &SimulationSettings::output_interval_s),
        bound(choice("integrator", keywords(kIntegratorKinds), "time integrator"),
              &SimulationSettings::integrator, kIntegratorKinds),
        bound(ranged(optional("accuracy", K::Dimensionless, "1e-6",
                              "relative accuracy of the adaptive integrators"),
                     kRelativeAccuracy, "an accuracy"),
              &SimulationSettings::accuracy),
        bound(ranged(optional("step", K::Time, "1e-5",
                              "step of the fixed-step integrators (rk3, rk-merson-fixed, rk4); "
                              "output samples are interpolated within the steps"),
                     kPositive, "a step"),
              &SimulationSettings::fixed_step_s),
        bound(dissipationChannelsAttribute(), &SimulationSettings::dissipation_channels),
        bound(beamMomentsAttribute(), &SimulationSettings::beam_moments)},
       "integration settings"});

  // The AMB as the controlled actuator it is (issue 9): force law, PID
  // controller and amplifier, so that a power loss decays with the coils'
  // L/R instead of removing the force at once. Two forms of the magnet: the
  // linearised (ki, ks, i0; g0 = i0 ki / ks) or the magnet pair's (k_m, i0,
  // g0; ki and ks derived); the reader checks that exactly one is given.
  {
    using A = ControlledMagneticBearingDescription;
    ElementSchema amb{
        "controlled_magnetic_bearing", true, false,
        {nameOf<A>(),
         boundReference(required("station", K::Reference, "actuator station (the magnets act here)"),
                        &A::station, {"station"}, "station"),
         ranged(derived("sensor_position", K::Length, "absent: the actuator's position",
                        "axial position of the position sensor on the flexible rotor "
                        "(non-collocation); lumped rotors sense at the actuator's station"),
                kNonNegative, "an axial position"),
         housingAttribute("the stator (magnets and sensor)", &A::housing),
         bound(choice("law", keywords(kAmbForceLaws),
                      "force law: linearised ki ic + ks x, or nonlinear (opposed magnet pair)"),
               &A::law, kAmbForceLaws),
         ranged(derived("current_stiffness", K::ForcePerCurrent,
                        "required with law linearised; 4 k_m i0 / g0^2 otherwise",
                        "ki, force per control current"),
                kPositive, "a current stiffness"),
         ranged(derived("position_stiffness", K::Stiffness,
                        "required with law linearised; 4 k_m i0^2 / g0^3 otherwise",
                        "ks, the (destabilising) negative position stiffness, given positive"),
                kPositive, "a position stiffness"),
         ranged(derived("magnet_constant", K::MagnetConstant, "required with law nonlinear",
                        "k_m of one magnet's force k_m i^2 / g^2"),
                kPositive, "a magnet constant"),
         ranged(derived("air_gap", K::Length,
                        "required with law nonlinear; i0 ki / ks otherwise",
                        "nominal air gap g0 of each magnet"),
                kPositive, "an air gap"),
         bound(ranged(required("bias_current", K::Current, "bias current i0 of each coil"),
                      kPositive, "a bias current"),
               &A::bias_current_A),
         bound(choice("controller", keywords(kAmbControllers),
                      "pid: the gains below; transfer_function: C(s) = numerator / "
                      "denominator (docs/theory.md, Transfer-function controller)"),
               &A::controller, kAmbControllers),
         ranged(derived("proportional_gain", K::CurrentPerLength, "required with controller pid",
                        "kp, control current per sensed displacement"),
                kNonNegative, "a proportional gain"),
         bound(ranged(optional("integral_gain", K::CurrentPerLengthTime, "0",
                               "ki_ctrl, control current per integrated displacement"),
                      kNonNegative, "an integral gain"),
               &A::integral_gain_A_m_s),
         bound(ranged(optional("derivative_gain", K::CurrentTimePerLength, "0",
                               "kd, control current per sensed velocity"),
                      kNonNegative, "a derivative gain"),
               &A::derivative_gain_A_s_m),
         derived("numerator", K::NumberList, "required with controller transfer_function",
                 "b_m ... b_0 of C(s), highest power of s first, SI (A/m times s^k), m <= n"),
         derived("denominator", K::NumberList, "required with controller transfer_function",
                 "a_n ... a_0 of C(s), highest power of s first, a_n != 0, n <= 8"),
         ranged(derived("current_limit", K::Current, "absent: the bias current",
                        "i_max, amplifier saturation of |ic| (at most the bias current with "
                        "law nonlinear)"),
                kPositive, "a current limit"),
         bound(ranged(optional("amplifier_time_constant", K::Time, "1e-4",
                               "time constant of the coil currents following the command"),
                      kPositive, "a time constant"),
               &A::amplifier_time_constant_s),
         bound(ranged(required("coil_time_constant", K::Time,
                               "L/R of each coil: the current decay after power loss"),
                      kPositive, "a time constant"),
               &A::coil_time_constant_s),
         bound(ranged(optional("slew_rate_limit", K::CurrentRate, "0",
                               "the amplifier's largest |di/dt| of a powered coil (voltage "
                               "limit); 0: none"),
                      kNonNegative, "a slew rate"),
               &A::slew_rate_limit_A_s)},
        "active magnetic bearing as a controlled actuator: magnets, sensor, PID or "
        "transfer-function controller and amplifier; a failure is a power loss (coil currents decay with L/R), or a fault of "
        "one axis, of a sensor or of the amplifier"};
    schema.push_back(failing(attachable(amb, "station")));
  }
  // Torques on a rotor station's spin: the whole element fails at once, so a
  // coast-down's windage is a second drive that no failure names.
  schema.push_back(failing(attachable(
      {"drive", true, false,
       {nameOf<DriveDescription>(),
        boundReference(required("station", K::Reference, "station whose spin it drives or brakes"),
                       &DriveDescription::station, {"station"}, "station"),
        bound(optional("torque", K::Torque, "0",
                       "drive torque T_d about +z (at t = 0 when ramped)"),
              &DriveDescription::torque_N_m),
        ranged(derived("end_torque", K::Torque, "torque",
                       "T_d at the end of the ramp, held after it; if it differs from torque, "
                       "it needs ramp_time > 0"),
               kAnySign, "a torque"),
        bound(ranged(optional("ramp_time", K::Time, "0",
                              "duration of the linear ramp of T_d from torque to end_torque; 0: "
                              "T_d constant"),
                     kNonNegative, "a ramp time"),
              &DriveDescription::ramp_time_s),
        bound(ranged(optional("load_torque", K::Torque, "0",
                              "constant load torque T_load opposing the spin"),
                     kNonNegative, "a load torque"),
              &DriveDescription::load_torque_N_m),
        bound(ranged(optional("viscous", K::TorsionalDamping, "0",
                              "c_v of the viscous torque -c_v w"),
                     kNonNegative),
              &DriveDescription::viscous_N_m_s_rad),
        bound(ranged(optional("windage", K::WindageCoefficient, "0",
                              "c_w of the windage torque -c_w |w| w"),
                     kNonNegative),
              &DriveDescription::windage_N_m_s2_rad2)},
       "torque on a rotor station's spin: drive (constant or ramp), load, viscous and windage "
       "drag"},
      "station")));
  {
    // Ranges: a conformity f = r / D of 0.5 would be a groove that fits the
    // ball (an infinite contact ellipse); deep-groove bearings have 0.51..0.54.
    const ValueRange conformity{B::Exclusive, 0.5, B::None, 0};
    const ValueRange ball_count{B::Inclusive, 3, B::Inclusive, 200};
    using D = BallBearingDescription;
    schema.push_back(failing(
        {"ball_bearing", true, false,
         {nameOf<D>(),
          boundReference(required("race", K::Reference, "the race it carries (its inner race)"),
                         &D::race, {"race"}, "race"),
          boundByHand(ranged(required("balls", K::Dimensionless, "ball count Z (a whole number)"),
                             ball_count, "a ball count"),
                      &D::ball_count),
          bound(ranged(required("ball_diameter", K::Length, "ball diameter D"), kPositive,
                       "a ball diameter"),
                &D::ball_diameter_m),
          bound(ranged(required("pitch_diameter", K::Length, "pitch diameter d_m, > ball_diameter"),
                       kPositive, "a pitch diameter"),
                &D::pitch_diameter_m),
          bound(ranged(optional("clearance", K::Length, "0",
                                "radial internal clearance P_d (diametral, as catalogues give "
                                "it); the race moves P_d / 2 before a ball is loaded"),
                       kNonNegative, "a radial internal clearance"),
                &D::radial_clearance_m),
          bound(ranged(optional("inner_conformity", K::Dimensionless, "0.52",
                                "f_i = inner groove radius / D"),
                       conformity, "a groove conformity"),
                &D::inner_conformity),
          bound(ranged(optional("outer_conformity", K::Dimensionless, "0.52",
                                "f_o = outer groove radius / D"),
                       conformity, "a groove conformity"),
                &D::outer_conformity),
          bound(ranged(optional("ball_youngs_modulus", K::Modulus, "208 GPa",
                                "E of the balls (bearing steel)"),
                       kPositive, "a Young's modulus"),
                &D::ball_youngs_modulus_Pa),
          bound(ranged(optional("ball_poisson_ratio", K::Dimensionless, "0.3", "nu of the balls"),
                       kPoissonRatio, "a Poisson's ratio"),
                &D::ball_poisson_ratio),
          bound(ranged(optional("race_youngs_modulus", K::Modulus, "208 GPa",
                                "E of both races (bearing steel)"),
                       kPositive, "a Young's modulus"),
                &D::race_youngs_modulus_Pa),
          bound(ranged(optional("race_poisson_ratio", K::Dimensionless, "0.3", "nu of the races"),
                       kPoissonRatio, "a Poisson's ratio"),
                &D::race_poisson_ratio),
          bound(ranged(optional("ball_damping", K::Damping, "0",
                                "c_ball: viscous damping of each loaded ball's contact"),
                       kNonNegative, "a ball damping"),
                &D::ball_damping_N_s_m),
          bound(ranged(optional("friction_coefficient", K::Dimensionless, "0",
                                "mu of the load-dependent friction torque mu |F| d_bore / 2"),
                       kRollingDragCoefficient, "a friction coefficient"),
                &D::friction_coefficient),
          ranged(derived("bore_diameter", K::Length,
                         "twice the ring radius of the first ring_contact on this race",
                         "d_bore of the friction torque; needed when friction_coefficient > 0"),
                 kPositive, "a bore diameter"),
          bound(ranged(optional("viscous_friction", K::TorsionalDamping, "0",
                                "c_v of the viscous friction torque -c_v w on race spin"),
                       kNonNegative),
                &D::viscous_friction_N_m_s_rad),
          housingAttribute("the outer race", &D::housing),
          boundReference(
              derived("outer_race", K::Reference, "absent: the outer race is fixed in the housing",
                      "<race> that is the outer race, carried by its own race_support (tolerance "
                      "ring or damper, housing stop); the balls then act between the two races"),
              &D::outer_race, {"race"}, "race")},
         "deep-groove ball bearing carrying a race (its inner race) in the housing: Hertzian "
         "ball contacts, the alternative to a race_support"}));
  }

  // The kinds declared beside their elements (RegisteredElements.h), last.
  for (ElementSchema& element : registeredElementSchemas()) {
    if (!element.storage.registered)
      throw std::logic_error("rotordrop schema: registered <" + element.name +
                             "> is not kept in registered_elements (registeredIn)");
    for (const ElementSchema& earlier : schema)
      if (earlier.name == element.name)
        throw std::logic_error("rotordrop schema: registered <" + element.name +
                               "> repeats a kind of the format");
    schema.push_back(std::move(element));
  }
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
                         std::size_t contact_count, std::size_t channel_count) {
  constexpr double kDouble = sizeof(double);
  constexpr double kVectorHeader = sizeof(std::vector<double>);
  // glibc malloc: a 16-byte header per block (and 16-byte granularity).
  constexpr double kHeapBlockOverhead = 16;
  const double bodies = static_cast<double>(station_count) + static_cast<double>(race_count);
  const double payload = kDouble * (1 + 3 * bodies + 4 * static_cast<double>(contact_count) +
                                    static_cast<double>(channel_count));
  const int blocks =
      (station_count > 0) + (race_count > 0) + (contact_count > 0) + (channel_count > 0);
  return payload + 4 * kVectorHeader + blocks * kHeapBlockOverhead;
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

const std::vector<BoundAttribute>& boundAttributes(std::type_index owner) {
  static const auto* const by_owner = [] {
    auto* table = new std::map<std::type_index, std::vector<BoundAttribute>>();
    for (const ElementSchema& element : modelSchema())
      for (const AttributeSchema& attribute : element.attributes)
        if (attribute.binding.bound()) (*table)[attribute.binding.owner].push_back({&element, &attribute});
    return table;
  }();
  static const std::vector<BoundAttribute> none;
  const auto found = by_owner->find(owner);
  return found == by_owner->end() ? none : found->second;
}

// ---------------------------------------------------------------------------
// The XSD.

namespace {

std::string formatNumber(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  // Shortest of the round-tripping forms, so 0.1 is "0.1" and not
  // "0.10000000000000001".
  for (int precision = 1; precision <= 17; ++precision) {
    std::ostringstream shorter;
    shorter.precision(precision);
    shorter << value;
    if (std::stod(shorter.str()) == value) return shorter.str();
  }
  return text.str();
}

std::string xmlEscape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

// XSD regular expressions are implicitly anchored and have no '$' or '^'
// anchors; these are their metacharacters.
std::string regexEscape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (std::string("\\|.?*+(){}-[]^").find(c) != std::string::npos) escaped += '\\';
    escaped += c;
  }
  return escaped;
}

// What std::from_chars accepts (after the reader skips one leading '+'),
// without inf and nan, which the reader rejects. [0-9] and not \d: \d would
// also match non-ASCII digits.
const char* const kExponent = "([eE][+\\-]?[0-9]+)?";
const char* const kAnyMantissa = "([0-9]+(\\.[0-9]*)?|\\.[0-9]+)";
// A mantissa with a nonzero digit: the written form of a number > 0.
const char* const kNonzeroMantissa = "([0-9]*[1-9][0-9]*(\\.[0-9]*)?|[0-9]*\\.[0-9]*[1-9][0-9]*)";
const char* const kName = "[A-Za-z_][A-Za-z0-9_\\-]*";

std::string kindTypeName(QuantityKind kind) {
  std::string phrase = quantityDimension(kind).phrase;
  for (const char* article : {"a ", "an "})
    if (phrase.rfind(article, 0) == 0) phrase = phrase.substr(std::string(article).size());
  std::string name;
  for (const char c : phrase) {
    if (std::isalnum(static_cast<unsigned char>(c))) name += c;
    else if (!name.empty() && name.back() != '_') name += '_';
  }
  return name;
}

/// The sign part of a number's pattern for the lower bound of a range: the
/// XSD can check "not negative" and "not zero" on the written form of a
/// number with a unit, though not other bounds (those need the unit factor).
std::string signedMantissa(const ValueRange& range) {
  const bool lower_zero = range.lower_kind != ValueRange::Bound::None && range.lower == 0;
  if (lower_zero && range.lower_kind == ValueRange::Bound::Exclusive)
    return std::string("\\+?") + kNonzeroMantissa;
  if (lower_zero) return std::string("\\+?") + kAnyMantissa;
  return std::string("[+\\-]?") + kAnyMantissa;
}

std::string rangeSuffix(const ValueRange& range) {
  const bool lower_zero = range.lower_kind != ValueRange::Bound::None && range.lower == 0;
  if (!lower_zero) return "";
  return range.lower_kind == ValueRange::Bound::Exclusive ? "_positive" : "_nonnegative";
}

std::string annotation(const std::string& text, const std::string& indent) {
  return indent + "<xs:annotation><xs:documentation>" + xmlEscape(text) +
         "</xs:documentation></xs:annotation>\n";
}

std::string attributeDocumentation(const AttributeSchema& attribute) {
  std::string text = attribute.doc;
  if (isNumericKind(attribute.kind)) {
    const auto& dimension = quantityDimension(attribute.kind);
    if (!dimension.si_unit.empty()) text += " [" + dimension.si_unit + "]";
    if (!attribute.range.unbounded()) text += "; valid: " + attribute.range.text();
  }
  if (attribute.required) text += "; required";
  else if (!attribute.default_value.empty()) text += "; default " + attribute.default_value;
  else if (!attribute.default_note.empty()) text += "; default: " + attribute.default_note;
  return text;
}

class XsdWriter {
 public:
  std::string write() {
    std::string elements;
    std::vector<std::string> named;
    const ElementSchema& root = *findElementSchema("rotordrop");
    for (const auto& element : modelSchema()) {
      if (&element == &root) continue;
      if (element.named) named.push_back(element.name);
      elements += "        <xs:element name=\"" + element.name + "\">\n";
      elements += annotation(element.doc, "          ");
      elements += "          <xs:complexType>\n";
      for (const auto& attribute : element.attributes) elements += attributeDeclaration(attribute, "            ");
      elements += "          </xs:complexType>\n";
      elements += "        </xs:element>\n";
    }

    std::string root_attributes;
    for (const auto& attribute : root.attributes)
      if (!attribute.xml_markup) root_attributes += attributeDeclaration(attribute, "      ");

    std::string names_selector;
    for (const auto& name : named) names_selector += (names_selector.empty() ? "" : "|") + name;

    std::string xsd;
    xsd += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xsd +=
        "<!-- The XML Schema of the rotordrop model format, version " +
        std::to_string(kModelFormatVersion) +
        ".\n"
        "     Generated by rotordrop::modelXsd() from the schema table\n"
        "     (plugin/src/model/ModelSchema.cpp) and the unit table\n"
        "     (plugin/src/model/Quantity.cpp); do not edit: tests/model/XsdTest.cpp\n"
        "     checks that this file is the generator's output and writes the new\n"
        "     text to the build folder when it is not.\n"
        "     It checks the structure, names, choices, the written form of numbers\n"
        "     and units, signs, and the ranges of numbers without a unit. The\n"
        "     reader checks the rest: ranges in SI after unit conversion,\n"
        "     references, includes and sets, at most one gravity and simulation,\n"
        "     names unique across included files, and the cross-checks listed in\n"
        "     docs/model-format.md. -->\n";
    xsd += "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">\n\n";
    xsd += "  <xs:element name=\"rotordrop\">\n";
    xsd += annotation(root.doc, "    ");
    xsd += "    <xs:complexType>\n";
    xsd += "      <xs:choice minOccurs=\"0\" maxOccurs=\"unbounded\">\n";
    xsd += elements;
    xsd += "      </xs:choice>\n";
    xsd += root_attributes;
    xsd += "    </xs:complexType>\n";
    // Within one file; across included files the reader checks it.
    xsd += "    <xs:unique name=\"uniqueElementNames\">\n";
    xsd += "      <xs:selector xpath=\"" + names_selector + "\"/>\n";
    xsd += "      <xs:field xpath=\"@name\"/>\n";
    xsd += "    </xs:unique>\n";
    xsd += "  </xs:element>\n\n";
    for (const auto& [name, definition] : types_) xsd += definition + "\n";
    xsd += "</xs:schema>\n";
    return xsd;
  }

 private:
  std::string attributeDeclaration(const AttributeSchema& attribute, const std::string& indent) {
    std::string declaration = indent + "<xs:attribute name=\"" + attribute.name + "\"";
    const std::string named_type = namedType(attribute);
    if (!named_type.empty()) declaration += " type=\"" + named_type + "\"";
    if (attribute.required) declaration += " use=\"required\"";
    declaration += ">\n" + annotation(attributeDocumentation(attribute), indent + "  ");
    if (named_type.empty()) declaration += anonymousType(attribute, indent + "  ");
    return declaration + indent + "</xs:attribute>\n";
  }

  /// Unit-less numbers are xs:double with the range as facets; choices are
  /// enumerations. Both are specific to one attribute.
  std::string anonymousType(const AttributeSchema& attribute, const std::string& indent) {
    std::string type = indent + "<xs:simpleType>\n";
    if (attribute.kind == QuantityKind::Choice) {
      // xs:token collapses surrounding whitespace, as the reader trims it.
      type += indent + "  <xs:restriction base=\"xs:token\">\n";
      for (const auto& word : attribute.choices)
        type += indent + "    <xs:enumeration value=\"" + xmlEscape(word) + "\"/>\n";
    } else {
      type += indent + "  <xs:restriction base=\"xs:double\">\n";
      // xs:double also takes INF and NaN, which the reader rejects.
      type += indent + "    <xs:pattern value=\"[+\\-]?" + kAnyMantissa + kExponent + "\"/>\n";
      const ValueRange& range = attribute.range;
      using B = ValueRange::Bound;
      if (range.lower_kind != B::None)
        type += indent + "    <xs:min" + (range.lower_kind == B::Inclusive ? "Inclusive" : "Exclusive") +
                " value=\"" + formatNumber(range.lower) + "\"/>\n";
      if (range.upper_kind != B::None)
        type += indent + "    <xs:max" + (range.upper_kind == B::Inclusive ? "Inclusive" : "Exclusive") +
                " value=\"" + formatNumber(range.upper) + "\"/>\n";
    }
    type += indent + "  </xs:restriction>\n";
    return type + indent + "</xs:simpleType>\n";
  }

  /// The name of a shared simple type for the attribute, defining it on
  /// first use; empty when the attribute gets an anonymous type.
  std::string namedType(const AttributeSchema& attribute) {
    switch (attribute.kind) {
      case QuantityKind::Text: return "xs:string";
      case QuantityKind::Choice: return "";
      case QuantityKind::Name:
        // The reader does not trim names.
        return define("name", "an element name: letters, digits, '_' and '-', starting with a letter or '_'",
                      kName);
      case QuantityKind::Reference:
        return define("reference", "the name of another element",
                      std::string("\\s*") + kName + "\\s*");
      case QuantityKind::NameList:
        return define("name_list", "whitespace-separated element names",
                      std::string("\\s*") + kName + "(\\s+" + kName + ")*\\s*");
      case QuantityKind::NumberList:
        return define("number_list", "whitespace-separated plain numbers (SI, no unit suffix)",
                      "\\s*" + std::string("[+\\-]?") + kAnyMantissa + kExponent + "(\\s+[+\\-]?" +
                          kAnyMantissa + kExponent + ")*\\s*");
      case QuantityKind::FormatVersion:
        return define("format_version", "the model format version",
                      "\\s*" + std::to_string(kModelFormatVersion) + "\\s*");
      default: break;
    }
    const QuantityDimension& dimension = quantityDimension(attribute.kind);
    if (dimension.units.empty()) return "";
    std::string units;
    for (const auto& unit : dimension.units)
      units += (units.empty() ? "" : "|") + regexEscape(unit.suffix);
    const std::string suffix = rangeSuffix(attribute.range);
    std::string doc = dimension.phrase + " in " + dimension.si_unit + " or with a unit suffix";
    if (suffix == "_positive") doc += ", > 0";
    if (suffix == "_nonnegative") doc += ", >= 0";
    return define(kindTypeName(attribute.kind) + suffix, doc,
                  "\\s*" + signedMantissa(attribute.range) + kExponent + "(\\s*(" + units +
                      "))?\\s*");
  }

  std::string define(const std::string& name, const std::string& doc, const std::string& pattern) {
    if (!types_.count(name))
      types_[name] = "  <xs:simpleType name=\"" + name + "\">\n" + annotation(doc, "    ") +
                     "    <xs:restriction base=\"xs:string\">\n"
                     "      <xs:pattern value=\"" + xmlEscape(pattern) + "\"/>\n"
                     "    </xs:restriction>\n"
                     "  </xs:simpleType>\n";
    return name;
  }

  std::map<std::string, std::string> types_;  // by name, so the file has a fixed order
};

}  // namespace

std::string modelXsd() { return XsdWriter().write(); }

}  // namespace rotordrop
