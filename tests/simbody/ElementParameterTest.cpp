// The Simbody force elements take the model's descriptions as their
// parameter objects and hold them to the schema's declared ranges when they
// are built: a description built in code with a value out of range is
// refused at construction, with a message that names the element, the
// attribute and the range the schema declares for it, and the refused
// element adds nothing to the system; a valid description builds. The
// expected range text is the schema's own (ModelSchema.h), never typed here.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "common/PlanarBench.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/simbody/BallBearing.h"
#include "rotordrop/simbody/FluidFilmBearing.h"
#include "rotordrop/simbody/HousingMount.h"
#include "rotordrop/simbody/HousingStop.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/RingContact.h"
#include "rotordrop/simbody/ShaftCoupling.h"

namespace rotordrop {
namespace {

using namespace SimTK;

// Three bodies on planar mobilizers: a shaft station, a race, an outer race
// (or a housing, or the next stations of a shaft).
struct Bench : test::PlanarBench {
  Bench() : PlanarBench(3) {}
};

using Build = std::function<void(Bench&)>;

// The element the description builds is in the system, and the system
// realizes its forces.
void expectBuilds(const Build& build) {
  Bench bench;
  const int before = bench.forces.getNumForces();
  ASSERT_NO_THROW(build(bench));
  EXPECT_EQ(bench.forces.getNumForces(), before + 1);
  State state = bench.system.realizeTopology();
  EXPECT_NO_THROW(bench.system.realize(state, Stage::Dynamics));
}

// build throws std::invalid_argument for the attribute of the element (the
// schema's names) of the description called name, stating the range the
// schema declares for it, and leaves the system without the element.
void expectRefused(const Build& build, const std::string& element, const std::string& attribute,
                   const std::string& name) {
  const ElementSchema* schema = findElementSchema(element);
  ASSERT_NE(schema, nullptr) << element;
  const AttributeSchema* declared = schema->attribute(attribute);
  ASSERT_NE(declared, nullptr) << element << " " << attribute;
  const std::string range = declared->range.text();
  ASSERT_NE(range, "any") << "the test needs an attribute with a declared range";
  Bench bench;
  const int before = bench.forces.getNumForces();
  try {
    build(bench);
    ADD_FAILURE() << "<" << element << "> with a bad " << attribute << " was built";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("<" + element + "> '" + name + "': "), std::string::npos) << message;
    EXPECT_NE(message.find(": " + attribute + " is "), std::string::npos) << message;
    EXPECT_NE(message.find("; expected " + range + " ("), std::string::npos) << message;
  }
  EXPECT_EQ(bench.forces.getNumForces(), before) << "the refused element is in the system";
}

TEST(ElementParameters, FluidFilmBearingIsHeldToTheDeclaredRanges) {
  FluidFilmBearingDescription film;
  film.name = "film";
  film.kxx_N_m = 1e6, film.kyy_N_m = 2e6, film.cxx_N_s_m = 100, film.cyy_N_s_m = 150;
  // Cross-coupled terms of either sign are a journal bearing's (no range).
  film.kxy_N_m = -3e5, film.cyx_N_s_m = -30;
  auto build = [&film](Bench& b) {
    FluidFilmBearing(b.forces, b.bodies[0], Vec3(0), Vec3(0), film);
  };
  expectBuilds(build);
  film.kyy_N_m = -1;
  expectRefused(build, "fluid_film_bearing", "kyy", "film");
}

TEST(ElementParameters, MagneticBearingIsHeldToTheDeclaredRanges) {
  MagneticBearingDescription amb;
  amb.name = "amb1";
  amb.stiffness_N_m = 1.5e7;
  amb.damping_N_s_m = 3000;
  auto build = [&amb](Bench& b) {
    MagneticBearing(b.forces, b.bodies[0], Vec3(0), b.bodies[1], Vec3(0), amb);
  };
  expectBuilds(build);
  amb.stiffness_N_m = -5;
  expectRefused(build, "magnetic_bearing", "stiffness", "amb1");
}

TEST(ElementParameters, HousingMountIsHeldToTheDeclaredRanges) {
  MountDescription mount;
  mount.name = "mount1";
  mount.housing = "casing";
  mount.position_m = 0.05;
  mount.stiffness_N_m = 4e7;
  auto build = [&mount](Bench& b) { HousingMount(b.forces, b.bodies[0], Vec3(0), mount); };
  expectBuilds(build);
  // A mount must carry its housing: zero stiffness, which a magnetic
  // bearing may have, is out of a mount's range.
  mount.stiffness_N_m = 0;
  expectRefused(build, "mount", "stiffness", "mount1");
}

TEST(ElementParameters, ShaftCouplingIsHeldToTheDeclaredRanges) {
  ShaftCouplingDescription shaft;
  shaft.name = "shaft";
  shaft.bending_stiffness_N_m = 114e6;
  shaft.torsional_stiffness_N_m_rad = 1e6;
  auto build = [&shaft](Bench& b) {
    ShaftCoupling(b.forces, {b.bodies[0], b.bodies[1], b.bodies[2]}, shaft);
  };
  expectBuilds(build);
  shaft.torsional_damping_N_m_s_rad = -15;
  expectRefused(build, "shaft", "torsional_damping", "shaft");
}

// A coupling needs two stations to act between; one station is refused
// before anything is added to the system.
TEST(ElementParameters, ShaftCouplingOfOneStationAddsNothing) {
  ShaftCouplingDescription shaft;
  shaft.name = "shaft";
  shaft.bending_stiffness_N_m = 114e6;
  Bench bench;
  const int before = bench.forces.getNumForces();
  EXPECT_THROW(ShaftCoupling(bench.forces, {bench.bodies[0]}, shaft), std::invalid_argument);
  EXPECT_EQ(bench.forces.getNumForces(), before);
}

TEST(ElementParameters, RaceSupportIsHeldToTheDeclaredRanges) {
  RaceSupportDescription support;
  support.name = "support1";
  support.stiffness_N_m = 1e7;
  support.damping_N_s_m = 200;
  support.drag_coefficient = 0.0015;
  support.drag_radius_m = 0.06375;
  auto build = [&support](Bench& b) {
    RaceSupport(b.forces, b.bodies[1], b.bodies[2], Vec3(0), support);
  };
  expectBuilds(build);
  support.drag_coefficient = 1.5;
  expectRefused(build, "race_support", "drag_coefficient", "support1");
}

TEST(ElementParameters, HousingStopIsHeldToTheDeclaredRangesOfItsRaceSupport) {
  RaceSupportDescription support;
  support.name = "support1";
  support.stiffness_N_m = 1e7;
  support.stop_clearance_m = 1e-4;
  support.stop_stiffness_N_m = 1e8;
  support.stop_damping_N_s_m = 500;
  auto build = [&support](Bench& b) {
    HousingStop(b.forces, b.bodies[1], b.matter.getGround(), Vec3(0), support);
  };
  expectBuilds(build);
  support.stop_damping_N_s_m = -500;
  expectRefused(build, "race_support", "stop_damping", "support1");
}

TEST(ElementParameters, BallBearingIsHeldToTheDeclaredRanges) {
  BallBearingDescription bearing;
  bearing.name = "bb1";
  bearing.ball_count = 9;
  bearing.ball_diameter_m = 7.9e-3;
  bearing.pitch_diameter_m = 39e-3;
  bearing.radial_clearance_m = 10e-6;
  bearing.friction_coefficient = 0.0015;
  bearing.bore_diameter_m = 25e-3;
  auto build = [&bearing](Bench& b) {
    BallBearing(b.forces, b.bodies[1], b.matter.getGround(), Vec3(0), bearing);
  };
  auto build_between_races = [&bearing](Bench& b) {
    BallBearing(b.forces, b.bodies[1], b.bodies[2], bearing);
  };
  expectBuilds(build);
  expectBuilds(build_between_races);
  // A groove that fits the ball exactly (f = 0.5) is outside the open range.
  bearing.inner_conformity = 0.5;
  expectRefused(build, "ball_bearing", "inner_conformity", "bb1");
  expectRefused(build_between_races, "ball_bearing", "inner_conformity", "bb1");
}

TEST(ElementParameters, RingContactIsHeldToTheDeclaredRanges) {
  RingContactDescription contact;
  contact.name = "contact1";
  contact.radial_clearance_m = 0.2e-3;
  contact.contact_stiffness = 3e8;
  contact.contact_damping_N_s_m = 2000;
  contact.static_friction = 0.3;
  contact.kinetic_friction = 0.15;
  auto build = [&contact](Bench& b) {
    RingContact(b.forces, b.bodies[0], Vec3(0), 0.05, b.bodies[1], Vec3(0), contact);
  };
  expectBuilds(build);
  contact.contact_stiffness = -3e8;
  expectRefused(build, "ring_contact", "stiffness", "contact1");
  contact.contact_stiffness = 3e8;
  // The bristle law divides by its damping.
  contact.stick_damping_N_s_m = 0;
  expectRefused(build, "ring_contact", "stick_damping", "contact1");
}

}  // namespace
}  // namespace rotordrop
