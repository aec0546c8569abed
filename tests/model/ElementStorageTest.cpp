// The element kinds read and written generically (ModelSchema.h,
// ElementStorage): the schema says where a ModelDescription keeps them, and
// the reader converts and the writer writes them only through their bindings.
// So such a kind must be its declaration and nothing else: an attribute
// without a binding would be accepted by the reader and then dropped.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <typeindex>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {
namespace {

TEST(ElementStorage, AStoredKindIsItsDeclarationAndNothingElse) {
  std::set<std::string> stored;
  for (const auto& element : modelSchema()) {
    if (!element.storage.declared()) continue;
    stored.insert(element.name);
    for (const auto& attribute : element.attributes) {
      // The attachment's other form fills the station attribute's member.
      const bool attachment_form =
          element.attachable() && (attribute.name == "rotor" || attribute.name == "position");
      if (attachment_form) {
        EXPECT_FALSE(attribute.binding.bound()) << element.name << "." << attribute.name;
        continue;
      }
      EXPECT_TRUE(attribute.binding.convertedFromBinding())
          << "<" << element.name << "> " << attribute.name
          << " is not converted from a binding, so the generic reader would drop it";
      EXPECT_EQ(attribute.binding.owner, element.storage.description)
          << element.name << "." << attribute.name;
    }
  }
  EXPECT_EQ(stored, (std::set<std::string>{"station", "race", "housing", "mount", "magnetic_bearing",
                                           "fluid_film_bearing", "perturbation"}));
}

TEST(ElementStorage, TheBodiesAreStoredAndReadFirst) {
  std::set<std::string> bodies;
  for (const auto& element : modelSchema())
    if (element.body) {
      bodies.insert(element.name);
      EXPECT_TRUE(element.storage.declared()) << element.name;
    }
  EXPECT_EQ(bodies, (std::set<std::string>{"station", "race", "housing"}));
}

TEST(ElementStorage, AppendsToTheListOfItsKind) {
  ModelDescription model;
  const ElementStorage& mounts = findElementSchema("mount")->storage;
  EXPECT_EQ(mounts.description, std::type_index(typeid(MountDescription)));
  void* first = mounts.append(model);
  mounts.set_source_line(first, 12);
  ASSERT_EQ(model.mounts.size(), 1u);
  EXPECT_EQ(first, &model.mounts[0]);
  EXPECT_EQ(model.mounts[0].source_line, 12);
  mounts.append(model);
  EXPECT_EQ(mounts.count(model), 2u);
  EXPECT_EQ(mounts.item(model, 1), &model.mounts[1]);
  EXPECT_TRUE(model.magnetic_bearings.empty());
  const ElementStorage& bearings = findElementSchema("magnetic_bearing")->storage;
  bearings.append(model);
  EXPECT_EQ(model.magnetic_bearings.size(), 1u);
  EXPECT_EQ(model.mounts.size(), 2u);
}

}  // namespace
}  // namespace rotordrop
