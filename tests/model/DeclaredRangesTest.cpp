// Descriptions built in code are held to the ranges the schema declares and
// to the checks between attributes (DescriptionChecks.h), as the reader
// holds a file to them; every shipped model, which the reader accepted with
// those checks, passes them again.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/ShippedModels.h"
#include "common/TestModels.h"
#include "rotordrop/model/DeclaredRanges.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

std::string messageOf(const std::function<void()>& check) {
  try {
    check();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(DeclaredRanges, EveryShippedModelIsWithinTheRangesItWasReadWith) {
  const auto models = test::shippedModels();
  ASSERT_GE(models.size(), 10u);
  for (const auto& path : models) {
    const ModelDescription model = readModelFile(path.string());
    EXPECT_NO_THROW(requireDeclaredRanges(model)) << path;
  }
  EXPECT_NO_THROW(requireDeclaredRanges(test::allElementsRig()));
}

TEST(DeclaredRanges, ANegativeStiffnessBuiltInCodeIsRefusedWithTheDeclaredRange) {
  MagneticBearingDescription amb;
  amb.name = "amb1";
  amb.stiffness_N_m = -5;
  const AttributeSchema* stiffness = findElementSchema("magnetic_bearing")->attribute("stiffness");
  ASSERT_NE(stiffness, nullptr);
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(amb, amb.name); }),
            "<magnetic_bearing> 'amb1': stiffness is -5 N/m; expected " + stiffness->range.text() +
                " (" + quantityDimension(QuantityKind::Stiffness).phrase + ")");
  amb.stiffness_N_m = 1e6;
  EXPECT_NO_THROW(requireDeclaredRanges(amb, amb.name));
  amb.damping_N_s_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(amb, amb.name); })
                .find("damping is nan; expected a finite number"),
            std::string::npos);
}

TEST(DeclaredRanges, TheWholeModelIsCheckedIncludingSettingsAndRotorParts) {
  ModelDescription model = test::allElementsRig();
  model.ring_contacts.back().radial_clearance_m = 0;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(model); })
                .find("<ring_contact> '" + model.ring_contacts.back().name +
                      "': clearance is 0 m; expected > 0 (a radial clearance)"),
            std::string::npos)
      << messageOf([&] { requireDeclaredRanges(model); });
  model = test::allElementsRig();
  model.simulation.accuracy = 2;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(model); }).find("<simulation>: accuracy is 2"),
            std::string::npos);
}

// Attributes the reader converts by hand (derived defaults, whole numbers)
// are still held to their ranges through their members.
TEST(DeclaredRanges, AttributesTheReaderConvertsByHandAreCheckedToo) {
  BallBearingDescription bearing;
  bearing.name = "bb";
  bearing.ball_diameter_m = 0.01;
  bearing.pitch_diameter_m = 0.1;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(bearing, bearing.name); })
                .find("<ball_bearing> 'bb': balls is 0; expected " +
                      findElementSchema("ball_bearing")->attribute("balls")->range.text()),
            std::string::npos)
      << messageOf([&] { requireDeclaredRanges(bearing, bearing.name); });
  bearing.ball_count = 12;
  EXPECT_NO_THROW(requireDeclaredRanges(bearing, bearing.name));

  RingContactDescription contact;
  contact.name = "touchdown";
  contact.radial_clearance_m = 2e-4;
  contact.contact_stiffness = 1e9;
  contact.static_friction = 3;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(contact, contact.name); })
                .find("static_friction is 3; expected " +
                      findElementSchema("ring_contact")->attribute("static_friction")->range.text()),
            std::string::npos);
  contact.static_friction = 0.3;
  contact.hertz_exponent = 4;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(contact, contact.name); }).find("exponent is 4"),
            std::string::npos);
}

// The checks between attributes (DescriptionChecks.h) come with the ranges,
// worded the same way, so that both engines and each Simbody element refuse
// an inconsistent description built in code as the reader refuses a file.
TEST(DeclaredRanges, TheChecksBetweenAttributesComeWithTheRanges) {
  ModelDescription model = test::allElementsRig();
  RingContactDescription& contact = model.ring_contacts.front();
  contact.kinetic_friction = 0.6;  // mu_s 0.5
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(model); }),
            "<ring_contact> '" + contact.name +
                "': kinetic_friction is 0.6, greater than static_friction 0.5; expected kinetic "
                "friction <= static friction");
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(contact, contact.name); }),
            messageOf([&] { requireDeclaredRanges(model); }));
  contact.kinetic_friction = 0.2;
  EXPECT_NO_THROW(requireDeclaredRanges(model));

  RaceSupportDescription& support = model.race_supports.front();
  support.drag_radius_m = 0;  // drag coefficient 0.0015
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(support, support.name); }),
            "<race_support> '" + support.name +
                "': drag_coefficient is 0.0015 but there is no drag_radius; expected a drag_radius");
  support.drag_radius_m = -1;
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(support, support.name); }),
            "<race_support> '" + support.name +
                "': drag_radius is -1 m; expected > 0 (a drag radius), or 0 when unused");

  // Unnamed descriptions: the element's kind alone.
  model = test::allElementsRig();
  model.simulation.output_interval_s = 1;
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(model); }),
            "<simulation>: output_interval is 1 s, longer than end_time 0.3 s; expected "
            "output_interval <= end_time");
  model = test::allElementsRig();
  model.failures.front().sensor_gain = 2;
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(model); }),
            "<failure>: sensor_gain is given with mode=\"power_loss\"; expected it only with "
            "mode=\"sensor\"");
}

// A value out of its range is reported before a cross-check that would
// read it: a ball count of 2 is not "too many balls".
TEST(DeclaredRanges, RangesComeBeforeTheChecksBetweenAttributes) {
  BallBearingDescription bearing;
  bearing.name = "bb";
  bearing.ball_count = 500;
  bearing.ball_diameter_m = 0.01;
  bearing.pitch_diameter_m = 0.1;
  EXPECT_NE(messageOf([&] { requireDeclaredRanges(bearing, bearing.name); })
                .find("<ball_bearing> 'bb': balls is 500; expected " +
                      findElementSchema("ball_bearing")->attribute("balls")->range.text()),
            std::string::npos)
      << messageOf([&] { requireDeclaredRanges(bearing, bearing.name); });
  bearing.ball_count = 40;  // 40 x 10 mm > pi x 100 mm
  EXPECT_EQ(messageOf([&] { requireDeclaredRanges(bearing, bearing.name); }),
            "<ball_bearing> 'bb': balls is 40, but that many balls of diameter 0.01 m do not fit "
            "on the pitch circle; expected Z D < pi d_m");
}

TEST(DeclaredRanges, ATypeTheSchemaDoesNotDescribeIsAProgrammingError) {
  const int not_a_description = 0;
  EXPECT_THROW(requireDeclaredRanges(not_a_description, ""), std::logic_error);
}

}  // namespace
}  // namespace rotordrop
