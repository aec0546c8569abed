#include "rotordrop/model/ModelComparison.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "rotordrop/model/AggregateFieldCount.h"
#include "DescriptionLists.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

std::string shown(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}
std::string shown(int value) { return std::to_string(value); }
std::string shown(std::size_t value) { return std::to_string(value); }
std::string shown(const std::string& value) { return "'" + value + "'"; }
std::string shown(const std::vector<std::string>& values) {
  std::string text;
  for (const auto& value : values) text += (text.empty() ? "" : " ") + value;
  return "'" + text + "'";
}
std::string shown(const std::vector<double>& values) {
  std::string text;
  for (const double value : values) text += (text.empty() ? "" : " ") + shown(value);
  return "'" + text + "'";
}
template <class Enum, std::enable_if_t<std::is_enum_v<Enum>, int> = 0>
std::string shown(Enum value) {
  return keyword(value);
}

/// Walks two descriptions in step and remembers the first difference. Each
/// item's compare function accounts for every member of its struct: bound()
/// for the members the schema binds (references included), field() or
/// list() for the others, ignore() for those that are not part of the model;
/// where an item was read (source_line) is left out for every struct that
/// has it. list() holds the count to the struct's member count, so a member
/// added without its comparison fails every comparison of that kind.
class Comparison {
 public:
  template <class T>
  void field(const std::string& name, const T& a, const T& b) {
    ++members_seen_;
    if (!difference_.empty() || a == b) return;
    difference_ = prefix_ + name + ": " + shown(a) + " != " + shown(b);
  }

  /// Every member the schema binds to Description, compared through its
  /// binding under the attribute's name, as the file spells it.
  template <class Description>
  void bound(const Description& a, const Description& b) {
    bound(typeid(Description), &a, &b);
  }

  /// The same for two descriptions of type `type`.
  void bound(std::type_index type, const void* a, const void* b) {
    for (const BoundAttribute& bound_attribute : boundAttributes(type)) {
      const AttributeSchema* attribute = bound_attribute.attribute;
      ++members_seen_;
      if (!difference_.empty()) continue;
      const AttributeBinding& binding = attribute->binding;
      if (isNumericKind(attribute->kind)) {
        const double x = binding.get_number(a), y = binding.get_number(b);
        if (!(x == y || (std::isnan(x) && std::isnan(y))))
          difference_ = prefix_ + attribute->name + ": " + shown(x) + " != " + shown(y);
      } else {
        const std::string x = binding.get_word(a), y = binding.get_word(b);
        // Choices are keywords, shown bare as enums are; names and text quoted.
        const bool keyword = attribute->kind == QuantityKind::Choice;
        if (x != y)
          difference_ = prefix_ + attribute->name + ": " + (keyword ? x : shown(x)) + " != " +
                        (keyword ? y : shown(y));
      }
    }
  }

  /// The lists of a kind the schema stores (ElementStorage), item by item:
  /// its bound attributes, then the members the reader derives; the item's
  /// source_line is left out. Held to the struct's member count like list().
  void stored(const ElementStorage& storage, const ModelDescription& a, const ModelDescription& b) {
    ++members_seen_;  // the list is one member of the model
    const std::size_t accounted = boundAttributes(storage.description).size() +
                                  storage.derived.size() + 1 /* source_line */;
    if (accounted != storage.member_count)
      throw std::logic_error("model comparison: " + storage.list + " items have " +
                             std::to_string(storage.member_count) + " members, but " +
                             std::to_string(accounted) +
                             " are accounted for; a member was added without its binding or its "
                             "derived-member declaration (ModelSchema.cpp)");
    if (!difference_.empty()) return;
    const std::size_t count = storage.count(a);
    if (count != storage.count(b)) {
      difference_ = prefix_ + storage.list + ".size(): " + shown(count) + " != " + shown(storage.count(b));
      return;
    }
    for (std::size_t i = 0; i < count && difference_.empty(); ++i) {
      const void* x = storage.item(a, i);
      const void* y = storage.item(b, i);
      within(itemPath(storage.list, i, storage.name(x)), [&] {
        bound(storage.description, x, y);
        for (const DerivedMember& member : storage.derived) {
          if (member.get_number) field(member.name, member.get_number(x), member.get_number(y));
          else field(member.name, member.get_word(x), member.get_word(y));
        }
      });
    }
  }

  /// A member deliberately left out of the comparison.
  void ignore(const char* /*why: the member's name*/) { ++members_seen_; }

