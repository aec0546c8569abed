#include "rotordrop/direct/DirectFormulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotordrop::direct {
namespace {

// Below this centre distance the contact normal is undefined; the gap is
// then open by (almost) the whole clearance, so no force depends on the
// choice, and we take the gravity-free convention n = +x.
constexpr double kCoincidentCentres_m = 1e-15;
// Regularization of the sign of the race spin in the rolling drag torque.
constexpr double kDragSpinRegularization_rad_s = 0.01;

int requireBody(const ModelDescription& model, const std::string& name,
                const std::string& element, bool station_only) {
  const int station = model.stationIndex(name);
  if (station >= 0) return station;
  if (!station_only) {
    const int race = model.raceIndex(name);
    if (race >= 0) return static_cast<int>(model.stations.size()) + race;
  }
  throw std::invalid_argument("direct formulation: element '" + element +
                              "' names unknown " + (station_only ? "station" : "body") +
                              " '" + name + "'");
}

double saturate(double value, double limit) { return std::min(limit, std::max(-limit, value)); }

}  // namespace

DirectFormulation::DirectFormulation(const ModelDescription& model) {
  station_count_ = static_cast<int>(model.stations.size());
  body_count_ = station_count_ + static_cast<int>(model.races.size());
  gx_ = model.gravity_m_s2[0];
  gy_ = model.gravity_m_s2[1];

  for (const auto& s : model.stations)
    bodies_.push_back({s.name, s.mass_kg, s.polar_inertia_kg_m2, s.unbalance_eccentricity_m,
                       s.initial_spin_rad_s});
  for (const auto& r : model.races)
    bodies_.push_back({r.name, r.mass_kg, r.polar_inertia_kg_m2, 0.0, r.initial_spin_rad_s});
  for (const auto& b : bodies_)
    if (!(b.mass_kg > 0) || !(b.inertia_kg_m2 > 0))
      throw std::invalid_argument("direct formulation: body '" + b.name +
                                  "' needs positive mass and polar inertia");

  for (const auto& f : model.fluid_film_bearings) {
    FluidFilm e{f.name, requireBody(model, f.station, f.name, true),
                {f.kxx_N_m, f.kxy_N_m, f.kyx_N_m, f.kyy_N_m},
                {f.cxx_N_s_m, f.cxy_N_s_m, f.cyx_N_s_m, f.cyy_N_s_m}};
    films_.push_back(e);
  }
  for (const auto& m : model.magnetic_bearings)
    magnets_.push_back({m.name, requireBody(model, m.station, m.name, true), m.stiffness_N_m,
                        m.damping_N_s_m});
  for (const auto& c : model.shaft_couplings) {
    Coupling e{c.name, {}, c.bending_stiffness_N_m, c.bending_damping_N_s_m,
               c.torsional_stiffness_N_m_rad, c.torsional_damping_N_m_s_rad};
    for (const auto& name : c.stations) e.chain.push_back(requireBody(model, name, c.name, true));
    couplings_.push_back(e);
  }
  for (const auto& s : model.race_supports) {
    const int race = model.raceIndex(s.race);
    if (race < 0)
      throw std::invalid_argument("direct formulation: race support '" + s.name +
                                  "' names unknown race '" + s.race + "'");
    double drag_radius = s.drag_radius_m;
    if (!(drag_radius > 0))  // theory.md: defaults to the inner radius of the ring the race forms
      for (const auto& c : model.ring_contacts)
        if (c.race == s.race) {
          drag_radius = model.ringRadius(c);
          break;
        }
    supports_.push_back({s.name, station_count_ + race, s.stiffness_N_m, s.damping_N_s_m,
                         s.torsional_damping_N_m_s_rad, s.drag_coefficient, drag_radius});
  }

  Eigen::Index next_state = 6 * body_count_;
  for (const auto& c : model.ring_contacts) {
    Contact e;
    e.name = c.name;
    e.shaft = requireBody(model, c.station, c.name, true);
    e.ring = -1;
    if (!c.race.empty()) {
      const int race = model.raceIndex(c.race);
      if (race < 0)
        throw std::invalid_argument("direct formulation: contact '" + c.name +
                                    "' names unknown race '" + c.race + "'");
      e.ring = station_count_ + race;
    }
    e.clearance_m = c.radial_clearance_m;
    e.shaft_radius_m = model.stations[e.shaft].shaft_radius_m;
    e.normal_law = c.normal_law;
    e.kc = c.contact_stiffness;
    e.exponent = c.normal_law == NormalForceLaw::LinearSpringDamper ? 1.0 : c.hertz_exponent;
    e.cc = c.contact_damping_N_s_m;
    e.alpha = c.hunt_crossley_damping_s_m;
    e.friction_law = c.friction_law;
    e.mu_s = c.static_friction;
    e.mu_d = c.kinetic_friction;
    e.kt = c.stick_stiffness_N_m;
    e.ct = c.stick_damping_N_s_m;
    e.tau_s = c.slip_transition_time_s;
    e.v_stribeck = c.stribeck_velocity_m_s;
    if (e.friction_law == FrictionLaw::ElasticStickSlip) {
      if (!(e.kt > 0) || !(e.ct > 0) || !(e.tau_s > 0))
        throw std::invalid_argument("direct formulation: stick-slip contact '" + c.name +
                                    "' needs positive stick stiffness, damping and transition time");
      e.friction_state = next_state;
      next_state += 2;
    }
    contacts_.push_back(e);
  }
  state_size_ = next_state;

  if (!contacts_.empty()) {
    smallest_clearance_m_ = contacts_.front().clearance_m;
    for (const auto& c : contacts_) smallest_clearance_m_ = std::min(smallest_clearance_m_, c.clearance_m);
    if (!(smallest_clearance_m_ > 0)) smallest_clearance_m_ = 1e-3;
  }
  generalized_force_ = Eigen::VectorXd::Zero(3 * body_count_);
}

