#include "rotordrop/model/ModelComparison.h"

#include <charconv>
#include <functional>
#include <type_traits>
#include <vector>

namespace rotordrop {
namespace {

std::string shown(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}
std::string shown(int value) { return std::to_string(value); }
std::string shown(std::size_t value) { return std::to_string(value); }
std::string shown(bool value) { return value ? "true" : "false"; }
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

/// Walks two descriptions in step and remembers the first difference.
class Comparison {
 public:
  template <class T>
  void field(const std::string& name, const T& a, const T& b) {
    if (!difference_.empty() || a == b) return;
    difference_ = prefix_ + name + ": " + shown(a) + " != " + shown(b);
  }

  /// Compares two lists element by element; label names the element
  /// ("stations[3] (M1)").
  template <class T, class Name>
  void list(const std::string& name, const std::vector<T>& a, const std::vector<T>& b, Name label,
            const std::function<void(Comparison&, const T&, const T&)>& compare) {
    if (!difference_.empty()) return;
    field(name + ".size()", a.size(), b.size());
    for (std::size_t i = 0; i < a.size() && difference_.empty(); ++i) {
      const std::string saved = prefix_;
      prefix_ += name + "[" + std::to_string(i) + "]";
      const std::string item_label = label(a[i]);
      if (!item_label.empty()) prefix_ += " (" + item_label + ")";
      prefix_ += ".";
      compare(*this, a[i], b[i]);
      prefix_ = saved;
    }
  }

  const std::string& difference() const { return difference_; }

