#pragma once
// The direct formulation: the paper's state-space equations of motion
// (eqs. 4-22 with the corrections of docs/theory.md), written from the
// equations on Eigen vectors. No Simbody types appear here; the only thing
// shared with the Simbody plugin is the ModelDescription.
//
// Derivation of the body equations (including the Lagrangian check of the
// unbalance terms of the paper's eq. 4): docs/direct-formulation.md.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/Core>

#include "rotordrop/direct/ContactEvaluation.h"
#include "rotordrop/direct/DirectElement.h"
#include "rotordrop/direct/RotorLinearModel.h"
#include "rotordrop/direct/ShaftBeamElement.h"
#include "rotordrop/direct/TimoshenkoBeamElement.h"

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::direct {

class RingContactElement;

/// Mechanical energy of a state, split so that tests can check conservation.
struct EnergyBreakdown {
  double kinetic_J = 0;    // sum of 1/2 m |v_cg|^2 + 1/2 J w^2
  double gravity_J = 0;    // -m g . r_cg
  double elastic_J = 0;    // springs of bearings, shaft, supports, contacts, bristles
  double total() const { return kinetic_J + gravity_J + elastic_J; }
};

/// The equations of motion of a ModelDescription as a first-order system
/// dy/dt = f(t, y) with a fixed state layout:
///
///   y = [ q_0 .. q_{B-1} | u_0 .. u_{B-1} | z_0 .. z_{F-1} ]
///   q_k = (x_k, y_k, theta_k)   position of body k's geometric centre [m] and spin angle [rad]
///   u_k = (xdot_k, ydot_k, w_k) their rates [m/s, rad/s]
///   z_j = (s_j, sigma_j)        bristle deflection [m] and sliding state [-]
///                               of the j-th stick-slip contact
///
/// Bodies are the model's stations in model order, then its races. For the
/// paper rig this is 6 x 5 = 30 body states plus 2 per auxiliary-bearing
/// contact; the paper's 18-state pre-drop system is the station block, which
/// the races do not touch until the first contact.
///
/// A flexible rotor (ModelDescription::rotors) adds, after the friction
/// states, the small tilts of its nodes (its stations, in node order):
///   [ ... z | (theta_x, theta_y)_0 .. _{n-1} | their rates ]
/// and Timoshenko beam elements between consecutive nodes (bending in both
/// planes with shear, torsion on the spin angles, material damping beta K;
/// ShaftBeamElement.h, held and assembled by the rotor's RotorLinearModel),
/// written as the standard finite-element rotordynamics equations
///   M qdd + (C + Omega G) qd + K q = f(q, qd)
/// on each node's (x, y, theta_x, theta_y). With the rotor's "lumped" mass
/// the nodes are the same rigid bodies as the Simbody plugin's (mass centre
/// at the unbalance, polar inertia Ip, diametral Id, gyroscopic moment
/// Ip w (theta_y', -theta_x')); with "consistent" mass the shaft's mass and
/// gyroscopic matrices are the consistent Timoshenko ones and a node's
/// unbalance acts as the force m e (w^2 cos phi + a sin phi, w^2 sin phi -
/// a cos phi) without its e^2 inertia (docs/direct-formulation.md).
///
/// With the rotor's reduction="modal" the node coordinates keep this layout
/// but move only in the span of a reduced basis (component mode synthesis,
/// docs/performance.md "Flexible rotors"): the lateral coordinates
/// (x, y, theta_x, theta_y of every node) in the span of lateralBasis(), the
/// spin angles in that of torsionalBasis(). The nodes' accelerations are
/// the M-orthogonal projection Phi Phi^T f of the same generalized forces f,
/// so every element, the sampling and the energy are those of the full
/// model, and the explicit step is no longer bounded by the mesh's stiff
/// high modes. A node's unbalance then acts as in the consistent form (the
/// force and the torque about its mass centre).
///
/// The force elements (bearings, couplings, supports, contacts, mounts) are
/// DirectElement objects (DirectElement.h) built by one factory; this class
/// is their assembler: bodies, state layout, mass and inertia, the force
/// accumulators, the one loop over the elements, failures by name, the
/// loop over the shaft's beam elements (which give their own forces, energy
/// and matrices), and the gravity and unbalance of the rotor.
///
/// Failure flags are part of the formulation (not of the time argument): the
/// integration driver ends an interval at each failure time and calls
/// failElement() there, exactly like the plugin. derivatives() does not allocate.
class DirectFormulation {
 public:
  explicit DirectFormulation(const ModelDescription& model);

  Eigen::Index stateSize() const { return state_size_; }
  int bodyCount() const { return body_count_; }
  int stationCount() const { return station_count_; }
  int contactCount() const { return static_cast<int>(contacts_.size()); }

  /// Index of the first position entry of the named station or race in y, or -1.
  int bodyIndex(const std::string& name) const;
  Eigen::Index positionOffset(int body) const { return 3 * body; }
  Eigen::Index velocityOffset(int body) const { return 3 * (body_count_ + body); }

  /// Every coordinate zero, stations at their initial spin, races at theirs,
  /// friction states zero; a flexible rotor with start_at_equilibrium starts
  /// from staticEquilibrium() instead.
  Eigen::VectorXd initialState() const;

  /// The state in which every body is at rest under gravity and the forces
  /// of every working element, spin rates zero (so that no unbalance force
  /// acts), found by Newton iteration on the accelerations; spin angles and
  /// friction states zero. Throws std::runtime_error if it does not converge.
  Eigen::VectorXd staticEquilibrium() const;

  /// Flexible rotor: number of nodes (0 for the lumped form) and the offset
  /// of node k's tilt theta_x in y (theta_y follows; rates at +2 n).
  int flexibleNodeCount() const { return node_count_; }
  Eigen::Index tiltOffset(int node) const { return tilt_offset_ + 2 * node; }
  Eigen::Index tiltRateOffset(int node) const { return tilt_offset_ + 2 * node_count_ + 2 * node; }

  /// Housings (ModelDescription::housings), after the tilts in y: housing h's
  /// (x, y, theta_x, theta_y) of its mass centre at housingOffset(h), their
  /// rates at housingRateOffset(h).
  int housingCount() const { return static_cast<int>(housings_.size()); }
  Eigen::Index housingOffset(int h) const { return housing_offset_ + 4 * h; }
  Eigen::Index housingRateOffset(int h) const { return housing_offset_ + 4 * housingCount() + 4 * h; }

  /// Modal reduction: whether it is on, the M-orthonormal bases (columns over
  /// RotorLinearModel's lateral DOFs 4k + (x, y, theta_x, theta_y), and over
  /// the node spin angles), the free rotor's natural frequency of each
  /// column [rad/s] (the kept modes first, ascending, then the static
  /// correction modes, ascending), how many columns are kept modes, and the
  /// cut-off frequency used. Empty (and 0) without reduction.
  bool isReduced() const { return reduced_; }
  const Eigen::MatrixXd& lateralBasis() const { return lateral_basis_; }
  const Eigen::VectorXd& lateralBasisFrequencies() const { return lateral_frequencies_; }
  int lateralModesKept() const { return lateral_modes_kept_; }
  const Eigen::MatrixXd& torsionalBasis() const { return torsional_basis_; }
  const Eigen::VectorXd& torsionalBasisFrequencies() const { return torsional_frequencies_; }
  double reductionCutoff_rad_s() const { return cutoff_rad_s_; }

  /// f(t, y). t is unused by the laws themselves (the model is autonomous
  /// between failure times) but kept for the integrators' interface.
  void derivatives(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;

  /// Sets the failure flag of a named element; from now on it applies no
  /// force and its internal states stop evolving. Returns false if no
  /// element has that name.
  bool failElement(const std::string& name);
  /// The same with the failure's mode and axes (a controlled AMB's faults;
  /// every other element fails whole) at the state y of the failure
  /// instant (what a stuck sensor freezes).
  bool failElement(const std::string& name, const FailureEvent& failure, const Eigen::VectorXd& y);
  bool isFailed(const std::string& name) const;

  /// Moves the geometric centre of a body by (dx, dy), velocities unchanged.
  /// A node of a reduced rotor moves by (dx, dy) with the smallest change of
  /// the modal coordinates that does so (the other nodes follow the modes).
  void shiftBody(Eigen::VectorXd& y, int body, double dx_m, double dy_m) const;

  /// Contact kinematics and forces of contact j at state y.
  ContactEvaluation evaluateContact(int j, const Eigen::VectorXd& y) const;
  /// evaluateContact(j, y).penetration_m alone, bit for bit, from the positions.
  double contactPenetration(int j, const Eigen::VectorXd& y) const;

  /// Trajectory sample of state y at time t (positions, spins, contacts).
  TrajectorySample sample(double t, const Eigen::VectorXd& y) const;
  /// The same into an existing sample, reusing its storage (no allocation
  /// once it has the model's sizes): for the per-step record. At the state
  /// of the last derivatives() call (bit for bit, no failure since: an
  /// integrator's step end) the contacts' evaluations of that call are used.
  void sampleInto(double t, const Eigen::VectorXd& y, TrajectorySample& out) const;

  /// Mechanical energy (the cross-coupled fluid-film part is reported as
  /// 1/2 r^T K r like docs/theory.md, which is conserved only for symmetric K).
  EnergyBreakdown energy(const Eigen::VectorXd& y) const;

  /// Kinetic energy of state y alone (cheaper than energy()).
  double kineticEnergy(const Eigen::VectorXd& y) const;
  /// Rate of change of the kinetic energy along dydt = f(t, y): the power of
  /// all applied forces, gravity included (work-energy theorem; the
  /// unbalance's inertial terms do no work).
  double kineticEnergyRate(const Eigen::VectorXd& y, const Eigen::VectorXd& dydt) const;
  /// Both at once, bit for bit the values of the two calls above, in one pass
  /// over the bodies that computes each unbalance phase's sin and cos once
  /// (or takes them from derivatives() at the same state): for the per-step
  /// energy record.
  struct KineticEnergyAndPower {
    double kinetic_J = 0;
    double power_W = 0;
  };
  KineticEnergyAndPower kineticEnergyAndPower(const Eigen::VectorXd& y,
                                              const Eigen::VectorXd& dydt) const;

  /// Absolute size of each state component (clearance-scaled lengths, a
  /// free-fall speed through the clearance, one radian, the initial spin),
  /// used by adaptive integrators to turn a relative accuracy into per
  /// component tolerances.
  Eigen::VectorXd stateScales() const;

  /// The smallest radial clearance of the model's contacts (1 mm if none).
  double smallestClearance() const { return smallest_clearance_m_; }

  /// The output channels (OutputChannel.h) every sample carries, in the
  /// order both engines report them (docs/results-format.md): each
  /// magnetic bearing's force_x, force_y [N] on the rotor, each fluid-film
  /// bearing's, each race support's force_x, force_y [N] on the race and
  /// drag_torque [N m], each mount's force_x, force_y [N] on the housing
  /// and the other elements' in DirectElementFactory's order; with
  /// simulation beam_moments each shaft element's bending_moment_a,
  /// bending_moment_b [N m] (ShaftBeamElement::endMoments); then each
  /// housing's x, y [m], tilt_x, tilt_y [rad]. A failed element reports
  /// zeros.
  const std::vector<OutputChannel>& channels() const { return channels_; }
  /// The values of channels() at state y into out (channels().size()
  /// entries); does not allocate.
  void writeChannels(const Eigen::VectorXd& y, double* out) const;

  /// The element with the fastest linear eigenvalue |lambda| of its own
  /// oscillator (spring k and damper c on the mass it moves): what limits an
  /// explicit method's stable step (RK4: |lambda| h < 2.78 on the real axis).
  /// Empty name and rate 0 if no element has one.
  struct FastestElement {
    std::string name;
    double rate_1_s = 0;
  };
  FastestElement fastestElement() const;

  /// The control loops of the elements (DirectElement::controlLoopCount; a
  /// controlled AMB's x and y), in the elements' force order, for the
  /// loop-at-a-time linear analysis (LoopStabilityMargins.h): the element,
  /// the loop's name and the size of its signal.
  struct ControlLoop {
    std::string element;
    std::string loop;
    double scale = 1;
  };
  std::vector<ControlLoop> controlLoops() const;
  /// The controller output u of control loop i (controlLoops() order) at
  /// state y, before the injection [A].
  double controlLoopOutput(int i, const Eigen::VectorXd& y) const;
  /// Adds value to loop i's command from now on (0, the default, is the
  /// model itself); for the linearisation's input matrix only.
  void setControlLoopInjection(int i, double value);

 private:
  /// The element and its own loop number of control loop i.
  std::pair<DirectElement*, int> controlLoop(int i) const;
  struct Body {
    std::string name;
    double mass_kg, inertia_kg_m2, eccentricity_m;
    double initial_spin_rad_s;
    double unbalance_phase_rad = 0;
  };
  struct Housing {
    std::string name;
    double mass_kg, diametral_inertia_kg_m2, position_m;
  };
  void addGeneralizedForce(int body, double fx, double fy, double torque) const;
  /// Whether y is bit for bit the state of the last derivatives() call and
  /// no failure or injection changed the elements since: then what that
  /// call evaluated (the contacts' lastSample(), last_sin_ / last_cos_)
  /// is what evaluating at y again would give.
  bool isLastEvaluatedState(const Eigen::VectorXd& y) const;
  /// Whether derivatives() computes body k's unbalance phase sin and cos in
  /// its body loop (and so records them).
  bool recordsPhase(int k) const;
  /// kineticEnergy (dydt null) or kineticEnergyAndPower; one body loop, each
  /// sum in the order of the original two passes so that both are unchanged.
  KineticEnergyAndPower kineticTerms(const Eigen::VectorXd& y, const Eigen::VectorXd* dydt) const;
  void setUpFlexibleRotor(const ModelDescription& model);
  void setUpHousings();
  void housingDerivatives(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;
  /// Beam, tilt and gyroscopic forces of the flexible rotor into the
  /// generalized forces; then the nodes' lateral and tilt accelerations.
  void addBeamForces(const Eigen::VectorXd& y) const;
  void flexibleAccelerations(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;
  void setUpModalReduction(const ModelDescription& model);
  /// The node accelerations of the reduced rotor (spin, lateral and tilt).
  void reducedAccelerations(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;
  /// A shaft element's coordinates in y, through its DOF map (nodes are
  /// bodies 0 .. n-1, their tilts at tiltOffset).
  BeamCoordinates beamCoordinates(const ShaftBeamElement& beam, const Eigen::VectorXd& y) const;

  int station_count_ = 0;
  int body_count_ = 0;
  Eigen::Index state_size_ = 0;
  double gx_ = 0, gy_ = 0;
  double smallest_clearance_m_ = 1e-3;
  std::vector<Body> bodies_;
  StateLayout layout_;
  // Every force element (DirectElement.h), in the order their forces are
  // summed; the same in the order of their output channels; the contacts.
  std::vector<std::unique_ptr<DirectElement>> elements_;
  std::vector<const DirectElement*> channel_elements_;
  std::vector<const RingContactElement*> contacts_;
  std::vector<OutputChannel> channels_;
  std::vector<std::size_t> channel_first_;  // per channel element, then the beams' first
  bool beam_moments_ = false;               // the beams' channels follow, then the housings'
  // Generalized forces (Q_x, Q_y, Q_theta) per body, preallocated so that
  // derivatives() never allocates; mutable because it is scratch space.
  mutable Eigen::VectorXd generalized_force_;
  // The last derivatives() call: a bit copy of its state, whether it ran to
  // the end with the elements as they are now, and the sin and cos of each
  // unbalance phase its body loop computed (recordsPhase). Mutable: a record
  // of the evaluation, as the scratch above.
  mutable Eigen::VectorXd last_state_;
  mutable bool last_state_valid_ = false;
  mutable std::vector<double> last_sin_, last_cos_;

  // Flexible rotor (node_count_ = 0: the paper's lumped form).
  int node_count_ = 0;
  Eigen::Index tilt_offset_ = 0;
  bool consistent_mass_ = false;
  bool start_at_equilibrium_ = false;
  double rotor_length_m_ = 1;
  std::vector<double> node_diametral_inertia_;
  // The shaft: its beam elements and its assembled M (the consistent mass,
  // with the disks), K and torsion stiffness, built once from the mesh.
  std::optional<RotorLinearModel> shaft_;
  Eigen::LLT<Eigen::MatrixXd> consistent_mass_factor_;  // of shaft_->mass(), consistent only
  Eigen::VectorXd consistent_gravity_;               // 4n, consistent only
  std::vector<NodeMatrix> disk_gyroscopic_;          // per node, consistent only
  mutable Eigen::VectorXd tilt_force_;               // 2n: moments about x and y
  mutable Eigen::VectorXd lateral_scratch_;          // 4n
  mutable Eigen::VectorXd lateral_product_;          // 4n

  Eigen::Index housing_offset_ = 0;
  std::vector<Housing> housings_;
  mutable Eigen::VectorXd housing_force_;  // (Fx, Fy, M_x, M_y) per housing

  // Modal reduction: Phi (4n x r) and Phi^T stored apart so that both
  // products run over contiguous memory; M Phi for the equilibrium residuals.
  bool reduced_ = false;
  double cutoff_rad_s_ = 0;
  int lateral_modes_kept_ = 0;
  Eigen::MatrixXd lateral_basis_, lateral_basis_transposed_, lateral_mass_basis_;
  Eigen::VectorXd lateral_frequencies_;
  Eigen::MatrixXd torsional_basis_, torsional_basis_transposed_;  // n x s
  Eigen::VectorXd torsional_frequencies_;
  mutable Eigen::VectorXd modal_scratch_;      // r
  mutable Eigen::VectorXd torsion_force_;      // n
  mutable Eigen::VectorXd torsion_modal_;      // s
  mutable Eigen::VectorXd torsion_acceleration_;  // n
};

/// Receives the full state at every output sample (after the sample was
/// recorded, before events at that time act), e.g. to evaluate energy.
using StateObserver =
    std::function<void(double time_s, const Eigen::VectorXd& y, const DirectFormulation& formulation)>;

/// simulateDirect() with an observer of the full state at every output time.
Trajectory simulateDirectObserved(const ModelDescription& model, const StateObserver& observer,
                                  const ProgressCallback& progress = {});

}  // namespace rotordrop::direct