  /// Compares two lists element by element; label names the element
  /// ("stations[3] (M1)").
  template <class T, class Name>
  void list(const std::string& name, const std::vector<T>& a, const std::vector<T>& b, Name label,
            const std::function<void(Comparison&, const T&, const T&)>& compare) {
    ++members_seen_;  // the list is one member of the item that holds it
    requireEveryMemberCompared<T>(name, compare);
    if (!difference_.empty()) return;
    if (a.size() != b.size()) {
      difference_ = prefix_ + name + ".size(): " + shown(a.size()) + " != " + shown(b.size());
      return;
    }
    for (std::size_t i = 0; i < a.size() && difference_.empty(); ++i)
      within(itemPath(name, i, label(a[i])), [&] { compareMembers(a[i], b[i], compare); });
  }

  /// One struct member compared as a whole, like one list item.
  template <class T>
  void item(const std::string& name, const T& a, const T& b,
            const std::function<void(Comparison&, const T&, const T&)>& compare) {
    ++members_seen_;
    requireEveryMemberCompared<T>(name, compare);
    if (!difference_.empty()) return;
    within(name, [&] { compareMembers(a, b, compare); });
  }

  const std::string& difference() const { return difference_; }

 private:
  /// "name[i] (label)": a list item's path in messages.
  static std::string itemPath(const std::string& name, std::size_t index, const std::string& item_label) {
    return name + "[" + std::to_string(index) + "]" + (item_label.empty() ? "" : " (" + item_label + ")");
  }

  /// Runs compare_members under the path `path.`; the members it compares
  /// are not the enclosing item's, so that item's count is kept aside
  /// meanwhile.
  template <class CompareMembers>
  void within(const std::string& path, CompareMembers&& compare_members) {
    const std::string enclosing_prefix = prefix_;
    const std::size_t enclosing_seen = members_seen_;
    prefix_ += path + ".";
    compare_members();
    prefix_ = enclosing_prefix;
    members_seen_ = enclosing_seen;
  }

  /// Runs compare on two default items once per type and holds the members
  /// it accounted for to the struct's member count.
  template <class T>
  static void requireEveryMemberCompared(
      const std::string& name, const std::function<void(Comparison&, const T&, const T&)>& compare) {
    static const std::size_t accounted = [&] {
      Comparison probe;
      probe.compareMembers(T{}, T{}, compare);
      return probe.members_seen_;
    }();
    if (accounted != detail::aggregateFieldCount<T>())
      throw std::logic_error("model comparison: " + name + " items have " +
                             std::to_string(detail::aggregateFieldCount<T>()) + " members, but " +
                             std::to_string(accounted) +
                             " are accounted for; a member was added or bound without its "
                             "comparison (ModelComparison.cpp)");
  }

  /// compare, and the line the item was read from, which is not part of
  /// the model.
  template <class T>
  void compareMembers(const T& a, const T& b,
                      const std::function<void(Comparison&, const T&, const T&)>& compare) {
    compare(*this, a, b);
    if constexpr (kHasSourceLine<T>) ignore("source_line");
  }

  std::string prefix_;
  std::string difference_;
  std::size_t members_seen_ = 0;
};

/// An item that is its declaration: every member bound. The member count
/// (list()) catches a struct with a member this leaves out.
template <class Description>
void compareItem(Comparison& c, const Description& a, const Description& b) {
  c.bound(a, b);
}

void compareItem(Comparison& c, const MaterialDescription& a, const MaterialDescription& b) {
  c.bound(a, b);
  c.field("shear_modulus_Pa", a.shear_modulus_Pa, b.shear_modulus_Pa);
}

void compareItem(Comparison& c, const ShaftSectionDescription& a, const ShaftSectionDescription& b) {
  c.bound(a, b);
  c.field("rotor", a.rotor, b.rotor);
  c.field("material", a.material, b.material);
  c.field("min_elements", a.min_elements, b.min_elements);
}

void compareItem(Comparison& c, const DiskDescription& a, const DiskDescription& b) {
  c.bound(a, b);
  c.field("rotor", a.rotor, b.rotor);
  c.field("mass_kg", a.mass_kg, b.mass_kg);
  c.field("polar_inertia_kg_m2", a.polar_inertia_kg_m2, b.polar_inertia_kg_m2);
  c.field("diametral_inertia_kg_m2", a.diametral_inertia_kg_m2, b.diametral_inertia_kg_m2);
}

void compareItem(Comparison& c, const RotorDescription& a, const RotorDescription& b) {
  c.bound(a, b);
  c.list<ShaftSectionDescription>("sections", a.sections, b.sections,
                                  descriptionName<ShaftSectionDescription>,
                                  [](Comparison& n, const ShaftSectionDescription& x,
                                     const ShaftSectionDescription& y) { compareItem(n, x, y); });
  c.list<DiskDescription>("disks", a.disks, b.disks, descriptionName<DiskDescription>,
                          [](Comparison& n, const DiskDescription& x, const DiskDescription& y) {
                            compareItem(n, x, y);
                          });
}

