#pragma once
// The validated description of a rotor-drop model: plain structs in SI units,
// independent of Simbody and of XML. Everything downstream (the Simbody
// builder, the direct formulation, metrics) reads only this.
//
// Coordinates: the rotor axis is z; lateral positions are those of a body's
// geometric centre relative to the housing centre line. Spin is positive
// about +z. A model's rotor is either the paper's lumped form (stations that
// move in the x-y plane, joined by <shaft> curvature springs) or a flexible
// 3-D rotor (RotorDescription.h) whose mesh nodes appear here as stations.

#include <optional>
#include <string>
#include <vector>

#include "rotordrop/model/RegisteredElements.h"
#include "rotordrop/model/RotorDescription.h"
#include "rotordrop/model/RotorMesh.h"

namespace rotordrop {

/// A rigid rotor station (lumped shaft mass) with lateral x, y and spin; or,
/// when rotor is set, a node of that flexible rotor's mesh (derived by the
/// reader, never written by the user), whose mass and inertias are the node's
/// lumped values (RotorMesh::lumpedInertia) for reporting.
struct StationDescription {
  std::string name;
  double mass_kg = 0;
  /// Polar moment of inertia about the centre of mass.
  double polar_inertia_kg_m2 = 0;
  /// Distance of the centre of mass from the geometric centre (unbalance e_u),
  /// along the body's own x axis.
  double unbalance_eccentricity_m = 0;
  /// Angle of the mass centre from the body's x axis [rad] (flexible-rotor
  /// nodes: the resultant of the node's disk unbalances; lumped stations: 0).
  double unbalance_phase_rad = 0;
  /// Radius of the shaft surface that touches rings at this station.
  double shaft_radius_m = 0;
  double initial_spin_rad_s = 0;
  /// Flexible-rotor node: the rotor's name and the node's axial position.
  std::string rotor;
  double position_m = 0;
  int source_line = 0;
};

/// An auxiliary-bearing inner race: a free body in the plane with its own spin.
struct RaceDescription {
  std::string name;
  double mass_kg = 0;
  double polar_inertia_kg_m2 = 0;
  double initial_spin_rad_s = 0;
  /// Axial position of the race's plane (flexible rotors: the position of
  /// the contact that uses it; lumped models: 0).
  double position_m = 0;
  int source_line = 0;
};

/// Eight-coefficient linearized fluid-film bearing between a station and the
/// housing: F = -K r - C v with r = (x, y).
struct FluidFilmBearingDescription {
  std::string name;
  std::string station;
  std::string housing;  // the housing body that carries the stator; empty: the ground
  double kxx_N_m = 0, kxy_N_m = 0, kyx_N_m = 0, kyy_N_m = 0;
  double cxx_N_s_m = 0, cxy_N_s_m = 0, cyx_N_s_m = 0, cyy_N_s_m = 0;
  int source_line = 0;
};

/// Active magnetic bearing modelled as an isotropic spring-damper to the
/// housing; it can fail (all force removed) at a scheduled time.
struct MagneticBearingDescription {
  std::string name;
  std::string station;
  std::string housing;  // the housing body that carries the stator; empty: the ground
  double stiffness_N_m = 0;
  double damping_N_s_m = 0;
  int source_line = 0;
};

/// The force law of a controlled_magnetic_bearing (docs/theory.md,
/// "Controlled magnetic bearing").
enum class AmbForceLaw {
  Linearised,  // F = ki ic + ks x, scaled by the bias current after a power loss
  Nonlinear,   // opposed pair of electromagnets, F = k_m [(i0+ic)^2/(g0-x)^2 - (i0-ic)^2/(g0+x)^2]
};

/// The controller of a controlled_magnetic_bearing: the PID of its gains,
/// or a transfer function given by its coefficients (docs/theory.md,
/// "Transfer-function controller").
enum class AmbController { Pid, TransferFunction };

/// Active magnetic bearing as the controlled actuator it is: per lateral
/// axis an opposed pair of electromagnets at the actuator station, a
/// position sensor at the sensor station (non-collocated on a flexible
/// rotor), a PID controller (or a transfer function) on the sensed
/// displacement, and an amplifier
/// that saturates at +-current_limit_A and whose coil currents follow the
/// command with amplifier_time_constant_s. On power loss (a <failure>) the
/// coil currents decay with coil_time_constant_s = L/R. The reader fills
/// all four of ki, ks, k_m and g0 from the two forms of input.
struct ControlledMagneticBearingDescription {
  std::string name;
  std::string station;         // actuator
  std::string sensor_station;  // position sensor (the actuator's station unless given)
  std::string housing;         // the housing body that carries the stator; empty: the ground
  AmbForceLaw law = AmbForceLaw::Linearised;
  double current_stiffness_N_A = 0;           // ki
  double position_stiffness_N_m = 0;          // ks (> 0: destabilising)
  double magnet_constant_N_m2_A2 = 0;         // k_m
  double bias_current_A = 0;                  // i0
  double air_gap_m = 0;                       // g0
  double proportional_gain_A_m = 0;           // kp
  double integral_gain_A_m_s = 0;             // ki_ctrl
  double derivative_gain_A_s_m = 0;           // kd
  double current_limit_A = 0;                 // i_max on |ic|
  double amplifier_time_constant_s = 1e-4;    // lag of the coil current behind the command
  double coil_time_constant_s = 0;            // L/R: the decay after power loss
  double slew_rate_limit_A_s = 0;             // max |di/dt| of a powered coil; 0: none
  /// controller TransferFunction: u = -C(s) x_s with C(s) = (b_m s^m + ...
  /// + b_0) / (a_n s^n + ... + a_0), coefficients highest power first, in
  /// SI (command current [A] per sensed displacement [m], times s^k); m <=
  /// n, a_n != 0. Empty with the PID.
  AmbController controller = AmbController::Pid;
  std::vector<double> numerator;    // b_m ... b_0
  std::vector<double> denominator;  // a_n ... a_0
  int source_line = 0;
};

/// Elastic shaft through an ordered chain of stations. Lateral bending acts on
/// each consecutive triple (a, b, c) through the curvature d = r_a - 2 r_b + r_c:
/// F = -Ks [1 -2 1]^T d - Cs [1 -2 1]^T d_dot (the paper's eq. 1 for three
/// stations). Torsion acts between neighbours: T = -Kst (th_a - th_b) - Cst (w_a - w_b).
struct ShaftCouplingDescription {
  std::string name;
  std::vector<std::string> stations;  // at least two; bending needs three
  double bending_stiffness_N_m = 0;
  double bending_damping_N_s_m = 0;
  double torsional_stiffness_N_m_rad = 0;
  double torsional_damping_N_m_s_rad = 0;
  int source_line = 0;
};

/// Support of a race in the housing: lateral spring-damper Kb, Cb to the
/// housing, torsional viscous damping Cbt on race spin, and a rolling drag
/// torque mu_brg * |F_support| * R_drag opposing race spin.
struct RaceSupportDescription {
  std::string name;
  std::string race;
  std::string housing;  // the housing body the race is supported in; empty: the ground
  double stiffness_N_m = 0;
  double damping_N_s_m = 0;
  double torsional_damping_N_m_s_rad = 0;
  double drag_coefficient = 0;  // mu_brg, dimensionless
  double drag_radius_m = 0;     // R in mu_brg * N * R
  int source_line = 0;
  /// Housing stop (issue 9): beyond stop_clearance_m of radial travel from
  /// the housing centre the race meets the housing, a one-sided contact
  /// F = -(k_s e + c_s e_dot) n for e = |r| - stop_clearance_m > 0 (never
  /// pulling). stop_stiffness_N_m = 0: no stop (every model before issue 9).
  double stop_clearance_m = 0;
  double stop_stiffness_N_m = 0;
  double stop_damping_N_s_m = 0;
  bool hasStop() const { return stop_stiffness_N_m > 0; }
};

/// A deep-groove ball bearing that carries a race (its inner race) in the
/// housing or the ground, the alternative to a RaceSupportDescription: Z
/// balls as Hertzian point contacts between the inner race and an outer race
/// fixed in the housing (docs/theory.md, "Ball-bearing touchdown bearing").
/// Ball j sits at psi_j = psi_cage + 2 pi j / Z with psi_cage = (1 - D / d_m)
/// / 2 times the race's spin angle, and carries Q_j = K delta_j^1.5 +
/// c_ball delta_j_dot (>= 0) for delta_j = x cos psi_j + y sin psi_j - P_d / 2
/// > 0, K the series stiffness of its inner and outer contacts
/// (HertzPointContact.h). Friction torque on the race: -(mu |F| d_bore / 2)
/// sgn_e(w) - c_v w. With an outer_race, (x, y) and w are the inner race's
/// motion relative to it and psi_cage = r_cage theta_i + (1 - r_cage)
/// theta_o.
struct BallBearingDescription {
  std::string name;
  std::string race;
  std::string housing;  // the housing body the outer race is fixed in; empty: the ground
  /// The outer race as a body of its own (a <race> carried by its own
  /// race_support: a tolerance ring or squeeze-film damper with its housing
  /// stop); empty: the outer race is fixed in the housing (or the ground).
  /// The balls then act between the two races, the friction torque reacts
  /// on the outer race, and the cage follows both races' spins.
  std::string outer_race;
  int ball_count = 0;             // Z
  double ball_diameter_m = 0;     // D
  double pitch_diameter_m = 0;    // d_m
  double radial_clearance_m = 0;  // P_d, diametral, as catalogues give it
  double inner_conformity = 0.52;  // f_i = r_i / D (groove radius over ball diameter)
  double outer_conformity = 0.52;  // f_o = r_o / D
  double ball_youngs_modulus_Pa = 208e9;  // through-hardened bearing steel (AISI 52100)
  double ball_poisson_ratio = 0.3;
  double race_youngs_modulus_Pa = 208e9;
  double race_poisson_ratio = 0.3;
  double ball_damping_N_s_m = 0;   // c_ball, viscous, per loaded ball
  double friction_coefficient = 0;  // mu of the load-dependent friction torque
  double bore_diameter_m = 0;      // d_bore of mu |F| d_bore / 2
  double viscous_friction_N_m_s_rad = 0;  // c_v of the viscous friction torque
  int source_line = 0;
};

enum class NormalForceLaw {
  LinearSpringDamper,  // N = Kc d + Cc d_dot
  HertzHuntCrossley,   // N = Kc d^n (1 + 3/2 alpha d_dot)
  HertzViscous,        // N = Kc d^n + Cc d_dot
};

enum class FrictionLaw {
  None,              // no tangential force
  ElasticStickSlip,  // bristle (elastic anchor) state, static/kinetic coefficients
  Stribeck,          // velocity-regularized Coulomb with a Stribeck peak, no state
};

/// Compliant contact of a station's shaft inside a ring: either a race body or,
/// when ring is empty, a ring fixed in the housing (e.g. a journal-bearing bore).
/// Penetration d = |r_shaft - r_ring| - clearance; force only while d > 0 and
/// never pulling.
struct RingContactDescription {
  std::string name;
  std::string station;
  std::string race;  // empty: fixed ring in the housing
  /// For a fixed ring (no race): the housing body it is part of; empty: the ground.
  std::string housing;
  double radial_clearance_m = 0;