int DirectFormulation::bodyIndex(const std::string& name) const {
  for (int k = 0; k < body_count_; ++k)
    if (bodies_[k].name == name) return k;
  return -1;
}

Eigen::VectorXd DirectFormulation::initialState() const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(state_size_);
  for (int k = 0; k < body_count_; ++k) y[velocityOffset(k) + 2] = bodies_[k].initial_spin_rad_s;
  return y;
}

bool DirectFormulation::failElement(const std::string& name) {
  bool found = false;
  auto mark = [&](auto& elements) {
    for (auto& e : elements)
      if (e.name == name) e.failed = found = true;
  };
  mark(films_);
  mark(magnets_);
  mark(couplings_);
  mark(supports_);
  mark(contacts_);
  return found;
}

bool DirectFormulation::isFailed(const std::string& name) const {
  bool failed = false;
  auto look = [&](const auto& elements) {
    for (const auto& e : elements)
      if (e.name == name) failed = failed || e.failed;
  };
  look(films_);
  look(magnets_);
  look(couplings_);
  look(supports_);
  look(contacts_);
  return failed;
}

void DirectFormulation::shiftBody(Eigen::VectorXd& y, int body, double dx_m, double dy_m) const {
  y[positionOffset(body)] += dx_m;
  y[positionOffset(body) + 1] += dy_m;
}

void DirectFormulation::addGeneralizedForce(int body, double fx, double fy, double torque) const {
  generalized_force_[3 * body] += fx;
  generalized_force_[3 * body + 1] += fy;
  generalized_force_[3 * body + 2] += torque;
}