 private:
  std::string prefix_;
  std::string difference_;
};

template <class T>
std::string byName(const T& item) {
  return item.name;
}
template <class T>
std::string unnamed(const T&) {
  return "";
}

void compareMaterial(Comparison& c, const MaterialDescription& a, const MaterialDescription& b) {
  c.field("name", a.name, b.name);
  c.field("youngs_modulus_Pa", a.youngs_modulus_Pa, b.youngs_modulus_Pa);
  c.field("shear_modulus_Pa", a.shear_modulus_Pa, b.shear_modulus_Pa);
  c.field("density_kg_m3", a.density_kg_m3, b.density_kg_m3);
  c.field("stiffness_damping_s", a.stiffness_damping_s, b.stiffness_damping_s);
}

void compareSection(Comparison& c, const ShaftSectionDescription& a, const ShaftSectionDescription& b) {
  c.field("name", a.name, b.name);
  c.field("rotor", a.rotor, b.rotor);
  c.field("length_m", a.length_m, b.length_m);
  c.field("outer_diameter_m", a.outer_diameter_m, b.outer_diameter_m);
  c.field("inner_diameter_m", a.inner_diameter_m, b.inner_diameter_m);
  c.field("material", a.material, b.material);
  c.field("min_elements", a.min_elements, b.min_elements);
}

void compareDisk(Comparison& c, const DiskDescription& a, const DiskDescription& b) {
  c.field("name", a.name, b.name);
  c.field("rotor", a.rotor, b.rotor);
  c.field("position_m", a.position_m, b.position_m);
  c.field("mass_kg", a.mass_kg, b.mass_kg);
  c.field("polar_inertia_kg_m2", a.polar_inertia_kg_m2, b.polar_inertia_kg_m2);
  c.field("diametral_inertia_kg_m2", a.diametral_inertia_kg_m2, b.diametral_inertia_kg_m2);
  c.field("unbalance_kg_m", a.unbalance_kg_m, b.unbalance_kg_m);
  c.field("unbalance_phase_rad", a.unbalance_phase_rad, b.unbalance_phase_rad);
}

void compareRotor(Comparison& c, const RotorDescription& a, const RotorDescription& b) {
  c.field("name", a.name, b.name);
  c.list<ShaftSectionDescription>("sections", a.sections, b.sections,
                                  byName<ShaftSectionDescription>, compareSection);
  c.list<DiskDescription>("disks", a.disks, b.disks, byName<DiskDescription>, compareDisk);
  c.field("max_element_length_m", a.max_element_length_m, b.max_element_length_m);
  c.field("initial_spin_rad_s", a.initial_spin_rad_s, b.initial_spin_rad_s);
  c.field("mass", a.mass, b.mass);
  c.field("reduction", a.reduction, b.reduction);
  c.field("modes_below_rad_s", a.modes_below_rad_s, b.modes_below_rad_s);
  c.field("start_at_equilibrium", a.start_at_equilibrium, b.start_at_equilibrium);
}

void compareMesh(Comparison& c, const RotorMesh& a, const RotorMesh& b) {
  c.list<RotorNodeMesh>("nodes", a.nodes, b.nodes, unnamed<RotorNodeMesh>,
                        [](Comparison& n, const RotorNodeMesh& x, const RotorNodeMesh& y) {
                          n.field("position_m", x.position_m, y.position_m);
                          n.field("outer_radius_m", x.outer_radius_m, y.outer_radius_m);
                        });
  c.field("elements.size()", a.elements.size(), b.elements.size());
}

void compareStation(Comparison& c, const StationDescription& a, const StationDescription& b) {
  c.field("name", a.name, b.name);
  c.field("mass_kg", a.mass_kg, b.mass_kg);
  c.field("polar_inertia_kg_m2", a.polar_inertia_kg_m2, b.polar_inertia_kg_m2);
  c.field("unbalance_eccentricity_m", a.unbalance_eccentricity_m, b.unbalance_eccentricity_m);
  c.field("unbalance_phase_rad", a.unbalance_phase_rad, b.unbalance_phase_rad);
  c.field("shaft_radius_m", a.shaft_radius_m, b.shaft_radius_m);
  c.field("initial_spin_rad_s", a.initial_spin_rad_s, b.initial_spin_rad_s);
  c.field("rotor", a.rotor, b.rotor);
  c.field("position_m", a.position_m, b.position_m);
}

void compareRace(Comparison& c, const RaceDescription& a, const RaceDescription& b) {
  c.field("name", a.name, b.name);
  c.field("mass_kg", a.mass_kg, b.mass_kg);
  c.field("polar_inertia_kg_m2", a.polar_inertia_kg_m2, b.polar_inertia_kg_m2);
  c.field("initial_spin_rad_s", a.initial_spin_rad_s, b.initial_spin_rad_s);
  c.field("position_m", a.position_m, b.position_m);
}

void compareFluidFilm(Comparison& c, const FluidFilmBearingDescription& a,
                      const FluidFilmBearingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("station", a.station, b.station);
  c.field("housing", a.housing, b.housing);
  c.field("kxx_N_m", a.kxx_N_m, b.kxx_N_m);
  c.field("kxy_N_m", a.kxy_N_m, b.kxy_N_m);
  c.field("kyx_N_m", a.kyx_N_m, b.kyx_N_m);
  c.field("kyy_N_m", a.kyy_N_m, b.kyy_N_m);
  c.field("cxx_N_s_m", a.cxx_N_s_m, b.cxx_N_s_m);
  c.field("cxy_N_s_m", a.cxy_N_s_m, b.cxy_N_s_m);
  c.field("cyx_N_s_m", a.cyx_N_s_m, b.cyx_N_s_m);
  c.field("cyy_N_s_m", a.cyy_N_s_m, b.cyy_N_s_m);
}

void compareMagnetic(Comparison& c, const MagneticBearingDescription& a,
                     const MagneticBearingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("station", a.station, b.station);
  c.field("housing", a.housing, b.housing);
  c.field("stiffness_N_m", a.stiffness_N_m, b.stiffness_N_m);
  c.field("damping_N_s_m", a.damping_N_s_m, b.damping_N_s_m);
}

void compareControlledMagnetic(Comparison& c, const ControlledMagneticBearingDescription& a,
                               const ControlledMagneticBearingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("station", a.station, b.station);
  c.field("sensor_station", a.sensor_station, b.sensor_station);
  c.field("housing", a.housing, b.housing);
  c.field("law", a.law, b.law);
  c.field("current_stiffness_N_A", a.current_stiffness_N_A, b.current_stiffness_N_A);
  c.field("position_stiffness_N_m", a.position_stiffness_N_m, b.position_stiffness_N_m);
  c.field("magnet_constant_N_m2_A2", a.magnet_constant_N_m2_A2, b.magnet_constant_N_m2_A2);
  c.field("bias_current_A", a.bias_current_A, b.bias_current_A);
  c.field("air_gap_m", a.air_gap_m, b.air_gap_m);
  c.field("proportional_gain_A_m", a.proportional_gain_A_m, b.proportional_gain_A_m);
  c.field("integral_gain_A_m_s", a.integral_gain_A_m_s, b.integral_gain_A_m_s);
  c.field("derivative_gain_A_s_m", a.derivative_gain_A_s_m, b.derivative_gain_A_s_m);
  c.field("current_limit_A", a.current_limit_A, b.current_limit_A);
  c.field("amplifier_time_constant_s", a.amplifier_time_constant_s, b.amplifier_time_constant_s);
  c.field("coil_time_constant_s", a.coil_time_constant_s, b.coil_time_constant_s);
  c.field("slew_rate_limit_A_s", a.slew_rate_limit_A_s, b.slew_rate_limit_A_s);
  c.field("controller", a.controller, b.controller);
  c.field("numerator", a.numerator, b.numerator);
  c.field("denominator", a.denominator, b.denominator);
}

void compareShaft(Comparison& c, const ShaftCouplingDescription& a, const ShaftCouplingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("stations", a.stations, b.stations);
  c.field("bending_stiffness_N_m", a.bending_stiffness_N_m, b.bending_stiffness_N_m);
  c.field("bending_damping_N_s_m", a.bending_damping_N_s_m, b.bending_damping_N_s_m);
  c.field("torsional_stiffness_N_m_rad", a.torsional_stiffness_N_m_rad, b.torsional_stiffness_N_m_rad);
  c.field("torsional_damping_N_m_s_rad", a.torsional_damping_N_m_s_rad, b.torsional_damping_N_m_s_rad);
}

void compareRaceSupport(Comparison& c, const RaceSupportDescription& a, const RaceSupportDescription& b) {
  c.field("name", a.name, b.name);
  c.field("race", a.race, b.race);
  c.field("housing", a.housing, b.housing);
  c.field("stiffness_N_m", a.stiffness_N_m, b.stiffness_N_m);
  c.field("damping_N_s_m", a.damping_N_s_m, b.damping_N_s_m);
  c.field("torsional_damping_N_m_s_rad", a.torsional_damping_N_m_s_rad, b.torsional_damping_N_m_s_rad);
  c.field("drag_coefficient", a.drag_coefficient, b.drag_coefficient);
  c.field("drag_radius_m", a.drag_radius_m, b.drag_radius_m);
  c.field("stop_clearance_m", a.stop_clearance_m, b.stop_clearance_m);
  c.field("stop_stiffness_N_m", a.stop_stiffness_N_m, b.stop_stiffness_N_m);
  c.field("stop_damping_N_s_m", a.stop_damping_N_s_m, b.stop_damping_N_s_m);
}

void compareBallBearing(Comparison& c, const BallBearingDescription& a, const BallBearingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("race", a.race, b.race);
  c.field("housing", a.housing, b.housing);
  c.field("outer_race", a.outer_race, b.outer_race);
  c.field("ball_count", a.ball_count, b.ball_count);
  c.field("ball_diameter_m", a.ball_diameter_m, b.ball_diameter_m);
  c.field("pitch_diameter_m", a.pitch_diameter_m, b.pitch_diameter_m);
  c.field("radial_clearance_m", a.radial_clearance_m, b.radial_clearance_m);
  c.field("inner_conformity", a.inner_conformity, b.inner_conformity);
  c.field("outer_conformity", a.outer_conformity, b.outer_conformity);
  c.field("ball_youngs_modulus_Pa", a.ball_youngs_modulus_Pa, b.ball_youngs_modulus_Pa);
  c.field("ball_poisson_ratio", a.ball_poisson_ratio, b.ball_poisson_ratio);
  c.field("race_youngs_modulus_Pa", a.race_youngs_modulus_Pa, b.race_youngs_modulus_Pa);
  c.field("race_poisson_ratio", a.race_poisson_ratio, b.race_poisson_ratio);
  c.field("ball_damping_N_s_m", a.ball_damping_N_s_m, b.ball_damping_N_s_m);
  c.field("friction_coefficient", a.friction_coefficient, b.friction_coefficient);
  c.field("bore_diameter_m", a.bore_diameter_m, b.bore_diameter_m);
  c.field("viscous_friction_N_m_s_rad", a.viscous_friction_N_m_s_rad, b.viscous_friction_N_m_s_rad);
}

void compareRingContact(Comparison& c, const RingContactDescription& a, const RingContactDescription& b) {
  c.field("name", a.name, b.name);
  c.field("station", a.station, b.station);
  c.field("race", a.race, b.race);
  c.field("housing", a.housing, b.housing);
  c.field("radial_clearance_m", a.radial_clearance_m, b.radial_clearance_m);
  c.field("normal_law", a.normal_law, b.normal_law);
  c.field("contact_stiffness", a.contact_stiffness, b.contact_stiffness);
  c.field("hertz_exponent", a.hertz_exponent, b.hertz_exponent);
  c.field("contact_damping_N_s_m", a.contact_damping_N_s_m, b.contact_damping_N_s_m);
  c.field("hunt_crossley_damping_s_m", a.hunt_crossley_damping_s_m, b.hunt_crossley_damping_s_m);
  c.field("friction_law", a.friction_law, b.friction_law);
  c.field("static_friction", a.static_friction, b.static_friction);
  c.field("kinetic_friction", a.kinetic_friction, b.kinetic_friction);
  c.field("stick_stiffness_N_m", a.stick_stiffness_N_m, b.stick_stiffness_N_m);
  c.field("stick_damping_N_s_m", a.stick_damping_N_s_m, b.stick_damping_N_s_m);
  c.field("slip_transition_time_s", a.slip_transition_time_s, b.slip_transition_time_s);
  c.field("stribeck_velocity_m_s", a.stribeck_velocity_m_s, b.stribeck_velocity_m_s);
}

void compareHousing(Comparison& c, const HousingDescription& a, const HousingDescription& b) {
  c.field("name", a.name, b.name);
  c.field("mass_kg", a.mass_kg, b.mass_kg);
  c.field("diametral_inertia_kg_m2", a.diametral_inertia_kg_m2, b.diametral_inertia_kg_m2);
  c.field("position_m", a.position_m, b.position_m);
}

void compareMount(Comparison& c, const MountDescription& a, const MountDescription& b) {
  c.field("name", a.name, b.name);
  c.field("housing", a.housing, b.housing);
  c.field("position_m", a.position_m, b.position_m);
  c.field("stiffness_N_m", a.stiffness_N_m, b.stiffness_N_m);
  c.field("damping_N_s_m", a.damping_N_s_m, b.damping_N_s_m);
}

void compareFailure(Comparison& c, const FailureEvent& a, const FailureEvent& b) {
  c.field("trigger", a.trigger, b.trigger);
  // A triggered failure's time is NaN: not a value to compare.
  if (!a.triggered() && !b.triggered()) c.field("time_s", a.time_s, b.time_s);
  c.field("elements", a.elements, b.elements);
  c.field("mode", a.mode, b.mode);
  c.field("axis", a.axis, b.axis);
  c.field("sensor_gain", a.sensor_gain, b.sensor_gain);
  c.field("sensor_offset_m", a.sensor_offset_m, b.sensor_offset_m);
  c.field("current_limit_A", a.current_limit_A, b.current_limit_A);
  c.field("station", a.station, b.station);
  c.field("housing", a.housing, b.housing);
  c.field("channel", a.channel, b.channel);
  c.field("threshold", a.threshold, b.threshold);
  c.field("delay_s", a.delay_s, b.delay_s);
}

void comparePerturbation(Comparison& c, const StatePerturbation& a, const StatePerturbation& b) {
  c.field("time_s", a.time_s, b.time_s);
  c.field("body", a.body, b.body);
  c.field("dx_m", a.dx_m, b.dx_m);
  c.field("dy_m", a.dy_m, b.dy_m);
}

void compareDrive(Comparison& c, const DriveDescription& a, const DriveDescription& b) {
  c.field("name", a.name, b.name);
  c.field("station", a.station, b.station);
  c.field("torque_N_m", a.torque_N_m, b.torque_N_m);
  c.field("end_torque_N_m", a.end_torque_N_m, b.end_torque_N_m);
  c.field("ramp_time_s", a.ramp_time_s, b.ramp_time_s);
  c.field("load_torque_N_m", a.load_torque_N_m, b.load_torque_N_m);
  c.field("viscous_N_m_s_rad", a.viscous_N_m_s_rad, b.viscous_N_m_s_rad);
  c.field("windage_N_m_s2_rad2", a.windage_N_m_s2_rad2, b.windage_N_m_s2_rad2);
}

}  // namespace

std::string modelDifference(const ModelDescription& a, const ModelDescription& b) {
  Comparison c;
  c.field("title", a.title, b.title);
  for (int axis = 0; axis < 3; ++axis)
    c.field("gravity_m_s2[" + std::to_string(axis) + "]", a.gravity_m_s2[axis], b.gravity_m_s2[axis]);
  c.list<MaterialDescription>("materials", a.materials, b.materials, byName<MaterialDescription>,
                              compareMaterial);
  c.list<RotorDescription>("rotors", a.rotors, b.rotors, byName<RotorDescription>, compareRotor);
  c.list<RotorMesh>("rotor_meshes", a.rotor_meshes, b.rotor_meshes, unnamed<RotorMesh>, compareMesh);
  c.list<StationDescription>("stations", a.stations, b.stations, byName<StationDescription>,
                             compareStation);
  c.list<RaceDescription>("races", a.races, b.races, byName<RaceDescription>, compareRace);
  c.list<FluidFilmBearingDescription>("fluid_film_bearings", a.fluid_film_bearings,
                                      b.fluid_film_bearings, byName<FluidFilmBearingDescription>,
                                      compareFluidFilm);
  c.list<MagneticBearingDescription>("magnetic_bearings", a.magnetic_bearings, b.magnetic_bearings,
                                     byName<MagneticBearingDescription>, compareMagnetic);
  c.list<ShaftCouplingDescription>("shaft_couplings", a.shaft_couplings, b.shaft_couplings,
                                   byName<ShaftCouplingDescription>, compareShaft);
  c.list<RaceSupportDescription>("race_supports", a.race_supports, b.race_supports,
                                 byName<RaceSupportDescription>, compareRaceSupport);
  c.list<RingContactDescription>("ring_contacts", a.ring_contacts, b.ring_contacts,
                                 byName<RingContactDescription>, compareRingContact);
  c.list<HousingDescription>("housings", a.housings, b.housings, byName<HousingDescription>,
                             compareHousing);
  c.list<MountDescription>("mounts", a.mounts, b.mounts, byName<MountDescription>, compareMount);
  c.list<ControlledMagneticBearingDescription>(
      "controlled_magnetic_bearings", a.controlled_magnetic_bearings, b.controlled_magnetic_bearings,
      byName<ControlledMagneticBearingDescription>, compareControlledMagnetic);
  c.list<FailureEvent>("failures", a.failures, b.failures, unnamed<FailureEvent>, compareFailure);
  c.list<StatePerturbation>("perturbations", a.perturbations, b.perturbations,
                            unnamed<StatePerturbation>, comparePerturbation);
  c.list<DriveDescription>("drives", a.drives, b.drives, byName<DriveDescription>, compareDrive);
  c.list<BallBearingDescription>("ball_bearings", a.ball_bearings, b.ball_bearings,
                                 byName<BallBearingDescription>, compareBallBearing);
  const SimulationSettings &x = a.simulation, &y = b.simulation;
  c.field("simulation.end_time_s", x.end_time_s, y.end_time_s);
  c.field("simulation.output_interval_s", x.output_interval_s, y.output_interval_s);
  c.field("simulation.integrator", x.integrator, y.integrator);
  c.field("simulation.accuracy", x.accuracy, y.accuracy);
  c.field("simulation.fixed_step_s", x.fixed_step_s, y.fixed_step_s);
  return c.difference();
}

}  // namespace rotordrop
