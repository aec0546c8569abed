#include "rotordrop/simbody/SimbodyRotorModel.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "AxialFrameKinematics.h"

#include "rotordrop/simbody/ElementFailureHandler.h"
#include "rotordrop/simbody/FluidFilmBearing.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/ShaftCoupling.h"
#include "rotordrop/model/DeclaredRanges.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop {

using namespace SimTK;

namespace {

Body::Rigid planarBody(double mass_kg, double polar_inertia_kg_m2, double eccentricity_m,
                       const std::string& name) {
  if (!(mass_kg > 0) || !(polar_inertia_kg_m2 > 0))
    throw std::invalid_argument("body '" + name +
                                "' needs a positive mass and polar inertia to be simulated");
  // Only Izz acts in planar motion; equal transverse moments keep the inertia
  // physically valid (triangle inequality) without affecting the results.
  const Vec3 mass_centre(eccentricity_m, 0, 0);
  const Inertia about_mass_centre(polar_inertia_kg_m2, polar_inertia_kg_m2, polar_inertia_kg_m2);
  return Body::Rigid(MassProperties(mass_kg, mass_centre,
                                    about_mass_centre.shiftFromMassCenter(mass_centre, mass_kg)));
}

// Lateral displacements matter on the scale of the smallest clearance; tell the
// integrators so (Simbody's default length scale is 1 m).
double lengthScale(const ModelDescription& model) {
  double scale = 1e-3;
  for (const auto& contact : model.ring_contacts)
    scale = std::min(scale, contact.radial_clearance_m);
  return scale;
}

}  // namespace

SimbodyRotorModel::SimbodyRotorModel(const ModelDescription& model)
    : model_(model), matter_(system_), forces_(system_),
      channels_(modelOutputChannels(model)) {
  // A model built in code gets the reader's range checks here.
  requireDeclaredRanges(model_);
  system_.setDefaultLengthScale(lengthScale(model_));
  // Contact and bearing dynamics have periods of about a millisecond.
  system_.setDefaultTimeScale(1e-3);
  addBodies();
  addElements();
  addEvents();
}

void SimbodyRotorModel::addBodies() {
  const double* g = model_.gravity_m_s2;
  if (g[0] != 0 || g[1] != 0 || g[2] != 0)
    Force::Gravity(forces_, matter_, Vec3(g[0], g[1], g[2]));
  if (model_.hasFlexibleRotor()) {
    addFlexibleRotor();
    addHousings();
  } else {
    if (!model_.housings.empty())
      throw std::invalid_argument("a housing needs a flexible rotor (its elements act at axial positions)");
    for (const auto& station : model_.stations)
      stations_.emplace_back(matter_.updGround(), Transform(),
                             planarBody(station.mass_kg, station.polar_inertia_kg_m2,
                                        station.unbalance_eccentricity_m, station.name),
                             Transform());
  }
  // A race moves in the plane of its contact (z = position; 0 for lumped models).
  for (const auto& race : model_.races)
    races_.emplace_back(matter_.updGround(), Transform(Vec3(0, 0, race.position_m)),
                        planarBody(race.mass_kg, race.polar_inertia_kg_m2, 0, race.name),
                        Transform());
}