ContactEvaluation DirectFormulation::evaluateContact(int j, const Eigen::VectorXd& y) const {
  const Contact& c = contacts_[j];
  ContactEvaluation out;
  const Eigen::Index qs = positionOffset(c.shaft), us = velocityOffset(c.shaft);
  double rx = y[qs], ry = y[qs + 1];
  double vx = y[us], vy = y[us + 1];
  const double shaft_spin = y[us + 2];
  double ring_spin = 0;
  if (c.ring >= 0) {
    const Eigen::Index qr = positionOffset(c.ring), ur = velocityOffset(c.ring);
    rx -= y[qr];
    ry -= y[qr + 1];
    vx -= y[ur];
    vy -= y[ur + 1];
    ring_spin = y[ur + 2];
  }
  const double d = std::hypot(rx, ry);
  double nx = 1, ny = 0;
  if (d > kCoincidentCentres_m) {
    nx = rx / d;
    ny = ry / d;
  }
  const double tx = -ny, ty = nx;
  const double delta = d - c.clearance_m;
  const double delta_rate = nx * vx + ny * vy;
  out.penetration_m = delta;
  out.penetration_rate_m_s = delta_rate;
  out.normal_x = nx;
  out.normal_y = ny;
  out.shaft_arm_m = c.shaft_radius_m - 0.5 * delta;
  out.ring_arm_m = c.shaft_radius_m + c.clearance_m + 0.5 * delta;
  out.slip_velocity_m_s =
      tx * vx + ty * vy + shaft_spin * out.shaft_arm_m - ring_spin * out.ring_arm_m;
  if (c.failed) return out;  // no force, states frozen (rates zero)

  double normal = 0;
  if (delta > 0) {
    switch (c.normal_law) {
      case NormalForceLaw::LinearSpringDamper:
        normal = c.kc * delta + c.cc * delta_rate;
        break;
      case NormalForceLaw::HertzViscous:
        normal = c.kc * std::pow(delta, c.exponent) + c.cc * delta_rate;
        break;
      case NormalForceLaw::HertzHuntCrossley:
        normal = c.kc * std::pow(delta, c.exponent) * (1.0 + 1.5 * c.alpha * delta_rate);
        break;
    }
    normal = std::max(0.0, normal);
  }
  out.normal_force_N = normal;

  const double v = out.slip_velocity_m_s;
  switch (c.friction_law) {
    case FrictionLaw::None:
      break;
    case FrictionLaw::Stribeck: {
      const double ratio = v / c.v_stribeck;
      out.friction_force_N = -normal * std::tanh(4.0 * ratio) *
                             (c.mu_d + (c.mu_s - c.mu_d) * std::exp(-ratio * ratio));
      break;
    }
    case FrictionLaw::ElasticStickSlip: {
      const double s = y[c.friction_state], sigma = y[c.friction_state + 1];
      const double mu_eff = c.mu_s - (c.mu_s - c.mu_d) * sigma;
      const double limit = mu_eff * normal;
      const double demand = c.kt * s + c.ct * v;
      const double transmitted = saturate(demand, limit);
      out.friction_force_N = -transmitted;
      out.bristle_rate_m_s = (transmitted - c.kt * s) / c.ct;
      const double sigma_target = std::abs(demand) > limit ? 1.0 : 0.0;
      out.sliding_rate_1_s = (sigma_target - sigma) / c.tau_s;
      break;
    }
  }
  return out;
}