  NormalForceLaw normal_law = NormalForceLaw::LinearSpringDamper;
  double contact_stiffness = 0;     // N/m for linear, N/m^n for Hertz
  double hertz_exponent = 1.0;      // n (1.5 for Hertz point/line approx.)
  double contact_damping_N_s_m = 0;  // Cc, linear and HertzViscous
  double hunt_crossley_damping_s_m = 0;  // alpha, HertzHuntCrossley

  FrictionLaw friction_law = FrictionLaw::ElasticStickSlip;
  double static_friction = 0;   // mu_s
  double kinetic_friction = 0;  // mu_d
  /// Elastic anchor (bristle) stiffness and damping in the tangential direction.
  double stick_stiffness_N_m = 1e8;
  double stick_damping_N_s_m = 3e4;
  /// Time constant with which the friction limit moves between mu_s and mu_d.
  double slip_transition_time_s = 1e-4;
  /// Stribeck law: velocity scale of the regularization and of the peak.
  double stribeck_velocity_m_s = 0.01;
  int source_line = 0;
};

/// A machine casing as a rigid body of its own, with lateral x, y and small
/// tilts theta_x, theta_y (the rotor's convention, RotorDescription.h) of its
/// centre of mass, which is on the housing axis at position_m; it rests on
/// <mount>s. Bearings, race supports and fixed rings that name it act between
/// the rotor (or race) and the housing point at their own axial position.
/// Needs a flexible rotor (the positions); the default is the rigid ground.
struct HousingDescription {
  std::string name;
  double mass_kg = 0;
  double diametral_inertia_kg_m2 = 0;  // about a lateral axis through the mass centre
  double position_m = 0;
  int source_line = 0;
};

/// An isotropic lateral spring-damper between the housing point at
/// position_m and the ground (a foundation mount).
struct MountDescription {
  std::string name;
  std::string housing;
  double position_m = 0;
  double stiffness_N_m = 0;
  double damping_N_s_m = 0;
  int source_line = 0;
};

/// A torque on the spin of a rotor station (a lumped station, or the node of a
/// flexible rotor at its position), docs/theory.md "Drive, load and windage":
///   T = T_d(t) - T_load sgn_e(w) - c_v w - c_w |w| w
/// (sgn_e(w) = w / sqrt(w^2 + w_e^2), w_e = 0.01 rad/s, as the race support's
/// drag) with the drive torque T_d constant, or ramped linearly from
/// torque_N_m at t = 0 to end_torque_N_m at ramp_time_s and held there. A
/// failure removes the whole element, so a coast-down puts its windage in a
/// second drive that no failure names.
struct DriveDescription {
  std::string name;
  std::string station;
  double torque_N_m = 0;
  /// The ramp's end value; the reader sets it to torque_N_m without a ramp.
  double end_torque_N_m = 0;
  double ramp_time_s = 0;  // 0: T_d is constant
  double load_torque_N_m = 0;
  double viscous_N_m_s_rad = 0;
  double windage_N_m_s2_rad2 = 0;
  int source_line = 0;