void SimbodyRotorModel::addFlexibleRotor() {
  if (model_.rotors.size() != 1 || model_.rotor_meshes.size() != 1)
    throw std::invalid_argument("the Simbody plugin simulates exactly one flexible rotor (with its mesh)");
  const RotorDescription& rotor = model_.rotors[0];
  const RotorMesh& mesh = model_.rotor_meshes[0];
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k) {
    const NodeInertia inertia = mesh.lumpedInertia(static_cast<int>(k), rotor);
    NodeMassProperties p;
    p.mass_kg = inertia.mass_kg;
    p.diametral_inertia_kg_m2 = inertia.diametral_inertia_kg_m2;
    p.polar_inertia_kg_m2 = inertia.polar_inertia_kg_m2;
    const NodeUnbalance unbalance = mesh.resultantUnbalance(static_cast<int>(k), rotor);
    p.unbalance_kg_m = unbalance.unbalance_kg_m;
    p.unbalance_phase_rad = unbalance.phase_rad;
    nodes_.emplace_back(matter_.updGround(), mesh.nodes[k].position_m, p,
                        rotor.name + "_n" + std::to_string(k));
  }
  for (const auto& element : mesh.elements)
    beams_.emplace_back(forces_, nodes_[element.node_a].body(), nodes_[element.node_b].body(),
                        TimoshenkoBeam::fromMesh(element));
  for (const auto& station : model_.stations) {
    if (station.rotor != rotor.name)
      throw std::invalid_argument("station '" + station.name + "' is not a node of rotor '" +
                                  rotor.name +
                                  "': a model with a flexible rotor has no lumped stations");
    const int node = mesh.nodeAt(station.position_m);
    if (node < 0)
      throw std::invalid_argument("station '" + station.name + "' at " +
                                  std::to_string(station.position_m) +
                                  " m is not at a node of rotor '" + rotor.name + "'");
    station_nodes_.push_back(node);
  }
}

void SimbodyRotorModel::addHousings() {
  for (const auto& housing : model_.housings) {
    NodeMassProperties p;
    p.mass_kg = housing.mass_kg;
    p.diametral_inertia_kg_m2 = housing.diametral_inertia_kg_m2;
    // Any valid polar inertia: the spin is prescribed, so it never acts.
    p.polar_inertia_kg_m2 = housing.diametral_inertia_kg_m2;
    // The chain, whose spin pin alone can be prescribed (RotorNodeBody.h).
    housings_.emplace_back(matter_.updGround(), housing.position_m, p, housing.name,
                           RotorNodeBody::Realisation::Chain);
    Motion::Steady(housings_.back().updBody(), 0);
  }
}

std::pair<const MobilizedBody*, Vec3> SimbodyRotorModel::statorOf(const std::string& housing,
                                                                  double position_m) const {
  if (housing.empty()) return {&matter_.getGround(), Vec3(0, 0, position_m)};
  const int index = model_.housingIndex(housing);
  if (index < 0) throw std::invalid_argument("unknown housing '" + housing + "'");
  return {&housings_[index].body(), Vec3(0, 0, position_m - model_.housings[index].position_m)};
}

double SimbodyRotorModel::stationPosition(int station) const {
  return model_.hasFlexibleRotor() ? nodes_[station_nodes_[station]].position_m() : 0.0;
}

const MobilizedBody& SimbodyRotorModel::stationBody(const std::string& name) const {
  const int index = model_.stationIndex(name);
  if (index < 0) throw std::invalid_argument("unknown station '" + name + "'");
  if (model_.hasFlexibleRotor()) return nodes_[station_nodes_[index]].body();
  return stations_[index];
}

