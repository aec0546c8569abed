// The checks between a description's attributes (DescriptionChecks.h), each
// both ways on descriptions built in code: a consistent description passes,
// an inconsistent one is refused naming the attribute; and through the
// reader, whose messages they word. Expected values come from the rules
// themselves (docs/model-format.md, "What the reader refuses") and from
// closed forms (Z D < pi d_m, G > E / 3), not from the checks' output.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/TestModels.h"
#include "rotordrop/model/DescriptionChecks.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The attribute the check refuses, or "" when it passes.
template <class Description>
std::string refused(std::optional<DescriptionProblem> (*check)(const Description&, const QuotedValues&),
                    const Description& description, const std::string& element) {
  const auto problem = check(description, SiValues(element));
  return problem ? problem->attribute : "";
}

std::string messageOf(const std::optional<DescriptionProblem>& problem) {
  return problem ? problem->attribute + " " + problem->message : "";
}

// --- ring contact ------------------------------------------------------------

TEST(DescriptionChecks, RingContactKineticFrictionAtMostStatic) {
  RingContactDescription contact = test::contact("c", "A", "R", 2e-4);  // mu_s 0.5, mu_d 0.2
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "");
  contact.kinetic_friction = 0.5;  // equal is allowed
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "");
  contact.kinetic_friction = 0.6;
  EXPECT_EQ(messageOf(checkRingContact(contact, SiValues("ring_contact"))),
            "kinetic_friction is 0.6, greater than static_friction 0.5; expected kinetic friction "
            "<= static friction");
  contact.friction_law = FrictionLaw::Stribeck;
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "kinetic_friction");
  // Without friction the coefficients are unused, not wrong.
  contact.friction_law = FrictionLaw::None;
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "");
}

TEST(DescriptionChecks, RingContactCoefficientsTheLawIgnores) {
  RingContactDescription contact = test::contact("c", "A", "R", 2e-4);
  contact.hertz_exponent = 1.5;  // law linear
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "exponent");
  contact.normal_law = NormalForceLaw::HertzViscous;
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "");
  contact.hunt_crossley_damping_s_m = 0.4;
  EXPECT_EQ(messageOf(checkRingContact(contact, SiValues("ring_contact"))),
            "hunt_crossley_damping is 0.4 s/m but law is hertz; expected it only with "
            "law=\"hunt-crossley\"");
  contact.normal_law = NormalForceLaw::HertzHuntCrossley;  // damping 200 N*s/m still set
  EXPECT_EQ(messageOf(checkRingContact(contact, SiValues("ring_contact"))),
            "damping is 200 N*s/m but law hunt-crossley does not use it; expected damping 0 with "
            "hunt_crossley_damping for that law");
  contact.contact_damping_N_s_m = 0;
  EXPECT_EQ(refused(&checkRingContact, contact, "ring_contact"), "");
}

// --- ball bearing ------------------------------------------------------------

BallBearingDescription bearing6216() {
  BallBearingDescription bearing;
  bearing.name = "bb";
  bearing.race = "R";
  bearing.ball_count = 14;
  bearing.ball_diameter_m = 14.288e-3;
  bearing.pitch_diameter_m = 0.1025;
  bearing.friction_coefficient = 0.0015;
  bearing.bore_diameter_m = 0.08;
  return bearing;
}

TEST(DescriptionChecks, BallBearingGeometry) {
  BallBearingDescription bearing = bearing6216();
  EXPECT_EQ(refused(&checkBallBearing, bearing, "ball_bearing"), "");
  // pi d_m / D = 22.54: 22 balls fit on the pitch circle, 23 do not.
  bearing.ball_count = 22;
  EXPECT_EQ(refused(&checkBallBearing, bearing, "ball_bearing"), "");
  bearing.ball_count = 23;
  EXPECT_EQ(messageOf(checkBallBearing(bearing, SiValues("ball_bearing"))),
            "balls is 23, but that many balls of diameter 0.014288 m do not fit on the pitch "
            "circle; expected Z D < pi d_m");
  bearing = bearing6216();
  bearing.pitch_diameter_m = bearing.ball_diameter_m;
  EXPECT_EQ(refused(&checkBallBearing, bearing, "ball_bearing"), "pitch_diameter");
}