  /// T_d at time t [N m].
  double driveTorque_N_m(double time_s) const {
    if (!(ramp_time_s > 0) || time_s >= ramp_time_s) return ramp_time_s > 0 ? end_torque_N_m : torque_N_m;
    return torque_N_m + (end_torque_N_m - torque_N_m) * (time_s / ramp_time_s);
  }
};

/// What a failure does to the elements it names. Every element knows
/// power_loss (it stops producing force; a controlled AMB's coil currents
/// decay); the controlled AMB also knows a sensor fault and an amplifier
/// saturation (docs/theory.md, "Controlled magnetic bearing", "Faults").
/// SensorStuck: the sensor's reading freezes at its value at the failure
/// instant (its rate reads zero).
enum class FailureMode { PowerLoss, Sensor, Amplifier, SensorStuck };
inline constexpr FailureMode kFailureModes[] = {FailureMode::PowerLoss, FailureMode::Sensor,
                                                FailureMode::Amplifier, FailureMode::SensorStuck};
const char* keyword(FailureMode mode);
/// The lateral axes of a controlled AMB a failure acts on (both: every
/// element's only choice).
enum class FailureAxis { Both, X, Y };
inline constexpr FailureAxis kFailureAxes[] = {FailureAxis::Both, FailureAxis::X, FailureAxis::Y};
const char* keyword(FailureAxis axis);

/// What sets a <failure> off: its time, or a condition on the motion that
/// the run meets (docs/theory.md, "Triggered failures").
enum class FailureTrigger {
  Time,          // at time_s
  Displacement,  // |r| of station's centre (relative to housing) first reaches threshold [m]
  Channel,       // |channel| first reaches threshold (in the channel's unit)
};

/// At time_s, the listed elements (bearings, supports, contacts, couplings)
/// stop producing force (mode power_loss, the default); on a controlled AMB
/// the mode may instead be a sensor fault or an amplifier saturation, and
/// the failure may act on one axis only. A triggered failure (trigger !=
/// Time) has no time in the model (time_s is NaN): it acts delay_s after the
/// run first meets its condition (value - threshold from < 0 to >= 0, or
/// >= 0 at t = 0), once; the engines report when (Trajectory::failures).
struct FailureEvent {
  double time_s = 0;
  std::vector<std::string> elements;
  FailureMode mode = FailureMode::PowerLoss;
  FailureAxis axis = FailureAxis::Both;
  /// mode sensor: the sensor reads sensor_gain * x + sensor_offset_m (0, 0:
  /// a dead sensor reading zero).
  double sensor_gain = 0;
  double sensor_offset_m = 0;
  /// mode amplifier: the saturation of |ic| from now on [A] (0: no control
  /// current, the bias stays).
  double current_limit_A = 0;
  int source_line = 0;