void SimbodyRotorModel::addElements() {
  // Housing points on the axis at the element's axial position (the lateral
  // plane is Ground x-y either way; the position only names the point).
  auto stationCentre = [&](const std::string& station) {
    const int index = model_.stationIndex(station);
    return Vec3(0, 0, index < 0 ? 0.0 : stationPosition(index));
  };
  for (const auto& b : model_.fluid_film_bearings) {
    if (b.housing.empty()) {
      fluid_film_bearings_.push_back(
          FluidFilmBearing(forces_, stationBody(b.station), Vec3(0), stationCentre(b.station), b));
    } else {
      const auto [stator, centre] = statorOf(b.housing, stationCentre(b.station)[2]);
      fluid_film_bearings_.push_back(
          FluidFilmBearing(forces_, stationBody(b.station), Vec3(0), *stator, centre, b));
    }
    elements_.emplace(b.name, fluid_film_bearings_.back());
  }
  for (const auto& b : model_.magnetic_bearings) {
    if (b.housing.empty()) {
      magnetic_bearings_.push_back(
          MagneticBearing(forces_, stationBody(b.station), Vec3(0), stationCentre(b.station), b));
    } else {
      const auto [stator, centre] = statorOf(b.housing, stationCentre(b.station)[2]);
      magnetic_bearings_.push_back(
          MagneticBearing(forces_, stationBody(b.station), Vec3(0), *stator, centre, b));
    }
    elements_.emplace(b.name, magnetic_bearings_.back());
  }
  for (const auto& mount : model_.mounts) {
    const auto [housing, point] = statorOf(mount.housing, mount.position_m);
    mounts_.push_back(HousingMount(forces_, *housing, point, mount));
    elements_.emplace(mount.name, mounts_.back());
  }
  for (const auto& b : model_.controlled_magnetic_bearings) {
    const double actuator_z = stationCentre(b.station)[2], sensor_z = stationCentre(b.sensor_station)[2];
    const auto actuator_stator = statorOf(b.housing, actuator_z);
    const auto sensor_stator = statorOf(b.housing, sensor_z);
    controlled_magnetic_bearings_.push_back(ControlledMagneticBearing(
        forces_, stationBody(b.station), stationBody(b.sensor_station), *actuator_stator.first,
        actuator_stator.second, sensor_stator.second, b));
    elements_.emplace(b.name, controlled_magnetic_bearings_.back());
  }
  for (const auto& shaft : model_.shaft_couplings) {
    std::vector<MobilizedBody> chain;
    for (const auto& name : shaft.stations) chain.push_back(stationBody(name));
    elements_.emplace(shaft.name, ShaftCoupling(forces_, chain, shaft));
  }
  for (const auto& support : model_.race_supports) {
    const int race = model_.raceIndex(support.race);
    if (race < 0) throw std::invalid_argument("unknown race '" + support.race + "'");
    if (support.housing.empty()) {
      race_supports_.push_back(RaceSupport(forces_, races_[race],
                                           Vec3(0, 0, model_.races[race].position_m), support));
    } else {
      const auto [housing, centre] = statorOf(support.housing, model_.races[race].position_m);
      race_supports_.push_back(RaceSupport(forces_, races_[race], *housing, centre, support));
    }
    elements_.emplace(support.name, race_supports_.back());
  }
  for (const auto& support : model_.race_supports) {
    if (!support.hasStop()) continue;
    const int race = model_.raceIndex(support.race);
    const auto [housing, centre] = statorOf(support.housing, model_.races[race].position_m);
    housing_stops_.push_back(HousingStop(forces_, races_[race], *housing, centre, support));
  }
  for (const auto& bearing : model_.ball_bearings) {
    const int race = model_.raceIndex(bearing.race);
    if (race < 0) throw std::invalid_argument("unknown race '" + bearing.race + "'");
    if (!bearing.outer_race.empty()) {
      const int outer = model_.raceIndex(bearing.outer_race);
      if (outer < 0) throw std::invalid_argument("unknown race '" + bearing.outer_race + "'");
      ball_bearings_.push_back(BallBearing(forces_, races_[race], races_[outer], bearing));
    } else {
      const auto [housing, centre] = statorOf(bearing.housing, model_.races[race].position_m);
      ball_bearings_.push_back(BallBearing(forces_, races_[race], *housing, centre, bearing));
    }
    elements_.emplace(bearing.name, ball_bearings_.back());
  }
  for (const auto& c : model_.ring_contacts) {
    const MobilizedBody& shaft = stationBody(c.station);
    const int race = c.race.empty() ? -1 : model_.raceIndex(c.race);
    if (!c.race.empty() && race < 0) throw std::invalid_argument("unknown race '" + c.race + "'");
    const auto fixed_ring = statorOf(c.housing, stationCentre(c.station)[2]);
    const MobilizedBody& ring = race < 0 ? *fixed_ring.first : races_[race];
    // The shaft radius is the station's, or on a flexible rotor the mesh
    // node's where the station gives none.
    const int station = model_.stationIndex(c.station);
    double shaft_radius_m = model_.stations[station].shaft_radius_m;
    if (model_.hasFlexibleRotor() && !(shaft_radius_m > 0))
      shaft_radius_m = model_.rotor_meshes[0].nodes[station_nodes_[station]].outer_radius_m;
    const Vec3 ring_centre = race < 0 ? fixed_ring.second : Vec3(0);
    contacts_.emplace_back(forces_, shaft, Vec3(0), shaft_radius_m, ring, ring_centre, c);
    elements_.emplace(c.name, contacts_.back());
  }
  for (const auto& drive : model_.drives) {
    drives_.push_back(DriveTorque(forces_, stationBody(drive.station), drive));
    elements_.emplace(drive.name, drives_.back());
  }
  addRegisteredElements();
}