void compareItem(Comparison& c, const RotorMesh& a, const RotorMesh& b) {
  c.list<RotorNodeMesh>("nodes", a.nodes, b.nodes, descriptionName<RotorNodeMesh>,
                        [](Comparison& n, const RotorNodeMesh& x, const RotorNodeMesh& y) {
                          n.field("position_m", x.position_m, y.position_m);
                          n.field("outer_radius_m", x.outer_radius_m, y.outer_radius_m);
                          n.ignore("the rest is derived from the two above and the rotor");
                        });
  // The elements follow from the nodes and the rotor's sections.
  c.field("elements.size()", a.elements.size(), b.elements.size());
}

void compareItem(Comparison& c, const ControlledMagneticBearingDescription& a,
                               const ControlledMagneticBearingDescription& b) {
  c.bound(a, b);
  c.field("sensor_station", a.sensor_station, b.sensor_station);
  c.field("current_stiffness_N_A", a.current_stiffness_N_A, b.current_stiffness_N_A);
  c.field("position_stiffness_N_m", a.position_stiffness_N_m, b.position_stiffness_N_m);
  c.field("magnet_constant_N_m2_A2", a.magnet_constant_N_m2_A2, b.magnet_constant_N_m2_A2);
  c.field("air_gap_m", a.air_gap_m, b.air_gap_m);
  c.field("proportional_gain_A_m", a.proportional_gain_A_m, b.proportional_gain_A_m);
  c.field("current_limit_A", a.current_limit_A, b.current_limit_A);
  c.field("numerator", a.numerator, b.numerator);
  c.field("denominator", a.denominator, b.denominator);
}

void compareItem(Comparison& c, const ShaftCouplingDescription& a, const ShaftCouplingDescription& b) {
  c.bound(a, b);
  c.field("stations", a.stations, b.stations);
}

void compareItem(Comparison& c, const RaceSupportDescription& a, const RaceSupportDescription& b) {
  c.bound(a, b);
  c.field("drag_radius_m", a.drag_radius_m, b.drag_radius_m);
  c.field("stop_clearance_m", a.stop_clearance_m, b.stop_clearance_m);
}

void compareItem(Comparison& c, const BallBearingDescription& a, const BallBearingDescription& b) {
  c.bound(a, b);
  c.field("bore_diameter_m", a.bore_diameter_m, b.bore_diameter_m);
}

void compareItem(Comparison& c, const FailureEvent& a, const FailureEvent& b) {
  c.bound(a, b);
  // A triggered failure's time is NaN: not a value to compare.
  if (!a.triggered() && !b.triggered()) c.field("time_s", a.time_s, b.time_s);
  else c.ignore("time_s");
  c.field("elements", a.elements, b.elements);
  c.field("sensor_gain", a.sensor_gain, b.sensor_gain);
  c.field("sensor_offset_m", a.sensor_offset_m, b.sensor_offset_m);
  c.field("current_limit_A", a.current_limit_A, b.current_limit_A);
  c.field("station", a.station, b.station);
  c.field("housing", a.housing, b.housing);
  c.field("channel", a.channel, b.channel);
  c.field("threshold", a.threshold, b.threshold);
}

void compareItem(Comparison& c, const DriveDescription& a, const DriveDescription& b) {
  c.bound(a, b);
  c.field("end_torque_N_m", a.end_torque_N_m, b.end_torque_N_m);
}

}  // namespace

std::string modelDifference(const ModelDescription& a, const ModelDescription& b) {
  Comparison c;
  c.field("title", a.title, b.title);
  for (int axis = 0; axis < 3; ++axis)
    c.field("gravity_m_s2[" + std::to_string(axis) + "]", a.gravity_m_s2[axis], b.gravity_m_s2[axis]);
  forEachStoredKind([&](const ElementStorage& storage) { c.stored(storage, a, b); });
  forEachDescriptionList(
      [&](const char* field, const auto& list_a, const auto& list_b) {
        using Item = typename std::decay_t<decltype(list_a)>::value_type;
        c.list<Item>(field, list_a, list_b, descriptionName<Item>,
                     [](Comparison& n, const Item& x, const Item& y) { compareItem(n, x, y); });
      },
      a, b);
  c.list<RotorMesh>("rotor_meshes", a.rotor_meshes, b.rotor_meshes, descriptionName<RotorMesh>,
                    [](Comparison& n, const RotorMesh& x, const RotorMesh& y) { compareItem(n, x, y); });
  c.item<SimulationSettings>("simulation", a.simulation, b.simulation,
                             [](Comparison& n, const SimulationSettings& x,
                                const SimulationSettings& y) { compareItem(n, x, y); });
  return c.difference();
}

}  // namespace rotordrop