TEST(DescriptionChecks, BallBearingFrictionNeedsABore) {
  BallBearingDescription bearing = bearing6216();
  bearing.bore_diameter_m = 0;
  EXPECT_EQ(messageOf(checkBallBearing(bearing, SiValues("ball_bearing"))),
            "friction_coefficient is 0.0015 but there is no bore_diameter; expected a bore_diameter");
  bearing.friction_coefficient = 0;  // 0: no load-dependent friction, no bore needed
  EXPECT_EQ(refused(&checkBallBearing, bearing, "ball_bearing"), "");
  bearing.bore_diameter_m = -0.08;
  EXPECT_EQ(messageOf(checkBallBearing(bearing, SiValues("ball_bearing"))),
            "bore_diameter is -0.08 m; expected > 0 (a bore diameter), or 0 when unused");
  bearing.bore_diameter_m = kNaN;
  EXPECT_EQ(refused(&checkBallBearing, bearing, "ball_bearing"), "bore_diameter");
}

// --- race support --------------------------------------------------------------

RaceSupportDescription dragSupport() {
  RaceSupportDescription support = test::support("aux", "R", 1e7, 200);
  support.drag_coefficient = 0.0015;
  support.drag_radius_m = 0.06375;
  return support;
}

TEST(DescriptionChecks, RaceSupportDragNeedsARadius) {
  RaceSupportDescription support = dragSupport();
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "");
  support.drag_radius_m = 0;
  EXPECT_EQ(messageOf(checkRaceSupport(support, SiValues("race_support"))),
            "drag_coefficient is 0.0015 but there is no drag_radius; expected a drag_radius");
  support.drag_coefficient = 0;
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "");
  support.drag_radius_m = -0.01;
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "drag_radius");
  support.drag_radius_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(messageOf(checkRaceSupport(support, SiValues("race_support"))),
            "drag_radius is inf; expected a finite number (a drag radius)");
}

TEST(DescriptionChecks, RaceSupportStopHasItsClearanceAndStiffness) {
  RaceSupportDescription support = dragSupport();
  support.stop_stiffness_N_m = 2e9;
  EXPECT_EQ(messageOf(checkRaceSupport(support, SiValues("race_support"))),
            "stop_stiffness is 2e+09 N/m but there is no stop_clearance; expected the radial "
            "travel at which the race meets the stop, stop_clearance > 0");
  support.stop_clearance_m = 3e-4;
  support.stop_damping_N_s_m = 1e4;
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "");
  support.stop_stiffness_N_m = 0;
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "stop_clearance");
  support.stop_clearance_m = 0;
  EXPECT_EQ(messageOf(checkRaceSupport(support, SiValues("race_support"))),
            "stop_damping gives a housing stop without stop_stiffness; expected stop_stiffness > 0 "
            "with stop_clearance (and optionally stop_damping), or none of them");
  support.stop_damping_N_s_m = 0;
  support.stop_clearance_m = -3e-4;
  EXPECT_EQ(refused(&checkRaceSupport, support, "race_support"), "stop_clearance");
}

// --- drive ---------------------------------------------------------------------

TEST(DescriptionChecks, DriveEndTorqueNeedsARamp) {
  DriveDescription drive;
  drive.name = "motor";
  drive.torque_N_m = drive.end_torque_N_m = 10;
  EXPECT_EQ(refused(&checkDrive, drive, "drive"), "");
  drive.end_torque_N_m = 30;
  EXPECT_EQ(messageOf(checkDrive(drive, SiValues("drive"))),
            "end_torque is 30 N*m but there is no ramp; expected a ramp_time > 0 with end_torque "
            "(or only torque, for a constant drive)");
  drive.ramp_time_s = 0.01;
  EXPECT_EQ(refused(&checkDrive, drive, "drive"), "");
  drive.end_torque_N_m = kNaN;
  EXPECT_EQ(refused(&checkDrive, drive, "drive"), "end_torque");
}

// --- flexible rotor parts ----------------------------------------------------------