void SimbodyRotorModel::addRegisteredElements() {
  const SimbodyElementContext context(
      forces_, [this](const std::string& station) -> const MobilizedBody& { return stationBody(station); },
      [this](const std::string& station) {
        const int index = model_.stationIndex(station);
        if (index < 0) throw std::invalid_argument("unknown station '" + station + "'");
        return stationPosition(index);
      },
      [this](const std::string& housing, double position_m) { return statorOf(housing, position_m); });
  buildRegisteredSimbodyElements(context, model_, registered_);
  // Each element's share of the channels, from its kind's declaration, in
  // the order modelOutputChannels lists them.
  std::size_t next = 0;
  for (const ElementSchema& kind : modelSchema()) {
    if (!kind.storage.registered) continue;
    for (std::size_t i = 0; i < kind.storage.count(model_); ++i, ++next) {
      const std::string name = kind.storage.name(kind.storage.item(model_, i));
      if (next >= registered_.size() || registered_[next].name != name)
        throw std::logic_error("SimbodyRotorModel: the registered elements were not built in the "
                               "order of their kinds ('" + name + "')");
      registered_channel_counts_.push_back(kind.channels.size());
    }
  }
  if (next != registered_.size())
    throw std::logic_error("SimbodyRotorModel: more registered elements built than declared");
  for (const NamedSimbodyElement& element : registered_) elements_.emplace(element.name, element.element.force);
}

void SimbodyRotorModel::addEvents() {
  // One handler per distinct failure time, so simultaneous failures happen in
  // one event.
  std::map<double, std::vector<ElementFailureHandler::Target>> failures_by_time;
  for (const auto& failure : model_.failures)
    if (!failure.triggered())
      for (const auto& name : failure.elements)
        failures_by_time[failure.time_s].push_back({element(name), failure});
  for (auto& [time_s, failing] : failures_by_time)
    system_.addEventHandler(new ElementFailureHandler(time_s, failing));
  addFailureTriggers();

  for (const auto& perturbation : model_.perturbations) {
    const int station = model_.stationIndex(perturbation.body);
    const int race = model_.raceIndex(perturbation.body);
    if (station < 0 && race < 0)
      throw std::invalid_argument("perturbation names unknown body '" + perturbation.body + "'");
    if (station >= 0 && model_.hasFlexibleRotor()) {
      const RotorNodeBody& node = nodes_[station_nodes_[station]];
      system_.addEventHandler(new StatePerturbationHandler(
          perturbation.time_s, node.mobilizer(RotorNodeBody::X),
          node.coordinateIndex(RotorNodeBody::X), node.mobilizer(RotorNodeBody::Y),
          node.coordinateIndex(RotorNodeBody::Y), perturbation.dx_m, perturbation.dy_m));
    } else {
      system_.addEventHandler(new StatePerturbationHandler(
          perturbation.time_s, station >= 0 ? stations_[station] : races_[race],
          perturbation.dx_m, perturbation.dy_m));
    }
  }
  // Last, so that at a shared time it sees the state the others leave.
  if (trigger_check_) system_.addEventHandler(trigger_check_);
}