  /// Whether it acts on lateral axis a (0: x, 1: y).
  bool actsOnAxis(int a) const {
    return axis == FailureAxis::Both || (axis == FailureAxis::X) == (a == 0);
  }
  FailureTrigger trigger = FailureTrigger::Time;
  /// Displacement: the station watched, and the housing its displacement is
  /// measured from (empty: the ground).
  std::string station;
  std::string housing;
  /// Channel: the channel watched, "owner.quantity" (OutputChannel::column()).
  std::string channel;
  /// The level the condition is met at [m, or the channel's unit].
  double threshold = 0;
  /// Detection and switching time between the condition and the failure [s].
  double delay_s = 0;
  bool triggered() const { return trigger != FailureTrigger::Time; }
};

/// At time_s, the geometric centre of the named station or race is moved by
/// (dx, dy) without changing its velocity: a controlled disturbance of the
/// state, used to probe how sensitive the drop is to tiny differences.
struct StatePerturbation {
  double time_s = 0;
  std::string body;
  double dx_m = 0, dy_m = 0;
  int source_line = 0;
};

enum class IntegratorKind {
  RungeKuttaMersonAdaptive,  // error-controlled, accuracy
  RungeKutta3Fixed,          // fixed step
  RungeKuttaMersonFixed,     // fixed step
  CPodes,                    // BDF/Adams, error-controlled
  /// CPodes while nothing has failed (the levitated rotor is stiff: an
  /// explicit step is held at the journal bearing's damping limit), then
  /// RK-Merson from the first failure on (contacts ring: the accuracy, not
  /// stability, sets the step). Both at `accuracy`.
  CPodesThenRungeKuttaMerson,
  RungeKutta4Fixed,          // direct formulation: the paper's RK4
  DormandPrinceAdaptive,     // direct formulation: embedded 5(4)
};

struct SimulationSettings {
  double end_time_s = 0.3;
  double output_interval_s = 1e-4;
  IntegratorKind integrator = IntegratorKind::RungeKuttaMersonAdaptive;
  double accuracy = 1e-6;      // relative accuracy for adaptive integrators
  double fixed_step_s = 1e-5;  // step for fixed-step integrators
  /// Output the dissipation channels (docs/results-format.md): each race
  /// support's drag_power, each ring contact's friction_power and
  /// normal_force, and their energies. Off by default, so that older
  /// models keep their columns.
  bool dissipation_channels = false;
  /// Output each Timoshenko beam element's bending moment at both its ends
  /// (docs/results-format.md). Only for a flexible rotor (the lumped form
  /// has no beams: checkBeamMoments); off by default, so that older models
  /// keep their columns.
  bool beam_moments = false;
  int source_line = 0;
};

/// Every value of each choice, and its keyword in the XML format (the words
/// docs/model-format.md lists), so that reading and reporting share one
/// vocabulary.
inline constexpr NormalForceLaw kNormalForceLaws[] = {
    NormalForceLaw::LinearSpringDamper, NormalForceLaw::HertzViscous,
    NormalForceLaw::HertzHuntCrossley};
inline constexpr FrictionLaw kFrictionLaws[] = {FrictionLaw::ElasticStickSlip,
                                                FrictionLaw::Stribeck, FrictionLaw::None};
inline constexpr IntegratorKind kIntegratorKinds[] = {
    IntegratorKind::RungeKuttaMersonAdaptive, IntegratorKind::RungeKutta3Fixed,
    IntegratorKind::RungeKuttaMersonFixed,    IntegratorKind::CPodes,
    IntegratorKind::CPodesThenRungeKuttaMerson,
    IntegratorKind::RungeKutta4Fixed,         IntegratorKind::DormandPrinceAdaptive};
inline constexpr MassDiscretisation kMassDiscretisations[] = {MassDiscretisation::Lumped,
                                                              MassDiscretisation::Consistent};
const char* keyword(NormalForceLaw law);
const char* keyword(FrictionLaw law);
const char* keyword(IntegratorKind kind);
inline constexpr RotorReduction kRotorReductions[] = {RotorReduction::None, RotorReduction::Modal};
const char* keyword(MassDiscretisation mass);
const char* keyword(RotorReduction reduction);
inline constexpr AmbForceLaw kAmbForceLaws[] = {AmbForceLaw::Linearised, AmbForceLaw::Nonlinear};
const char* keyword(AmbForceLaw law);
inline constexpr AmbController kAmbControllers[] = {AmbController::Pid,
                                                    AmbController::TransferFunction};
const char* keyword(AmbController controller);
inline constexpr FailureTrigger kFailureTriggers[] = {
    FailureTrigger::Time, FailureTrigger::Displacement, FailureTrigger::Channel};
const char* keyword(FailureTrigger trigger);
/// The words of <rotor start="...">: RotorDescription::start_at_equilibrium
/// true and false.
inline constexpr const char* kStartAtEquilibriumKeyword = "equilibrium";
inline constexpr const char* kStartCentredKeyword = "centred";

/// A complete model. Names are unique across all elements.
struct ModelDescription {
  std::string title;
  std::string source_file;
  double gravity_m_s2[3] = {9.81, 0.0, 0.0};

