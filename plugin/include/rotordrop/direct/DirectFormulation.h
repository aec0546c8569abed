#pragma once
// The direct formulation: the paper's state-space equations of motion
// (eqs. 4-22 with the corrections of docs/theory.md), written from the
// equations on Eigen vectors. No Simbody types appear here; the only thing
// shared with the Simbody plugin is the ModelDescription.
//
// Derivation of the body equations (including the Lagrangian check of the
// unbalance terms of the paper's eq. 4): docs/direct-formulation.md.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop::direct {

/// Kinematics and forces of one ring contact at one state, exactly as
/// docs/theory.md defines them (contact point midway between the surfaces).
struct ContactEvaluation {
  double penetration_m = 0;        // delta = d - c (negative: open gap)
  double penetration_rate_m_s = 0; // n . (v_shaft - v_ring)
  double normal_x = 1, normal_y = 0;  // n, from ring centre towards shaft centre
  double normal_force_N = 0;       // N >= 0
  double friction_force_N = 0;     // F_t on the shaft along t = (-n_y, n_x)
  double slip_velocity_m_s = 0;    // shaft surface relative to ring surface along t
  double shaft_arm_m = 0;          // a_s = R - delta/2
  double ring_arm_m = 0;           // a_r = R + c + delta/2
  double bristle_rate_m_s = 0;     // ds/dt (stick-slip only)
  double sliding_rate_1_s = 0;     // dsigma/dt (stick-slip only)
};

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
  /// friction states zero.
  Eigen::VectorXd initialState() const;

  /// f(t, y). t is unused by the laws themselves (the model is autonomous
  /// between failure times) but kept for the integrators' interface.
  void derivatives(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;

  /// Sets the failure flag of a named element; from now on it applies no
  /// force and its internal states stop evolving. Returns false if no
  /// element has that name.
  bool failElement(const std::string& name);
  bool isFailed(const std::string& name) const;

  /// Moves the geometric centre of a body by (dx, dy), velocities unchanged.
  void shiftBody(Eigen::VectorXd& y, int body, double dx_m, double dy_m) const;

  /// Contact kinematics and forces of contact j at state y.
  ContactEvaluation evaluateContact(int j, const Eigen::VectorXd& y) const;

  /// Trajectory sample of state y at time t (positions, spins, contacts).
  TrajectorySample sample(double t, const Eigen::VectorXd& y) const;
  /// The same into an existing sample, reusing its storage (no allocation
  /// once it has the model's sizes): for the per-step record.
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

  /// Absolute size of each state component (clearance-scaled lengths, a
  /// free-fall speed through the clearance, one radian, the initial spin),
  /// used by adaptive integrators to turn a relative accuracy into per
  /// component tolerances.
  Eigen::VectorXd stateScales() const;

  /// The smallest radial clearance of the model's contacts (1 mm if none).
  double smallestClearance() const { return smallest_clearance_m_; }

 private:
  struct Body {
    std::string name;
    double mass_kg, inertia_kg_m2, eccentricity_m;
    double initial_spin_rad_s;
  };
  struct FluidFilm {
    std::string name;
    int body;
    double k[4], c[4];  // xx, xy, yx, yy
    bool failed = false;
  };
  struct Magnetic {
    std::string name;
    int body;
    double k, c;
    bool failed = false;
  };
  struct Coupling {
    std::string name;
    std::vector<int> chain;
    double ks, cs, kt, ct;
    bool failed = false;
  };
  struct Support {
    std::string name;
    int body;
    double k, c, ct, drag_coefficient, drag_radius_m;
    bool failed = false;
  };
  struct Contact {
    std::string name;
    int shaft;
    int ring;  // -1: fixed ring in the housing
    double clearance_m, shaft_radius_m;
    NormalForceLaw normal_law;
    double kc, exponent, cc, alpha;
    FrictionLaw friction_law;
    double mu_s, mu_d, kt, ct, tau_s, v_stribeck;
    Eigen::Index friction_state = -1;  // offset of (s, sigma) in y, or -1
    bool failed = false;
  };

  void addGeneralizedForce(int body, double fx, double fy, double torque) const;

  int station_count_ = 0;
  int body_count_ = 0;
  Eigen::Index state_size_ = 0;
  double gx_ = 0, gy_ = 0;
  double smallest_clearance_m_ = 1e-3;
  std::vector<Body> bodies_;
  std::vector<FluidFilm> films_;
  std::vector<Magnetic> magnets_;
  std::vector<Coupling> couplings_;
  std::vector<Support> supports_;
  std::vector<Contact> contacts_;
  // Generalized forces (Q_x, Q_y, Q_theta) per body, preallocated so that
  // derivatives() never allocates; mutable because it is scratch space.
  mutable Eigen::VectorXd generalized_force_;
};

/// Receives the full state at every output sample (after the sample was
/// recorded, before events at that time act), e.g. to evaluate energy.
using StateObserver =
    std::function<void(double time_s, const Eigen::VectorXd& y, const DirectFormulation& formulation)>;

/// simulateDirect() with an observer of the full state at every output time.
Trajectory simulateDirectObserved(const ModelDescription& model, const StateObserver& observer,
                                  const ProgressCallback& progress = {});

}  // namespace rotordrop::direct