void SimbodyRotorModel::addFailureTriggers() {
  std::vector<const FailureTriggerHandler*> triggers;
  for (std::size_t f = 0; f < model_.failures.size(); ++f) {
    const FailureEvent& failure = model_.failures[f];
    if (!failure.triggered()) continue;
    // Each element with the failure that names it: its mode and axes reach
    // a controlled AMB as on a scheduled failure.
    std::vector<ElementFailureHandler::Target> failing;
    for (const auto& name : failure.elements) failing.push_back({element(name), failure});
    FailureTriggerClock clock(forces_);
    trigger_clocks_.push_back({f, clock});
    FailureTriggerHandler::Value value;
    Stage stage = Stage::Position;
    if (failure.trigger == FailureTrigger::Displacement) {
      // The station's centre in the lateral frame of the housing point at
      // its axial position (Ground without a housing): what a sensor there sees.
      const MobilizedBody& body = stationBody(failure.station);
      const auto [stator, centre] =
          statorOf(failure.housing, stationPosition(model_.stationIndex(failure.station)));
      value = [body, stator = stator, centre = centre](const State& state) {
        const Vec2 r = detail::frameLateralPosition(state, body, Vec3(0),
                                                    detail::axialFramePosition(state, *stator, centre));
        return std::hypot(r[0], r[1]);
      };
    } else {
      std::size_t c = 0;
      while (c < channels_.size() && channels_[c].column() != failure.channel) ++c;
      if (c == channels_.size())
        throw std::invalid_argument("failure trigger names unknown channel '" + failure.channel + "'");
      stage = Stage::Dynamics;
      auto values = std::make_shared<std::vector<double>>();
      value = [this, c, values](const State& state) {
        sampleChannels(state, *values);
        return std::abs((*values)[c]);
      };
    }
    // Simbody localises a crossing to a window of this width times its
    // accuracy-scaled time scale; a relative 1e-9 of the run puts the time
    // far inside any output interval.
    auto* handler = new FailureTriggerHandler(stage, value, failure.threshold, failure.delay_s, clock,
                                              failing, kTriggerWindow);
    system_.addEventHandler(handler);
    triggers.push_back(handler);
    if (failure.delay_s > 0)
      system_.addEventHandler(new DelayedFailureHandler(clock, failure.delay_s, failing));
  }
  if (triggers.empty()) return;
  std::vector<double> times;
  for (const auto& failure : model_.failures)
    if (!failure.triggered()) times.push_back(failure.time_s);
  for (const auto& perturbation : model_.perturbations) times.push_back(perturbation.time_s);
  trigger_check_ = new TriggerCheckHandler(system_, triggers, times);
}

std::vector<FailureRecord> SimbodyRotorModel::failureRecords(const State& state) const {
  std::vector<FailureRecord> records;
  for (std::size_t f = 0; f < model_.failures.size(); ++f) {
    const FailureEvent& failure = model_.failures[f];
    if (!failure.triggered() && failure.time_s <= state.getTime())
      records.push_back({f, failure.time_s});
  }
  for (const auto& [f, clock] : trigger_clocks_) {
    const double met = clock.conditionTime(state);
    if (!std::isnan(met)) records.push_back({f, met + model_.failures[f].delay_s, met});
  }
  // In the order they were met, as the direct engine records them.
  const auto metAt = [](const FailureRecord& r) {
    return std::isnan(r.condition_time_s) ? r.time_s : r.condition_time_s;
  };
  std::stable_sort(records.begin(), records.end(),
                   [&](const FailureRecord& a, const FailureRecord& b) { return metAt(a) < metAt(b); });
  return records;
}

const FailableForce& SimbodyRotorModel::element(const std::string& name) const {
  const auto found = elements_.find(name);
  if (found == elements_.end())
    throw std::out_of_range("model has no force element named '" + name + "'");
  return found->second;
}