TEST(DescriptionChecks, MaterialShearModulusAboveAThirdOfYoungs) {
  MaterialDescription steel;
  steel.name = "steel";
  steel.youngs_modulus_Pa = 210e9;
  steel.density_kg_m3 = 7850;
  steel.shear_modulus_Pa = 210e9 / (2 * 1.3);  // nu = 0.3
  EXPECT_EQ(refused(&checkMaterial, steel, "material"), "");
  // G = E / 3 is nu = 0.5: incompressible, refused.
  steel.shear_modulus_Pa = 70e9;
  EXPECT_EQ(messageOf(checkMaterial(steel, SiValues("material"))),
            "shear_modulus is 7e+10 Pa, not above youngs_modulus / 3 = 7e10 Pa (Poisson's "
            "ratio E / (2 G) - 1 would be 0.5); expected a shear modulus > youngs_modulus / 3 for "
            "an isotropic material");
  // A material built in code without its shear modulus.
  steel.shear_modulus_Pa = 0;
  EXPECT_EQ(refused(&checkMaterial, steel, "material"), "shear_modulus");
  steel.shear_modulus_Pa = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refused(&checkMaterial, steel, "material"), "shear_modulus");
}

TEST(DescriptionChecks, SectionBoreAndElements) {
  ShaftSectionDescription section;
  section.length_m = 0.1;
  section.outer_diameter_m = 0.05;
  section.inner_diameter_m = 0.02;
  EXPECT_EQ(refused(&checkSection, section, "section"), "");
  section.inner_diameter_m = 0.05;
  EXPECT_EQ(refused(&checkSection, section, "section"), "inner_diameter");
  section.inner_diameter_m = 0;
  section.min_elements = 0;
  EXPECT_EQ(refused(&checkSection, section, "section"), "elements");
}

TEST(DescriptionChecks, DiskInertias) {
  DiskDescription disk;
  disk.name = "impeller";
  disk.mass_kg = 12;
  disk.polar_inertia_kg_m2 = 0.1;
  disk.diametral_inertia_kg_m2 = 0.06;
  EXPECT_EQ(refused(&checkDisk, disk, "disk"), "");
  disk.diametral_inertia_kg_m2 = -0.06;
  EXPECT_EQ(refused(&checkDisk, disk, "disk"), "diametral_inertia");
  disk.diametral_inertia_kg_m2 = 0.06;
  disk.mass_kg = 0;
  EXPECT_EQ(refused(&checkDisk, disk, "disk"), "mass");
}

// --- controlled AMB ------------------------------------------------------------

/// ki = 200 N/A, ks = 1e6 N/m, i0 = 4 A: g0 = i0 ki / ks = 0.8 mm and
/// k_m = ki g0^2 / (4 i0) = 8e-6 N m^2/A^2.
ControlledMagneticBearingDescription amb() {
  ControlledMagneticBearingDescription amb;
  amb.name = "amb";
  amb.current_stiffness_N_A = 200;
  amb.position_stiffness_N_m = 1e6;
  amb.bias_current_A = 4;
  amb.air_gap_m = 0.8e-3;
  amb.magnet_constant_N_m2_A2 = 8e-6;
  amb.proportional_gain_A_m = 1e4;
  amb.current_limit_A = 4;
  amb.coil_time_constant_s = 5e-3;
  return amb;
}

TEST(DescriptionChecks, ControlledAmbMagnetAndCurrentLimit) {
  ControlledMagneticBearingDescription bearing = amb();
  const char* kind = "controlled_magnetic_bearing";
  EXPECT_EQ(refused(&checkControlledMagneticBearing, bearing, kind), "");
  bearing.air_gap_m = 0;  // a linearised bearing built without its derived gap
  EXPECT_EQ(refused(&checkControlledMagneticBearing, bearing, kind), "air_gap");
  bearing = amb();
  bearing.law = AmbForceLaw::Nonlinear;
  bearing.current_limit_A = 5;
  EXPECT_EQ(messageOf(checkControlledMagneticBearing(bearing, SiValues(kind))),
            "current_limit is 5 A, above the bias current; expected at most bias_current with "
            "law=\"nonlinear\" (a coil current i0 - ic would reverse)");
  bearing.law = AmbForceLaw::Linearised;  // the linearised law has no reversing coil
  EXPECT_EQ(refused(&checkControlledMagneticBearing, bearing, kind), "");
}