  std::vector<MaterialDescription> materials;
  /// At most one flexible rotor; empty for the paper's lumped form.
  std::vector<RotorDescription> rotors;
  /// The mesh of each rotor (same order), derived by the reader from the
  /// rotor and the positions its elements attach at; station k of rotor r is
  /// the station whose rotor is r's name and position_m is node k's.
  std::vector<RotorMesh> rotor_meshes;
  std::vector<StationDescription> stations;
  std::vector<RaceDescription> races;
  std::vector<FluidFilmBearingDescription> fluid_film_bearings;
  std::vector<MagneticBearingDescription> magnetic_bearings;
  std::vector<ShaftCouplingDescription> shaft_couplings;
  std::vector<RaceSupportDescription> race_supports;
  std::vector<RingContactDescription> ring_contacts;
  std::vector<HousingDescription> housings;
  std::vector<MountDescription> mounts;
  std::vector<ControlledMagneticBearingDescription> controlled_magnetic_bearings;
  std::vector<FailureEvent> failures;
  std::vector<StatePerturbation> perturbations;
  SimulationSettings simulation;
  std::vector<DriveDescription> drives;
  std::vector<BallBearingDescription> ball_bearings;
  /// The kinds declared beside their element (RegisteredElements.h).
  RegisteredElementLists registered_elements;

  bool hasFlexibleRotor() const { return !rotors.empty(); }
  /// Index of the station or race with this name, or -1.
  int stationIndex(const std::string& name) const;
  int raceIndex(const std::string& name) const;
  int housingIndex(const std::string& name) const;
  /// Earliest failure time of the named element, if it is scheduled to fail
  /// (triggered failures have no time before a run).
  std::optional<double> failureTime(const std::string& element) const;
  /// Radius of the ring's inner surface: the station's shaft radius plus the clearance.
  double ringRadius(const RingContactDescription& contact) const;
};

}  // namespace rotordrop