State SimbodyRotorModel::makeInitialState() {
  State state = system_.realizeTopology();
  // A lumped rotor on controlled AMBs starts levitated too (as in the
  // direct engine): the equilibrium gives the integrals that carry the load,
  // found at rest like the flexible rotor's, and the spins set after it.
  const bool levitated = !model_.hasFlexibleRotor() && !controlled_magnetic_bearings_.empty();
  auto spinLumpedBodies = [&] {
    for (std::size_t i = 0; i < stations_.size(); ++i)
      stations_[i].setU(state, Vec3(model_.stations[i].initial_spin_rad_s, 0, 0));
    for (std::size_t i = 0; i < races_.size(); ++i)
      races_[i].setU(state, Vec3(model_.races[i].initial_spin_rad_s, 0, 0));
  };
  if (!levitated) spinLumpedBodies();
  // The equilibrium is static: found at rest (so that no unbalance force
  // acts, as in the direct engine), and the rotor set spinning from it.
  if ((model_.hasFlexibleRotor() && model_.rotors[0].start_at_equilibrium) || levitated) {
    const StaticEquilibriumResult equilibrium = findStaticEquilibrium(state);
    if (!equilibrium.converged)
      throw std::runtime_error("the static equilibrium of rotor '" +
                               (model_.hasFlexibleRotor() ? model_.rotors[0].name : "(lumped)") +
                               "' did not converge in " +
                               std::to_string(equilibrium.iterations) +
                               " Newton iterations (largest acceleration left " +
                               std::to_string(equilibrium.residual) + ")");
  }
  if (levitated) spinLumpedBodies();
  // A rotor spins as one: every node at the rotor's initial spin.
  for (const auto& node : nodes_)
    node.setU(state, RotorNodeBody::Spin, model_.rotors[0].initial_spin_rad_s);
  system_.realize(state, Stage::Velocity);
  return state;
}

std::vector<GeneralizedCoordinate> SimbodyRotorModel::equilibriumCoordinates() const {
  std::vector<GeneralizedCoordinate> coordinates;
  for (const auto& node : nodes_)
    for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1,
                           RotorNodeBody::Tilt2})
      coordinates.push_back(node.coordinate(dof));
  auto planar = [&](const MobilizedBody::Planar& body, const std::string& name) {
    coordinates.push_back({body, 1, 1, name + ".x"});
    coordinates.push_back({body, 2, 2, name + ".y"});
  };
  for (std::size_t i = 0; i < stations_.size(); ++i) planar(stations_[i], model_.stations[i].name);
  for (std::size_t i = 0; i < races_.size(); ++i) planar(races_[i], model_.races[i].name);
  for (const auto& housing : housings_)
    for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1,
                           RotorNodeBody::Tilt2})
      coordinates.push_back(housing.coordinate(dof));
  return coordinates;
}

StaticEquilibriumResult SimbodyRotorModel::findStaticEquilibrium(State& state) const {
  if (controlled_magnetic_bearings_.empty())
    return solveStaticEquilibrium(system_, state, equilibriumCoordinates());
  system_.realizeModel(state);
  return solveStaticEquilibrium(system_, state, equilibriumCoordinates(),
                                equilibriumElementStates(state));
}

std::vector<ZIndex> SimbodyRotorModel::equilibriumElementStates(const State& state) const {
  std::vector<ZIndex> element_states;
  for (const auto& amb : controlled_magnetic_bearings_) {
    const std::vector<ZIndex> states = amb.equilibriumStates(state);
    element_states.insert(element_states.end(), states.begin(), states.end());
  }
  return element_states;
}

Trajectory SimbodyRotorModel::emptyTrajectory() const {
  Trajectory trajectory;
  for (const auto& s : model_.stations) trajectory.station_names.push_back(s.name);
  for (const auto& r : model_.races) trajectory.race_names.push_back(r.name);
  for (const auto& c : model_.ring_contacts) trajectory.contact_names.push_back(c.name);
  trajectory.channels = channels_;
  return trajectory;
}

