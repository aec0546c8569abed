// The element kinds read and written generically (ModelSchema.h,
// ElementStorage): the schema says where a ModelDescription keeps them, and
// the reader converts and the writer writes them only through their bindings.
// So such a kind must be its declaration and nothing else: an attribute
// without a binding would be accepted by the reader and then dropped.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <typeindex>

#include "rotordrop/model/AggregateFieldCount.h"
#include "model/DescriptionLists.h"
#include "rotordrop/model/ModelComparison.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {
namespace {

TEST(ElementStorage, AStoredKindIsItsDeclarationAndNothingElse) {
  std::set<std::string> stored;
  for (const auto& element : modelSchema()) {
    if (!element.storage.declared()) continue;
    // The registered kinds (their own headers) are listed by RegisteredElementsTest.
    if (!element.storage.registered) stored.insert(element.name);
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

// The comparison and the declared-range checks walk the stored kinds through
// their storage and the others through DescriptionLists.h: each list of a
// model must be in exactly one of the two, or a kind is missed or visited
// twice.
TEST(ElementStorage, EveryListOfAModelIsStoredOrListedExactlyOnce) {
  std::map<std::type_index, int> visits, registered;
  std::set<std::string> list_names;
  for (const auto& element : modelSchema()) {
    if (!element.storage.declared()) continue;
    // The kinds declared beside their elements share registered_elements.
    ++(element.storage.registered ? registered : visits)[element.storage.description];
    EXPECT_TRUE(list_names.insert(element.storage.list).second) << element.storage.list;
  }
  for (const auto& [type, count] : registered) {
    EXPECT_EQ(count, 1) << type.name();
    EXPECT_EQ(visits.count(type), 0u) << type.name();
  }
  ModelDescription model;
  forEachDescriptionList(
      [&](const char* name, const auto& list) {
        ++visits[typeid(typename std::decay_t<decltype(list)>::value_type)];
        EXPECT_TRUE(list_names.insert(name).second) << name;
      },
      model);
  for (const auto& [type, count] : visits) EXPECT_EQ(count, 1) << type.name();
  // The rest of ModelDescription, counted as aggregate initialisation counts
  // it: title, source_file, gravity_m_s2 (a double[3], three initializers by
  // brace elision), rotor_meshes (derived from the rotors), simulation and
  // registered_elements (the registered kinds', walked through their storage).
  constexpr std::size_t kOtherInitializers = 1 + 1 + 3 + 1 + 1 + 1;
  EXPECT_EQ(visits.size() + kOtherInitializers, detail::aggregateFieldCount<ModelDescription>())
      << "a list of ModelDescription is neither stored by a schema entry nor in DescriptionLists.h";
}

// The list names a stored kind's comparison messages use are its member's
// names in ModelDescription.
TEST(ElementStorage, StoredListsAreNamedAsTheirMembers) {
  std::map<std::string, std::string> lists;
  for (const auto& element : modelSchema())
    if (element.storage.declared() && !element.storage.registered)
      lists[element.name] = element.storage.list;
  EXPECT_EQ(lists, (std::map<std::string, std::string>{{"station", "stations"},
                                                       {"race", "races"},
                                                       {"housing", "housings"},
                                                       {"mount", "mounts"},
                                                       {"magnetic_bearing", "magnetic_bearings"},
                                                       {"fluid_film_bearing", "fluid_film_bearings"},
                                                       {"perturbation", "perturbations"}}));
}

// The members the reader derives for a stored kind are compared, under the
// member's name.
TEST(ElementStorage, DerivedMembersAreCompared) {
  ModelDescription a;
  a.stations.push_back({});
  a.stations[0].name = "M1";
  a.races.push_back({});
  a.races[0].name = "R1";
  ModelDescription b = a;
  EXPECT_EQ(modelDifference(a, b), "");
  b.stations[0].position_m = 0.25;
  EXPECT_EQ(modelDifference(a, b), "stations[0] (M1).position_m: 0 != 0.25");
  b = a;
  b.stations[0].rotor = "shaft";
  EXPECT_EQ(modelDifference(a, b), "stations[0] (M1).rotor: '' != 'shaft'");
  b = a;
  b.stations[0].unbalance_phase_rad = 1.5;
  EXPECT_EQ(modelDifference(a, b), "stations[0] (M1).unbalance_phase_rad: 0 != 1.5");
  b = a;
  b.races[0].position_m = 0.5;
  EXPECT_EQ(modelDifference(a, b), "races[0] (R1).position_m: 0 != 0.5");
  b = a;
  b.races[0].source_line = 7;
  EXPECT_EQ(modelDifference(a, b), "") << "where an item was read is not part of the model";
  b.races.push_back({});
  EXPECT_EQ(modelDifference(a, b), "races.size(): 1 != 2");
}

}  // namespace
}  // namespace rotordrop
