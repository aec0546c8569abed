// The defaults of the description structs (ModelDescription.h,
// RotorDescription.h), which code that builds models without XML relies on
// (tests/common/TestModels.h, the benchmarks), are the defaults the schema
// table declares for the same attributes: a model built in code and the same
// model read from a file without those attributes are the same machine. The
// struct initialisers and the declarations are two writings of one default;
// this test holds them together, for every bound attribute.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

TEST(DescriptionDefaults, EveryBoundDefaultIsTheStructsDefault) {
  int checked = 0;
  for (const auto& element : modelSchema())
    for (const auto& attribute : element.attributes) {
      if (!attribute.binding.bound() || attribute.default_value.empty()) continue;
      const std::string in_struct = attribute.binding.struct_default();
      SCOPED_TRACE("<" + element.name + "> " + attribute.name + ": declared " +
                   attribute.default_value + ", struct " + in_struct);
      if (isNumericKind(attribute.kind))
        EXPECT_EQ(parseQuantity(attribute.default_value, attribute.kind).value_si,
                  parseQuantity(in_struct, attribute.kind).value_si);
      else
        EXPECT_EQ(attribute.default_value, in_struct);
      // The count below is of the built-in kinds; a registered kind's
      // defaults are held to their structs above all the same.
      if (!element.storage.registered) ++checked;
    }
  // gravity 2, station 2, race 1, shaft 2, rotor 6, section 1, disk 2,
  // magnetic 1, race support 3, mount 1, ring contact 8, material 1,
  // perturbation 2, simulation 6 (dissipation_channels); since issue 9 the
  // controlled magnetic bearing 4, the drive 5, the race support's stop 2 and
  // the ball bearing 10; the failure's mode and axis 2 and the controlled
  // magnetic bearing's slew rate limit 1; the failure's trigger and delay 2;
  // the controlled magnetic bearing's controller 1; the simulation's
  // beam_moments 1.
  EXPECT_EQ(checked, 66);
}

TEST(DescriptionDefaults, EveryDefaultedAttributeIsBoundOrCheckedHere) {
  // The attributes with a declared default that the reader converts by
  // hand, and so have no binding to check above.
  const std::set<std::pair<std::string, std::string>> by_hand = {{"section", "elements"},
                                                                 {"disk", "inner_diameter"}};
  for (const auto& element : modelSchema())
    for (const auto& attribute : element.attributes)
      if (!attribute.default_value.empty() && !attribute.binding.bound())
        EXPECT_TRUE(by_hand.count({element.name, attribute.name}))
            << "<" << element.name << "> " << attribute.name
            << " has a default but no binding; bind it or check its default here";
  EXPECT_EQ(static_cast<double>(ShaftSectionDescription{}.min_elements),
            parseQuantity(findElementSchema("section")->attribute("elements")->default_value,
                          QuantityKind::Dimensionless)
                .value_si);
  // A disk given by its mass has no bore; the geometry form's bore default
  // only enters its derived inertias, so it has no member of its own.
  EXPECT_EQ(findElementSchema("disk")->attribute("inner_diameter")->default_value, "0");
}

}  // namespace
}  // namespace rotordrop