TEST(DescriptionChecks, ControlledAmbControllerParameters) {
  const char* kind = "controlled_magnetic_bearing";
  ControlledMagneticBearingDescription bearing = amb();
  bearing.numerator = {1e4};
  EXPECT_EQ(refused(&checkControlledMagneticBearing, bearing, kind), "numerator");
  bearing.controller = AmbController::TransferFunction;
  bearing.denominator = {1e-4, 1};
  EXPECT_EQ(messageOf(checkControlledMagneticBearing(bearing, SiValues(kind))),
            "proportional_gain is given with controller=\"transfer_function\"; expected it only "
            "with controller=\"pid\"");
  bearing.proportional_gain_A_m = 0;
  EXPECT_EQ(refused(&checkControlledMagneticBearing, bearing, kind), "");
  const auto tf = [&](std::vector<double> numerator, std::vector<double> denominator) {
    ControlledMagneticBearingDescription with = bearing;
    with.numerator = std::move(numerator);
    with.denominator = std::move(denominator);
    return refused(&checkControlledMagneticBearing, with, kind);
  };
  EXPECT_EQ(tf({1, 2, 3}, {1, 1}), "numerator");            // improper
  EXPECT_EQ(tf({0, 0}, {1, 4}), "numerator");               // C(s) = 0
  EXPECT_EQ(tf({1, 0}, {1, 0}), "numerator");               // a common factor s
  EXPECT_EQ(tf({1}, {0, 1}), "denominator");                // a_n = 0
  EXPECT_EQ(tf({1}, std::vector<double>(10, 1.0)), "denominator");  // order 9 > 8
  EXPECT_EQ(tf({1}, {}), "denominator");
  EXPECT_EQ(tf({kNaN}, {1, 1}), "numerator");
  EXPECT_EQ(tf({1, 0}, {1, 1}), "");                        // s / (s + 1)
}

// --- failure, simulation -----------------------------------------------------------

TEST(DescriptionChecks, FailureTimeLevelAndModeParameters) {
  FailureEvent failure;
  failure.time_s = 0.1;
  failure.elements = {"amb1"};
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "");
  failure.time_s = kNaN;  // scheduled, but without a time
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "time");
  failure.trigger = FailureTrigger::Displacement;  // a triggered failure has none
  failure.threshold = 1e-4;
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "");
  failure.threshold = 0;
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "above");
  failure = FailureEvent();
  failure.sensor_gain = -1;  // power_loss
  EXPECT_EQ(messageOf(checkFailure(failure, SiValues("failure"))),
            "sensor_gain is given with mode=\"power_loss\"; expected it only with mode=\"sensor\"");
  failure.mode = FailureMode::Sensor;
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "");
  failure.current_limit_A = 1;
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "current_limit");
  failure = FailureEvent();
  failure.mode = FailureMode::Amplifier;
  failure.current_limit_A = -1;
  EXPECT_EQ(refused(&checkFailure, failure, "failure"), "current_limit");
}

TEST(DescriptionChecks, SimulationOutputIntervalWithinTheRun) {
  SimulationSettings simulation;
  simulation.end_time_s = 0.1;
  simulation.output_interval_s = 0.1;
  EXPECT_EQ(refused(&checkSimulation, simulation, "simulation"), "");
  simulation.output_interval_s = 0.2;
  EXPECT_EQ(messageOf(checkSimulation(simulation, SiValues("simulation"))),
            "output_interval is 0.2 s, longer than end_time 0.1 s; expected output_interval <= "
            "end_time");
}

TEST(DescriptionChecks, ATypeWithoutChecksOfItsOwnHasNoProblem) {
  const MagneticBearingDescription bearing = test::magnet("amb1", "M1", -1, 0);
  EXPECT_FALSE(checkDescription(typeid(MagneticBearingDescription), &bearing, SiValues("magnetic_bearing")));
}

// --- through the reader: the same checks, the reader's words -------------------

std::string inlineModel(const std::vector<std::string>& lines) {
  std::string xml =
      "<rotordrop format=\"1\" title=\"inline\">\n"                                      // 1
      "<station name=\"A\" mass=\"1\" polar_inertia=\"0.1\" shaft_radius=\"0.05\"/>\n"  // 2
      "<race name=\"R\" mass=\"1\" polar_inertia=\"0.01\"/>\n";                         // 3
  for (const auto& line : lines) xml += line + "\n";                                    // 4...
  return xml + "</rotordrop>\n";
}