void SimbodyRotorModel::sampleChannels(const State& state, std::vector<double>& values) const {
  values.resize(channels_.size());
  // The order of modelOutputChannels: each group's elements in model order.
  std::size_t v = 0;
  auto put = [&](const Vec2& xy) {
    values[v++] = xy[0];
    values[v++] = xy[1];
  };
  for (const auto& bearing : magnetic_bearings_) put(bearing.calcForce(state));
  for (const auto& bearing : fluid_film_bearings_) put(bearing.calcForce(state));
  for (const auto& support : race_supports_) {
    const RaceSupport::Load load = support.calcLoad(state);
    put(load.force_N);
    values[v++] = load.torque_N_m;
  }
  for (const auto& mount : mounts_) put(mount.calcForce(state));
  for (const auto& amb : controlled_magnetic_bearings_) {
    const ControlledMagneticBearing::Report report = amb.calcReport(state);
    put(report.force_N);
    put(report.control_current_A);
    put(report.sensed_m);
  }
  for (const auto& drive : drives_) {
    const DriveTorque::Report report = drive.calcReport(state);
    values[v++] = report.torque_N_m;
    values[v++] = report.power_W;
    values[v++] = report.windage_torque_N_m;
  }
  for (const auto& bearing : ball_bearings_) {
    const BallBearing::Load load = bearing.calcLoad(state);
    put(load.force_N);
    values[v++] = load.friction_torque_N_m;
    values[v++] = load.max_ball_load_N;
    values[v++] = load.loaded_balls;
  }
  for (const auto& stop : housing_stops_) values[v++] = stop.calcForce(state).norm();
  if (model_.simulation.dissipation_channels) {
    for (const auto& support : race_supports_) {
      const RaceSupport::Load load = support.calcLoad(state);
      values[v++] = -load.torque_N_m * load.spin_rad_s;
    }
    for (const auto& contact : contacts_) {
      const auto report = contact.calcReport(state);
      values[v++] = std::abs(report.friction_force_N * report.slip_velocity_m_s);
      values[v++] = report.normal_force_N;
    }
    for (const auto& bearing : ball_bearings_) {
      const BallBearing::Load load = bearing.calcLoad(state);
      values[v++] = -load.friction_torque_N_m * load.spin_rad_s;
    }
  }
  for (std::size_t e = 0; e < registered_.size(); ++e) {
    const std::size_t count = registered_channel_counts_[e];
    if (count > 0) {
      if (v + count > values.size()) break;  // reported below
      registered_[e].element.write_channels(state, values.data() + v);
    }
    v += count;
  }
  if (model_.simulation.beam_moments)
    for (const auto& beam : beams_) {
      const TimoshenkoBeam::EndMoments moments = beam.calcEndMoments(state);
      values[v++] = moments.a_N_m;
      values[v++] = moments.b_N_m;
    }
  // A housing's mass centre is its body origin (no unbalance), so its
  // coordinates are the node's.
  for (const auto& housing : housings_) {
    put(housing.getLateralPosition(state));
    values[v++] = housing.getQ(state, RotorNodeBody::Tilt1);
    values[v++] = housing.getQ(state, RotorNodeBody::Tilt2);
  }
  if (v != values.size())
    throw std::logic_error("SimbodyRotorModel: filled " + std::to_string(v) + " of " +
                           std::to_string(values.size()) +
                           " channels: the elements and modelOutputChannels disagree");
}

TrajectorySample SimbodyRotorModel::sample(const State& state) const {
  TrajectorySample sample;
  sample.time_s = state.getTime();
  sample.stations.reserve(stations_.size() + station_nodes_.size());
  sample.races.reserve(races_.size());
  sample.contacts.reserve(contacts_.size());
  auto body_sample = [&](const MobilizedBody::Planar& body) {
    const Vec3& q = body.getQ(state);
    return BodySample{q[1], q[2], body.getU(state)[0]};
  };
  for (const auto& body : stations_) sample.stations.push_back(body_sample(body));
  for (const int n : station_nodes_) {
    const RotorNodeBody& node = nodes_[n];
    const Vec2 lateral = node.getLateralPosition(state);
    sample.stations.push_back(BodySample{lateral[0], lateral[1], node.getSpinRate(state)});
  }
  for (const auto& body : races_) sample.races.push_back(body_sample(body));
  for (const auto& contact : contacts_) {
    const auto report = contact.calcReport(state);
    sample.contacts.push_back({report.penetration_m, report.normal_force_N,
                               report.friction_force_N, report.slip_velocity_m_s});
  }
  sampleChannels(state, sample.channels);
  return sample;
}

}  // namespace rotordrop
