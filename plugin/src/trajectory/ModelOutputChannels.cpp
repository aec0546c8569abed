#include "rotordrop/trajectory/ModelOutputChannels.h"

#include <algorithm>
#include <iterator>

#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {
namespace {

// Quantities and units of each element kind, the single table both the list
// and its count come from.
struct ChannelKind {
  const char* quantity;
  const char* unit;
};
constexpr ChannelKind kLateralForce[] = {{"force_x", "N"}, {"force_y", "N"}};
constexpr ChannelKind kRaceSupport[] = {{"force_x", "N"}, {"force_y", "N"}, {"drag_torque", "N m"}};
// The force on the rotor, the control current ic = (i+ - i-)/2 and the
// sensed displacement, per axis.
constexpr ChannelKind kControlledAmb[] = {{"force_x", "N"},           {"force_y", "N"},
                                          {"control_current_x", "A"}, {"control_current_y", "A"},
                                          {"sensed_x", "m"},          {"sensed_y", "m"}};
constexpr ChannelKind kHousing[] = {{"x", "m"}, {"y", "m"}, {"tilt_x", "rad"}, {"tilt_y", "rad"}};
constexpr ChannelKind kDrive[] = {{"torque", "N m"}, {"power", "W"}, {"windage_torque", "N m"}};
// With simulation dissipation_channels="on".
constexpr ChannelKind kSupportDissipation[] = {{"drag_power", "W"}};
constexpr ChannelKind kContactDissipation[] = {{"friction_power", "W"}, {"normal_force", "N"}};
constexpr ChannelKind kBallBearingDissipation[] = {{"friction_power", "W"}};
constexpr ChannelKind kBallBearing[] = {{"force_x", "N"},
                                        {"force_y", "N"},
                                        {"friction_torque", "N m"},
                                        {"max_ball_load", "N"},
                                        {"loaded_balls", "1"}};
// Only race supports with a housing stop have it (old models keep their channels).
constexpr ChannelKind kHousingStop[] = {{"stop_force", "N"}};
// With simulation beam_moments="on": per beam element, at its node a and b.
constexpr ChannelKind kBeamMoments[] = {{"bending_moment_a", "N m"}, {"bending_moment_b", "N m"}};

std::size_t beamElementCount(const ModelDescription& model) {
  std::size_t count = 0;
  for (const auto& mesh : model.rotor_meshes) count += mesh.elements.size();
  return count;
}

// The registered kinds' channels (ElementSchema::channels), kind by kind in
// schema order, each kind's elements in model order.
template <class F>
void forEachRegisteredChannel(const ModelDescription& model, F&& f) {
  for (const ElementSchema& element : modelSchema()) {
    if (!element.storage.registered || element.channels.empty()) continue;
    const std::size_t count = element.storage.count(model);
    for (std::size_t i = 0; i < count; ++i) {
      const std::string name = element.storage.name(element.storage.item(model, i));
      for (const ChannelDeclaration& channel : element.channels) f(name, channel);
    }
  }
}

// How many of those channels satisfy keep, without naming them.
template <class Keep>
std::size_t registeredChannelCount(const ModelDescription& model, Keep keep) {
  std::size_t count = 0;
  for (const ElementSchema& element : modelSchema())
    if (element.storage.registered)
      for (const ChannelDeclaration& channel : element.channels)
        if (keep(channel)) count += element.storage.count(model);
  return count;
}

std::size_t stopCount(const ModelDescription& model) {
  std::size_t count = 0;
  for (const auto& support : model.race_supports) count += support.hasStop();
  return count;
}

template <typename Elements, std::size_t N>
void addGroup(const Elements& elements, const ChannelKind (&kinds)[N],
              std::vector<OutputChannel>& channels) {
  for (const auto& element : elements)
    for (const auto& kind : kinds) channels.push_back({element.name, kind.quantity, kind.unit});
}

}  // namespace

std::vector<OutputChannel> modelOutputChannels(const ModelDescription& model) {
  std::vector<OutputChannel> channels;
  channels.reserve(modelOutputChannelCount(model));
  addGroup(model.magnetic_bearings, kLateralForce, channels);
  addGroup(model.fluid_film_bearings, kLateralForce, channels);
  addGroup(model.race_supports, kRaceSupport, channels);
  addGroup(model.mounts, kLateralForce, channels);
  addGroup(model.controlled_magnetic_bearings, kControlledAmb, channels);
  addGroup(model.drives, kDrive, channels);
  // Issue 9: groups that models before it do not have, so their channels
  // keep their places.
  addGroup(model.ball_bearings, kBallBearing, channels);
  for (const auto& support : model.race_supports)
    if (support.hasStop())
      for (const auto& kind : kHousingStop) channels.push_back({support.name, kind.quantity, kind.unit});
  if (model.simulation.dissipation_channels) {
    addGroup(model.race_supports, kSupportDissipation, channels);
    addGroup(model.ring_contacts, kContactDissipation, channels);
    addGroup(model.ball_bearings, kBallBearingDissipation, channels);
  }
  forEachRegisteredChannel(model, [&](const std::string& name, const ChannelDeclaration& channel) {
    channels.push_back({name, channel.quantity, channel.unit});
  });
  if (model.simulation.beam_moments)
    for (std::size_t r = 0; r < model.rotor_meshes.size(); ++r) {
      const RotorMesh& mesh = model.rotor_meshes[r];
      for (std::size_t e = 0; e < mesh.elements.size(); ++e)
        for (const auto& kind : kBeamMoments)
          channels.push_back({beamElementOwner(model.rotors.at(r).name, e, mesh.nodes.size()),
                              kind.quantity, kind.unit});
    }
  addGroup(model.housings, kHousing, channels);
  return channels;
}

std::string beamElementOwner(const std::string& rotor, std::size_t element, std::size_t node_count) {
  const std::string digits = std::to_string(element);
  const std::size_t width = std::to_string(node_count).size();
  return rotor + "_e" + std::string(width - std::min(width, digits.size()), '0') + digits;
}

std::size_t modelEnergyChannelCount(const ModelDescription& model) {
  const std::size_t registered =
      registeredChannelCount(model, [](const ChannelDeclaration& channel) { return channel.unit == "W"; });
  // One per power channel (unit W): each drive's power, and with the
  // dissipation channels each support's drag_power, contact's and ball
  // bearing's friction_power.
  return registered + model.drives.size() + (model.simulation.dissipation_channels
                                    ? model.race_supports.size() + model.ring_contacts.size() +
                                          model.ball_bearings.size()
                                    : 0);
}

std::size_t modelOutputChannelCount(const ModelDescription& model) {
  const std::size_t registered =
      registeredChannelCount(model, [](const ChannelDeclaration&) { return true; });
  return registered + std::size(kLateralForce) *
             (model.magnetic_bearings.size() + model.fluid_film_bearings.size() +
              model.mounts.size()) +
         std::size(kRaceSupport) * model.race_supports.size() +
         std::size(kHousing) * model.housings.size() +
         std::size(kControlledAmb) * model.controlled_magnetic_bearings.size() +
         std::size(kDrive) * model.drives.size() +
         (model.simulation.dissipation_channels
              ? std::size(kSupportDissipation) * model.race_supports.size() +
                    std::size(kContactDissipation) * model.ring_contacts.size() +
                    std::size(kBallBearingDissipation) * model.ball_bearings.size()
              : 0) +
         std::size(kBallBearing) * model.ball_bearings.size() +
         std::size(kHousingStop) * stopCount(model) +
         (model.simulation.beam_moments ? std::size(kBeamMoments) * beamElementCount(model) : 0);
}

}  // namespace rotordrop