void DirectFormulation::derivatives(double /*t*/, const Eigen::VectorXd& y,
                                    Eigen::VectorXd& dydt) const {
  const Eigen::Index nq = 3 * body_count_;
  dydt.head(nq) = y.segment(nq, nq);  // q' = u
  generalized_force_.setZero();

  for (const auto& f : films_) {
    if (f.failed) continue;
    const Eigen::Index q = positionOffset(f.body), u = velocityOffset(f.body);
    const double x = y[q], yy = y[q + 1], vx = y[u], vy = y[u + 1];
    addGeneralizedForce(f.body, -(f.k[0] * x + f.k[1] * yy) - (f.c[0] * vx + f.c[1] * vy),
                        -(f.k[2] * x + f.k[3] * yy) - (f.c[2] * vx + f.c[3] * vy), 0.0);
  }
  for (const auto& m : magnets_) {
    if (m.failed) continue;
    const Eigen::Index q = positionOffset(m.body), u = velocityOffset(m.body);
    addGeneralizedForce(m.body, -m.k * y[q] - m.c * y[u], -m.k * y[q + 1] - m.c * y[u + 1], 0.0);
  }
  for (const auto& c : couplings_) {
    if (c.failed) continue;
    const std::size_t n = c.chain.size();
    for (std::size_t i = 0; i + 2 < n; ++i) {  // bending on consecutive triples
      const int a = c.chain[i], b = c.chain[i + 1], e = c.chain[i + 2];
      const Eigen::Index qa = positionOffset(a), qb = positionOffset(b), qe = positionOffset(e);
      const Eigen::Index ua = velocityOffset(a), ub = velocityOffset(b), ue = velocityOffset(e);
      const double fx = c.ks * (y[qa] - 2 * y[qb] + y[qe]) + c.cs * (y[ua] - 2 * y[ub] + y[ue]);
      const double fy = c.ks * (y[qa + 1] - 2 * y[qb + 1] + y[qe + 1]) +
                        c.cs * (y[ua + 1] - 2 * y[ub + 1] + y[ue + 1]);
      addGeneralizedForce(a, -fx, -fy, 0.0);
      addGeneralizedForce(b, 2 * fx, 2 * fy, 0.0);
      addGeneralizedForce(e, -fx, -fy, 0.0);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {  // torsion between neighbours
      const int a = c.chain[i], b = c.chain[i + 1];
      const double torque_a = -c.kt * (y[positionOffset(a) + 2] - y[positionOffset(b) + 2]) -
                              c.ct * (y[velocityOffset(a) + 2] - y[velocityOffset(b) + 2]);
      addGeneralizedForce(a, 0.0, 0.0, torque_a);
      addGeneralizedForce(b, 0.0, 0.0, -torque_a);
    }
  }
  for (const auto& s : supports_) {
    if (s.failed) continue;
    const Eigen::Index q = positionOffset(s.body), u = velocityOffset(s.body);
    const double fx = -s.k * y[q] - s.c * y[u];
    const double fy = -s.k * y[q + 1] - s.c * y[u + 1];
    const double spin = y[u + 2];
    const double sign = spin / std::sqrt(spin * spin + kDragSpinRegularization_rad_s *
                                                           kDragSpinRegularization_rad_s);
    const double torque =
        -s.ct * spin - s.drag_coefficient * std::hypot(fx, fy) * s.drag_radius_m * sign;
    addGeneralizedForce(s.body, fx, fy, torque);
  }
  for (int j = 0; j < contactCount(); ++j) {
    const Contact& c = contacts_[j];
    const ContactEvaluation e = evaluateContact(j, y);
    if (c.friction_state >= 0) {
      dydt[c.friction_state] = e.bristle_rate_m_s;  // zero when failed
      dydt[c.friction_state + 1] = e.sliding_rate_1_s;
    }
    if (c.failed) continue;
    const double tx = -e.normal_y, ty = e.normal_x;
    // Force on the shaft at the contact point: -N n + F_t t; torque a_s F_t.
    const double fx = -e.normal_force_N * e.normal_x + e.friction_force_N * tx;
    const double fy = -e.normal_force_N * e.normal_y + e.friction_force_N * ty;
    addGeneralizedForce(c.shaft, fx, fy, e.shaft_arm_m * e.friction_force_N);
    if (c.ring >= 0) addGeneralizedForce(c.ring, -fx, -fy, -e.ring_arm_m * e.friction_force_N);
  }

  // Body accelerations from the Lagrange equations (docs/direct-formulation.md):
  //   m (x'' - e th'' sin th - e th'^2 cos th) = Qx + m gx
  //   m (y'' + e th'' cos th - e th'^2 sin th) = Qy + m gy
  //   (J + m e^2) th'' + m e (-x'' sin th + y'' cos th) = Qth + m e (-gx sin th + gy cos th)
  // Eliminating x'' and y'' from the third equation leaves the torque about
  // the centre of mass: J th'' = Qth + e (Qx sin th - Qy cos th).
  for (int k = 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double qx = generalized_force_[3 * k], qy = generalized_force_[3 * k + 1];
    const double qt = generalized_force_[3 * k + 2];
    double ax = qx / b.mass_kg + gx_, ay = qy / b.mass_kg + gy_, alpha = qt / b.inertia_kg_m2;
    if (b.eccentricity_m != 0) {
      const double e = b.eccentricity_m, sn = std::sin(y[q + 2]), cs = std::cos(y[q + 2]);
      const double w = y[u + 2];
      alpha = (qt + e * (qx * sn - qy * cs)) / b.inertia_kg_m2;
      ax += e * (alpha * sn + w * w * cs);
      ay += e * (-alpha * cs + w * w * sn);
    }
    dydt[u] = ax;
    dydt[u + 1] = ay;
    dydt[u + 2] = alpha;
  }
}

TrajectorySample DirectFormulation::sample(double t, const Eigen::VectorXd& y) const {
  TrajectorySample s;
  sampleInto(t, y, s);
  return s;
}

void DirectFormulation::sampleInto(double t, const Eigen::VectorXd& y, TrajectorySample& s) const {
  s.time_s = t;
  s.stations.resize(station_count_);
  s.races.resize(body_count_ - station_count_);
  s.contacts.resize(contacts_.size());
  for (int k = 0; k < body_count_; ++k) {
    BodySample& b = k < station_count_ ? s.stations[k] : s.races[k - station_count_];
    b.x_m = y[positionOffset(k)];
    b.y_m = y[positionOffset(k) + 1];
    b.spin_rad_s = y[velocityOffset(k) + 2];
  }
  for (int j = 0; j < contactCount(); ++j) {
    const ContactEvaluation e = evaluateContact(j, y);
    s.contacts[j] = {e.penetration_m, e.normal_force_N, e.friction_force_N, e.slip_velocity_m_s};
  }
}

EnergyBreakdown DirectFormulation::energy(const Eigen::VectorXd& y) const {
  EnergyBreakdown out;
  for (int k = 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double th = y[q + 2], w = y[u + 2], e = b.eccentricity_m;
    const double vcx = y[u] - e * w * std::sin(th), vcy = y[u + 1] + e * w * std::cos(th);
    out.kinetic_J += 0.5 * b.mass_kg * (vcx * vcx + vcy * vcy) + 0.5 * b.inertia_kg_m2 * w * w;
    out.gravity_J -= b.mass_kg * (gx_ * (y[q] + e * std::cos(th)) + gy_ * (y[q + 1] + e * std::sin(th)));
  }
  for (const auto& f : films_) {
    if (f.failed) continue;
    const double x = y[positionOffset(f.body)], yy = y[positionOffset(f.body) + 1];
    out.elastic_J += 0.5 * (x * (f.k[0] * x + f.k[1] * yy) + yy * (f.k[2] * x + f.k[3] * yy));
  }
  for (const auto& m : magnets_) {
    if (m.failed) continue;
    const Eigen::Index q = positionOffset(m.body);
    out.elastic_J += 0.5 * m.k * (y[q] * y[q] + y[q + 1] * y[q + 1]);
  }
  for (const auto& c : couplings_) {
    if (c.failed) continue;
    for (std::size_t i = 0; i + 2 < c.chain.size(); ++i) {
      const Eigen::Index qa = positionOffset(c.chain[i]), qb = positionOffset(c.chain[i + 1]),
                         qe = positionOffset(c.chain[i + 2]);
      const double kx = y[qa] - 2 * y[qb] + y[qe], ky = y[qa + 1] - 2 * y[qb + 1] + y[qe + 1];
      out.elastic_J += 0.5 * c.ks * (kx * kx + ky * ky);
    }
    for (std::size_t i = 0; i + 1 < c.chain.size(); ++i) {
      const double twist = y[positionOffset(c.chain[i]) + 2] - y[positionOffset(c.chain[i + 1]) + 2];
      out.elastic_J += 0.5 * c.kt * twist * twist;
    }
  }
  for (const auto& s : supports_) {
    if (s.failed) continue;
    const Eigen::Index q = positionOffset(s.body);
    out.elastic_J += 0.5 * s.k * (y[q] * y[q] + y[q + 1] * y[q + 1]);
  }
  for (int j = 0; j < contactCount(); ++j) {
    const Contact& c = contacts_[j];
    if (c.failed) continue;
    const ContactEvaluation e = evaluateContact(j, y);
    if (e.penetration_m > 0)
      out.elastic_J += c.kc * std::pow(e.penetration_m, c.exponent + 1) / (c.exponent + 1);
    if (c.friction_state >= 0) {
      const double s = y[c.friction_state];
      out.elastic_J += 0.5 * c.kt * s * s;
    }
  }
  return out;
}

double DirectFormulation::kineticEnergy(const Eigen::VectorXd& y) const {
  double kinetic_J = 0;
  for (int k = 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double th = y[q + 2], w = y[u + 2], e = b.eccentricity_m;
    const double vcx = y[u] - e * w * std::sin(th), vcy = y[u + 1] + e * w * std::cos(th);
    kinetic_J += 0.5 * b.mass_kg * (vcx * vcx + vcy * vcy) + 0.5 * b.inertia_kg_m2 * w * w;
  }
  return kinetic_J;
}

double DirectFormulation::kineticEnergyRate(const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& dydt) const {
  // d/dt of 1/2 m |v_cg|^2 + 1/2 J w^2 with v_cg = v + e w (-sin th, cos th).
  double power_W = 0;
  for (int k = 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double th = y[q + 2], w = y[u + 2], e = b.eccentricity_m;
    const double alpha = dydt[u + 2], sn = std::sin(th), cs = std::cos(th);
    const double vcx = y[u] - e * w * sn, vcy = y[u + 1] + e * w * cs;
    const double acx = dydt[u] - e * (alpha * sn + w * w * cs);
    const double acy = dydt[u + 1] + e * (alpha * cs - w * w * sn);
    power_W += b.mass_kg * (vcx * acx + vcy * acy) + b.inertia_kg_m2 * w * alpha;
  }
  return power_W;
}

Eigen::VectorXd DirectFormulation::stateScales() const {
  const double length = smallest_clearance_m_;
  const double g = std::max(1e-3, std::hypot(gx_, gy_));
  const double speed = std::sqrt(2.0 * g * length);  // free fall through the clearance
  double spin = 1.0;
  for (const auto& b : bodies_) spin = std::max(spin, std::abs(b.initial_spin_rad_s));
  Eigen::VectorXd scale(state_size_);
  for (int k = 0; k < body_count_; ++k) {
    scale.segment<3>(positionOffset(k)) << length, length, 1.0;
    scale.segment<3>(velocityOffset(k)) << speed, speed, spin;
  }
  for (const auto& c : contacts_)
    if (c.friction_state >= 0) scale.segment<2>(c.friction_state) << length, 1.0;
  return scale;
}

}  // namespace rotordrop::direct