/// What the reader says about the model, "" when it accepts it.
std::string readerMessage(const std::vector<std::string>& lines) {
  try {
    readModelString(inlineModel(lines), "inline.xml");
  } catch (const ModelError& error) {
    return error.what();
  }
  return "";
}

TEST(DescriptionChecksInTheReader, KeepTheReadersMessagesAtTheAttributesLine) {
  EXPECT_EQ(readerMessage({"<race_support name=\"s\" race=\"R\" stiffness=\"5e7\" "
                           "drag_coefficient=\"0.002\"/>"}),
            "inline.xml:4: <race_support name=\"s\"> attribute 'drag_coefficient' is 0.002 but "
            "there is no drag_radius and no <ring_contact> on race 'R' to take it from; expected a "
            "drag_radius");
  EXPECT_EQ(readerMessage({"<race_support name=\"s\" race=\"R\" stiffness=\"5e7\"",
                           "    stop_stiffness=\"2 N/um\"/>"}),
            "inline.xml:5: <race_support name=\"s\"> attribute 'stop_stiffness' is 2 N/um but there "
            "is no stop_clearance; expected the radial travel at which the race meets the stop, "
            "stop_clearance > 0");
  EXPECT_EQ(readerMessage({"<drive name=\"d\" station=\"A\" torque=\"1\" end_torque=\"2 N*m\"/>"}),
            "inline.xml:4: <drive name=\"d\"> attribute 'end_torque' is 2 N*m but there is no ramp; "
            "expected a ramp_time > 0 with end_torque (or only torque, for a constant drive)");
}

// The housing stop's clearance without stiffness now names the attribute
// as the other messages do.
TEST(DescriptionChecksInTheReader, AStopClearanceWithoutAStopNamesTheAttribute) {
  EXPECT_EQ(readerMessage({"<race_support name=\"s\" race=\"R\" stiffness=\"5e7\" "
                           "stop_clearance=\"0.3 mm\"/>"}),
            "inline.xml:4: <race_support name=\"s\"> attribute 'stop_clearance' gives a housing "
            "stop without stop_stiffness; expected stop_stiffness > 0 with stop_clearance (and "
            "optionally stop_damping), or none of them");
}

// Values the chosen form ignores or that change nothing are now judged as
// the description is, not by whether they were written.
TEST(DescriptionChecksInTheReader, JudgeTheDescriptionNotTheWrittenForm) {
  // An end torque equal to the torque is a constant drive.
  EXPECT_EQ(readerMessage({"<drive name=\"d\" station=\"A\" torque=\"2\" end_torque=\"2\"/>"}), "");
  // Without friction both coefficients are unused, as a lone one is.
  EXPECT_EQ(readerMessage({"<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" "
                           "stiffness=\"1e9\" friction=\"none\" static_friction=\"0.1\" "
                           "kinetic_friction=\"0.3\"/>",
                           "<race_support name=\"s\" race=\"R\" stiffness=\"5e7\"/>"}),
            "");
}

// Where the values are written in SI the reader's message and code's are
// the same sentence, located differently.
TEST(DescriptionChecksInTheReader, TheReaderAndCodeSayTheSame) {
  const std::string reader =
      readerMessage({"<ring_contact name=\"c\" station=\"A\" race=\"R\" clearance=\"1 mm\" "
                     "stiffness=\"1e9\" static_friction=\"0.3\" kinetic_friction=\"0.5\"/>",
                     "<race_support name=\"s\" race=\"R\" stiffness=\"5e7\"/>"});
  RingContactDescription contact = test::contact("c", "A", "R", 1e-3);
  contact.static_friction = 0.3;
  contact.kinetic_friction = 0.5;
  const auto problem = checkRingContact(contact, SiValues("ring_contact"));
  ASSERT_TRUE(problem);
  EXPECT_EQ(reader, "inline.xml:4: <ring_contact name=\"c\"> attribute '" + problem->attribute + "' " +
                        problem->message);
  EXPECT_EQ(reader, "inline.xml:4: <ring_contact name=\"c\"> attribute 'kinetic_friction' is 0.5, "
                    "greater than static_friction 0.3; expected kinetic friction <= static friction");
}

}  // namespace
}  // namespace rotordrop
