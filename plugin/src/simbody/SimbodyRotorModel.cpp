#include "rotordrop/simbody/SimbodyRotorModel.h"

#include <algorithm>
#include <stdexcept>

#include "rotordrop/simbody/ElementFailureHandler.h"
#include "rotordrop/simbody/FluidFilmBearing.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/ShaftCoupling.h"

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
    : model_(model), matter_(system_), forces_(system_) {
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
  for (const auto& station : model_.stations)
    stations_.emplace_back(matter_.updGround(), Transform(),
                           planarBody(station.mass_kg, station.polar_inertia_kg_m2,
                                      station.unbalance_eccentricity_m, station.name),
                           Transform());
  for (const auto& race : model_.races)
    races_.emplace_back(matter_.updGround(), Transform(),
                        planarBody(race.mass_kg, race.polar_inertia_kg_m2, 0, race.name),
                        Transform());
}

const MobilizedBody& SimbodyRotorModel::stationBody(const std::string& name) const {
  const int index = model_.stationIndex(name);
  if (index < 0) throw std::invalid_argument("unknown station '" + name + "'");
  return stations_[index];
}

void SimbodyRotorModel::addElements() {
  const Vec3 housing_centre(0);
  for (const auto& b : model_.fluid_film_bearings)
    elements_.emplace(b.name, FluidFilmBearing(forces_, stationBody(b.station), Vec3(0),
                                               housing_centre,
                                               {b.kxx_N_m, b.kxy_N_m, b.kyx_N_m, b.kyy_N_m,
                                                b.cxx_N_s_m, b.cxy_N_s_m, b.cyx_N_s_m,
                                                b.cyy_N_s_m}));
  for (const auto& b : model_.magnetic_bearings)
    elements_.emplace(b.name, MagneticBearing(forces_, stationBody(b.station), Vec3(0),
                                              housing_centre, b.stiffness_N_m, b.damping_N_s_m));
  for (const auto& shaft : model_.shaft_couplings) {
    std::vector<MobilizedBody> chain;
    for (const auto& name : shaft.stations) chain.push_back(stationBody(name));
    elements_.emplace(shaft.name,
                      ShaftCoupling(forces_, chain,
                                    {shaft.bending_stiffness_N_m, shaft.bending_damping_N_s_m,
                                     shaft.torsional_stiffness_N_m_rad,
                                     shaft.torsional_damping_N_m_s_rad}));
  }
  for (const auto& support : model_.race_supports) {
    const int race = model_.raceIndex(support.race);
    if (race < 0) throw std::invalid_argument("unknown race '" + support.race + "'");
    elements_.emplace(support.name,
                      RaceSupport(forces_, races_[race], housing_centre,
                                  {support.stiffness_N_m, support.damping_N_s_m,
                                   support.torsional_damping_N_m_s_rad, support.drag_coefficient,
                                   support.drag_radius_m}));
  }
  for (const auto& c : model_.ring_contacts) {
    const MobilizedBody& shaft = stationBody(c.station);
    const int race = c.race.empty() ? -1 : model_.raceIndex(c.race);
    if (!c.race.empty() && race < 0) throw std::invalid_argument("unknown race '" + c.race + "'");
    const MobilizedBody& ring = race < 0 ? static_cast<const MobilizedBody&>(matter_.getGround())
                                         : races_[race];
    RingContact::Properties p;
    p.shaft_radius_m = model_.stations[model_.stationIndex(c.station)].shaft_radius_m;
    p.radial_clearance_m = c.radial_clearance_m;
    p.normal_law = c.normal_law;
    p.contact_stiffness = c.contact_stiffness;
    p.hertz_exponent = c.hertz_exponent;
    p.contact_damping_N_s_m = c.contact_damping_N_s_m;
    p.hunt_crossley_damping_s_m = c.hunt_crossley_damping_s_m;
    p.friction_law = c.friction_law;
    p.static_friction = c.static_friction;
    p.kinetic_friction = c.kinetic_friction;
    p.stick_stiffness_N_m = c.stick_stiffness_N_m;
    p.stick_damping_N_s_m = c.stick_damping_N_s_m;
    p.slip_transition_time_s = c.slip_transition_time_s;
    p.stribeck_velocity_m_s = c.stribeck_velocity_m_s;
    contacts_.emplace_back(forces_, shaft, Vec3(0), ring, Vec3(0), p);
    elements_.emplace(c.name, contacts_.back());
  }
}

void SimbodyRotorModel::addEvents() {
  // One handler per distinct failure time, so simultaneous failures happen in
  // one event.
  std::map<double, std::vector<FailableForce>> failures_by_time;
  for (const auto& failure : model_.failures)
    for (const auto& name : failure.elements)
      failures_by_time[failure.time_s].push_back(element(name));
  for (auto& [time_s, failing] : failures_by_time)
    system_.addEventHandler(new ElementFailureHandler(time_s, failing));

  for (const auto& perturbation : model_.perturbations) {
    const int station = model_.stationIndex(perturbation.body);
    const int race = model_.raceIndex(perturbation.body);
    if (station < 0 && race < 0)
      throw std::invalid_argument("perturbation names unknown body '" + perturbation.body + "'");
    system_.addEventHandler(new StatePerturbationHandler(
        perturbation.time_s, station >= 0 ? stations_[station] : races_[race],
        perturbation.dx_m, perturbation.dy_m));
  }
}

const FailableForce& SimbodyRotorModel::element(const std::string& name) const {
  const auto found = elements_.find(name);
  if (found == elements_.end())
    throw std::out_of_range("model has no force element named '" + name + "'");
  return found->second;
}

State SimbodyRotorModel::makeInitialState() {
  State state = system_.realizeTopology();
  for (std::size_t i = 0; i < stations_.size(); ++i)
    stations_[i].setU(state, Vec3(model_.stations[i].initial_spin_rad_s, 0, 0));
  for (std::size_t i = 0; i < races_.size(); ++i)
    races_[i].setU(state, Vec3(model_.races[i].initial_spin_rad_s, 0, 0));
  system_.realize(state, Stage::Velocity);
  return state;
}

Trajectory SimbodyRotorModel::emptyTrajectory() const {
  Trajectory trajectory;
  for (const auto& s : model_.stations) trajectory.station_names.push_back(s.name);
  for (const auto& r : model_.races) trajectory.race_names.push_back(r.name);
  for (const auto& c : model_.ring_contacts) trajectory.contact_names.push_back(c.name);
  return trajectory;
}

TrajectorySample SimbodyRotorModel::sample(const State& state) const {
  TrajectorySample sample;
  sample.time_s = state.getTime();
  auto body_sample = [&](const MobilizedBody::Planar& body) {
    const Vec3& q = body.getQ(state);
    return BodySample{q[1], q[2], body.getU(state)[0]};
  };
  for (const auto& body : stations_) sample.stations.push_back(body_sample(body));
  for (const auto& body : races_) sample.races.push_back(body_sample(body));
  for (const auto& contact : contacts_) {
    const auto report = contact.calcReport(state);
    sample.contacts.push_back({report.penetration_m, report.normal_force_N,
                               report.friction_force_N, report.slip_velocity_m_s});
  }
  return sample;
}

}  // namespace rotordrop
