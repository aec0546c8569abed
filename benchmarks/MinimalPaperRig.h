#pragma once
// A minimal hand-coded loop of the paper rig's equations: the same laws as
// docs/theory.md and the direct formulation, but with the topology of the
// paper rig (M1 M2 M3 on one shaft, races under M1 and M3, AMBs at M1 and
// M3, the fluid film and the fixed journal bore at M2) written out by hand,
// plain arrays, no Eigen, no element lists, no failure bookkeeping beyond one
// flag per element. It is the floor that the general formulation's overhead
// is measured against; it is not used by the library.

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop::benchmarks {

/// The paper rig as fixed-size arrays; state = 5 bodies x (x, y, theta) then
/// their rates, then (s, sigma) for contact1, contact3 and jb_bore.
class MinimalPaperRig {
 public:
  static constexpr int kBodies = 5, kStates = 36;
  using State = std::array<double, kStates>;

  explicit MinimalPaperRig(const ModelDescription& m) {
    if (m.stations.size() != 3 || m.races.size() != 2 || m.ring_contacts.size() != 3 ||
        m.magnetic_bearings.size() != 2 || m.fluid_film_bearings.size() != 1 || m.race_supports.size() != 2 ||
        m.shaft_couplings.size() != 1)
      throw std::invalid_argument("MinimalPaperRig: not the paper rig's topology");
    for (int k = 0; k < 3; ++k) {
      mass_[k] = m.stations[k].mass_kg;
      inertia_[k] = m.stations[k].polar_inertia_kg_m2;
      ecc_[k] = m.stations[k].unbalance_eccentricity_m;
      spin0_[k] = m.stations[k].initial_spin_rad_s;
    }
    for (int k = 0; k < 2; ++k) {
      mass_[3 + k] = m.races[k].mass_kg;
      inertia_[3 + k] = m.races[k].polar_inertia_kg_m2;
      ecc_[3 + k] = 0;
      spin0_[3 + k] = m.races[k].initial_spin_rad_s;
    }
    gx_ = m.gravity_m_s2[0];
    gy_ = m.gravity_m_s2[1];
    const auto& f = m.fluid_film_bearings[0];
    film_ = {f.kxx_N_m, f.kxy_N_m, f.kyx_N_m, f.kyy_N_m, f.cxx_N_s_m, f.cxy_N_s_m, f.cyx_N_s_m, f.cyy_N_s_m};
    amb_k_ = m.magnetic_bearings[0].stiffness_N_m;
    amb_c_ = m.magnetic_bearings[0].damping_N_s_m;
    const auto& s = m.shaft_couplings[0];
    ks_ = s.bending_stiffness_N_m;
    cs_ = s.bending_damping_N_s_m;
    kt_ = s.torsional_stiffness_N_m_rad;
    ct_ = s.torsional_damping_N_m_s_rad;
    for (int k = 0; k < 2; ++k) {
      const auto& r = m.race_supports[k];
      kb_[k] = r.stiffness_N_m;
      cb_[k] = r.damping_N_s_m;
      cbt_[k] = r.torsional_damping_N_m_s_rad;
      mu_brg_[k] = r.drag_coefficient;
      drag_radius_[k] = r.drag_radius_m > 0 ? r.drag_radius_m : m.ringRadius(m.ring_contacts[k == 0 ? 0 : 1]);
    }
    for (int j = 0; j < 3; ++j) {
      const auto& c = m.ring_contacts[j];
      if (c.normal_law != NormalForceLaw::LinearSpringDamper || c.friction_law != FrictionLaw::ElasticStickSlip)
        throw std::invalid_argument("MinimalPaperRig: only the linear law with stick-slip friction");
      contact_[j] = {c.radial_clearance_m, m.stations[m.stationIndex(c.station)].shaft_radius_m,
                     c.contact_stiffness, c.contact_damping_N_s_m, c.static_friction, c.kinetic_friction,
                     c.stick_stiffness_N_m, c.stick_damping_N_s_m, c.slip_transition_time_s};
    }
    // Contact order in the paper rig file: contact1 (M1, race1), contact3 (M3, race3), jb_bore (M2, fixed).
    if (m.ring_contacts[0].station != m.stations[0].name || m.ring_contacts[1].station != m.stations[2].name ||
        !m.ring_contacts[2].race.empty())
      throw std::invalid_argument("MinimalPaperRig: contacts not in the paper rig's order");
    for (const auto& failure : m.failures)
      for (const auto& name : failure.elements) {
        if (name == m.magnetic_bearings[0].name || name == m.magnetic_bearings[1].name) amb_fail_s_ = failure.time_s;
        else if (name == f.name) film_fail_s_ = failure.time_s;
        else throw std::invalid_argument("MinimalPaperRig: only AMB and film failures");
      }
  }

  State initialState() const {
    State y{};
    for (int k = 0; k < kBodies; ++k) y[15 + 3 * k + 2] = spin0_[k];
    return y;
  }

  /// Fixed-step RK4 from 0 to end_s with step h, the failures applied at
  /// their times (which must be multiples of h, as in the paper). Returns the
  /// final state; counts right-hand-side evaluations.
  State run(double end_s, double h, long long& rhs_evaluations) {
    State y = initialState(), k1, k2, k3, k4, stage;
    const long long steps = std::llround(end_s / h);
    const long long amb_step = std::llround(amb_fail_s_ / h), film_step = std::llround(film_fail_s_ / h);
    amb_on_ = film_on_ = true;
    for (long long i = 0; i < steps; ++i) {
      if (i == amb_step) amb_on_ = false;
      if (i == film_step) film_on_ = false;
      rates(y, k1);
      for (int n = 0; n < kStates; ++n) stage[n] = y[n] + 0.5 * h * k1[n];
      rates(stage, k2);
      for (int n = 0; n < kStates; ++n) stage[n] = y[n] + 0.5 * h * k2[n];
      rates(stage, k3);
      for (int n = 0; n < kStates; ++n) stage[n] = y[n] + h * k3[n];
      rates(stage, k4);
      for (int n = 0; n < kStates; ++n) y[n] += h / 6.0 * (k1[n] + 2 * k2[n] + 2 * k3[n] + k4[n]);
      rhs_evaluations += 4;
    }
    return y;
  }

  /// Sets the AMB and film failure flags as after the drop (for timing rates() alone).
  void setDropped() { amb_on_ = film_on_ = false; }

  /// dy/dt; positions y[0..14], rates y[15..29], friction states y[30..35].
  void rates(const State& y, State& dy) const {
    const double* q = y.data();
    const double* u = y.data() + 15;
    double Q[15] = {};
    for (int n = 0; n < 15; ++n) dy[n] = u[n];
    // Fluid film at M2 (body 1).
    if (film_on_) {
      Q[3] -= film_[0] * q[3] + film_[1] * q[4] + film_[4] * u[3] + film_[5] * u[4];
      Q[4] -= film_[2] * q[3] + film_[3] * q[4] + film_[6] * u[3] + film_[7] * u[4];
    }
    // AMBs at M1 and M3 (bodies 0, 2).
    if (amb_on_)
      for (int b : {0, 2}) {
        Q[3 * b] -= amb_k_ * q[3 * b] + amb_c_ * u[3 * b];
        Q[3 * b + 1] -= amb_k_ * q[3 * b + 1] + amb_c_ * u[3 * b + 1];
      }
    // Shaft: one bending triple (0, 1, 2), torsion (0, 1) and (1, 2).
    for (int a = 0; a < 2; ++a) {
      const double f = ks_ * (q[a] - 2 * q[3 + a] + q[6 + a]) + cs_ * (u[a] - 2 * u[3 + a] + u[6 + a]);
      Q[a] -= f;
      Q[3 + a] += 2 * f;
      Q[6 + a] -= f;
    }
    for (int a = 0; a < 2; ++a) {
      const double t = -kt_ * (q[3 * a + 2] - q[3 * a + 5]) - ct_ * (u[3 * a + 2] - u[3 * a + 5]);
      Q[3 * a + 2] += t;
      Q[3 * a + 5] -= t;
    }
    // Race supports (bodies 3, 4).
    for (int k = 0; k < 2; ++k) {
      const int b = 3 + k;
      const double fx = -kb_[k] * q[3 * b] - cb_[k] * u[3 * b], fy = -kb_[k] * q[3 * b + 1] - cb_[k] * u[3 * b + 1];
      const double w = u[3 * b + 2];
      Q[3 * b] += fx;
      Q[3 * b + 1] += fy;
      Q[3 * b + 2] += -cbt_[k] * w - mu_brg_[k] * std::sqrt(fx * fx + fy * fy) * drag_radius_[k] * w /
                                         std::sqrt(w * w + 1e-4);
    }
    // Contacts: (shaft, ring) = (0, 3), (2, 4), (1, fixed).
    const int shaft_of[3] = {0, 2, 1}, ring_of[3] = {3, 4, -1};
    for (int j = 0; j < 3; ++j) {
      const Contact& c = contact_[j];
      const int s = shaft_of[j], r = ring_of[j];
      double rx = q[3 * s], ry = q[3 * s + 1], vx = u[3 * s], vy = u[3 * s + 1], wr = 0;
      if (r >= 0) {
        rx -= q[3 * r];
        ry -= q[3 * r + 1];
        vx -= u[3 * r];
        vy -= u[3 * r + 1];
        wr = u[3 * r + 2];
      }
      const double d = std::sqrt(rx * rx + ry * ry);
      const double nx = d > 1e-15 ? rx / d : 1.0, ny = d > 1e-15 ? ry / d : 0.0;
      const double delta = d - c.clearance, delta_rate = nx * vx + ny * vy;
      const double arm_s = c.radius - 0.5 * delta, arm_r = c.radius + c.clearance + 0.5 * delta;
      const double v = -ny * vx + nx * vy + u[3 * s + 2] * arm_s - wr * arm_r;
      double normal = delta > 0 ? c.kc * delta + c.cc * delta_rate : 0.0;
      if (normal < 0) normal = 0;
      const double bristle = y[30 + 2 * j], sigma = y[31 + 2 * j];
      const double limit = (c.mu_s - (c.mu_s - c.mu_d) * sigma) * normal;
      const double demand = c.kt * bristle + c.ct * v;
      const double held = demand > limit ? limit : (demand < -limit ? -limit : demand);
      dy[30 + 2 * j] = (held - c.kt * bristle) / c.ct;
      dy[31 + 2 * j] = ((std::fabs(demand) > limit ? 1.0 : 0.0) - sigma) / c.tau;
      const double ft = -held;
      const double fx = -normal * nx - ft * ny, fy = -normal * ny + ft * nx;
      Q[3 * s] += fx;
      Q[3 * s + 1] += fy;
      Q[3 * s + 2] += arm_s * ft;
      if (r >= 0) {
        Q[3 * r] -= fx;
        Q[3 * r + 1] -= fy;
        Q[3 * r + 2] -= arm_r * ft;
      }
    }
    // Accelerations (J th'' = Q_th + e (Q_x sin th - Q_y cos th)).
    for (int b = 0; b < kBodies; ++b) {
      const double m = mass_[b], e = ecc_[b], w = u[3 * b + 2];
      const double qx = Q[3 * b], qy = Q[3 * b + 1], qt = Q[3 * b + 2];
      if (e != 0) {
        const double sn = std::sin(q[3 * b + 2]), cs = std::cos(q[3 * b + 2]);
        const double alpha = (qt + e * (qx * sn - qy * cs)) / inertia_[b];
        dy[15 + 3 * b] = qx / m + gx_ + e * (alpha * sn + w * w * cs);
        dy[16 + 3 * b] = qy / m + gy_ + e * (-alpha * cs + w * w * sn);
        dy[17 + 3 * b] = alpha;
      } else {
        dy[15 + 3 * b] = qx / m + gx_;
        dy[16 + 3 * b] = qy / m + gy_;
        dy[17 + 3 * b] = qt / inertia_[b];
      }
    }
  }

 private:
  struct Contact {
    double clearance, radius, kc, cc, mu_s, mu_d, kt, ct, tau;
  };
  double mass_[kBodies], inertia_[kBodies], ecc_[kBodies], spin0_[kBodies];
  double gx_ = 0, gy_ = 0;
  std::array<double, 8> film_{};
  double amb_k_ = 0, amb_c_ = 0, ks_ = 0, cs_ = 0, kt_ = 0, ct_ = 0;
  double kb_[2], cb_[2], cbt_[2], mu_brg_[2], drag_radius_[2];
  Contact contact_[3];
  double amb_fail_s_ = 1e300, film_fail_s_ = 1e300;
  bool amb_on_ = true, film_on_ = true;
};

}  // namespace rotordrop::benchmarks
