#include "rotordrop/direct/DirectFormulation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "DirectElementFactory.h"
#include "RingContactElement.h"
#include "rotordrop/model/DeclaredRanges.h"
#include "rotordrop/model/StepSizeBound.h"
#include "rotordrop/trajectory/ModelOutputChannels.h"

namespace rotordrop::direct {
namespace {

/// A reduced basis of M qdd + K q = f: M-orthonormal columns, K-orthogonal
/// (Phi^T K Phi = diag(frequencies^2)).
struct ReducedBasis {
  Eigen::MatrixXd vectors;
  Eigen::VectorXd frequencies_rad_s;
  int modes_kept = 0;  // the first columns; the rest are static corrections
};

/// Component mode synthesis of a free structure: its normal modes with
/// natural frequency below cutoff (rigid-body modes included), plus the
/// static correction of each load pattern (a column of loads) for what the
/// truncated modes would have done, the residual flexibility
///   R f = sum over truncated modes j of v_j v_j^T f / w_j^2
/// (Craig & Chang 1977, "On the use of attachment modes in substructure
/// coupling"; MacNeal's residual flexibility). The span then reproduces
/// exactly the static deflection under any combination of the loads (the
/// elastic part of a free body's response, with the rigid modes kept), and
/// the modes below cutoff exactly. The correction vectors are
/// orthonormalised and diagonalised within their own span, which is M- and
/// K-orthogonal to the kept modes (it lies in that of the truncated ones).
ReducedBasis reducedBasis(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness,
                          const Eigen::MatrixXd& loads, double cutoff_rad_s) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(stiffness, mass);
  if (modes.info() != Eigen::Success)
    throw std::invalid_argument("direct formulation: the rotor's modes could not be computed");
  const Eigen::VectorXd& w2 = modes.eigenvalues();  // ascending; eigenvectors M-normalised
  const Eigen::Index n = w2.size();
  Eigen::Index kept = 0;
  while (kept < n && w2[kept] < cutoff_rad_s * cutoff_rad_s) ++kept;
  const Eigen::Index truncated = n - kept;
  ReducedBasis basis;
  basis.modes_kept = static_cast<int>(kept);
  Eigen::MatrixXd corrections_in_truncated(truncated, 0);
  Eigen::VectorXd correction_w2(0);
  if (truncated > 0 && loads.cols() > 0) {
    const auto truncated_modes = modes.eigenvectors().rightCols(truncated);
    Eigen::MatrixXd a = truncated_modes.transpose() * loads;
    a.array().colwise() /= w2.tail(truncated).array();
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (a.col(j).norm() > 0) a.col(j).normalize();
    // Linearly dependent loads (e.g. gravity on a two-node rotor whose
    // nodes are all attachment points) give one correction, not two.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    qr.setThreshold(1e-9);
    const Eigen::Index rank = qr.rank();
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(truncated, rank);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> within(
        q.transpose() * w2.tail(truncated).asDiagonal() * q);
    corrections_in_truncated = q * within.eigenvectors();
    correction_w2 = within.eigenvalues();
    basis.vectors.resize(n, kept + rank);
    basis.vectors.rightCols(rank) = truncated_modes * corrections_in_truncated;
  } else {
    basis.vectors.resize(n, kept);
  }
  basis.vectors.leftCols(kept) = modes.eigenvectors().leftCols(kept);
  basis.frequencies_rad_s.resize(basis.vectors.cols());
  for (Eigen::Index j = 0; j < kept; ++j) basis.frequencies_rad_s[j] = std::sqrt(std::max(0.0, w2[j]));
  for (Eigen::Index j = 0; j < correction_w2.size(); ++j)
    basis.frequencies_rad_s[kept + j] = std::sqrt(std::max(0.0, correction_w2[j]));
  return basis;
}

}  // namespace

DirectFormulation::DirectFormulation(const ModelDescription& model) {
  // A model built in code gets the reader's range checks here.
  requireDeclaredRanges(model);
  station_count_ = static_cast<int>(model.stations.size());
  body_count_ = station_count_ + static_cast<int>(model.races.size());
  gx_ = model.gravity_m_s2[0];
  gy_ = model.gravity_m_s2[1];
  for (const auto& h : model.housings)
    housings_.push_back({h.name, h.mass_kg, h.diametral_inertia_kg_m2, h.position_m});

  for (const auto& s : model.stations)
    bodies_.push_back({s.name, s.mass_kg, s.polar_inertia_kg_m2, s.unbalance_eccentricity_m,
                       s.initial_spin_rad_s, s.unbalance_phase_rad});
  for (const auto& r : model.races)
    bodies_.push_back({r.name, r.mass_kg, r.polar_inertia_kg_m2, 0.0, r.initial_spin_rad_s});
  for (const auto& b : bodies_)
    if (!(b.mass_kg > 0) || !(b.inertia_kg_m2 > 0))
      throw std::invalid_argument("direct formulation: body '" + b.name +
                                  "' needs positive mass and polar inertia");

  DirectElements elements = makeDirectElements(model);
  elements_ = std::move(elements.in_force_order);
  channel_elements_ = std::move(elements.in_channel_order);
  contacts_.assign(elements.contacts.begin(), elements.contacts.end());
  // Internal states (the stick-slip contacts'), in model order after the bodies.
  Eigen::Index next_state = 6 * body_count_;
  for (auto& element : elements_)
    if (element->internalStateCount() > 0) {
      element->setInternalStateOffset(next_state);
      next_state += element->internalStateCount();
    }
  state_size_ = next_state;
  if (model.hasFlexibleRotor()) setUpFlexibleRotor(model);
  // A lumped rotor on controlled AMBs starts levitated too: the equilibrium
  // gives the controllers' integrals that carry the static load.
  if (!model.hasFlexibleRotor() && !model.controlled_magnetic_bearings.empty())
    start_at_equilibrium_ = true;
  setUpHousings();

  layout_ = {body_count_, housingCount(), housing_offset_};

  if (!contacts_.empty()) {
    smallest_clearance_m_ = contacts_.front()->clearance_m();
    for (const auto* c : contacts_) smallest_clearance_m_ = std::min(smallest_clearance_m_, c->clearance_m());
    if (!(smallest_clearance_m_ > 0)) smallest_clearance_m_ = 1e-3;
  }
  generalized_force_ = Eigen::VectorXd::Zero(3 * body_count_);

  for (const DirectElement* element : channel_elements_) {
    channel_first_.push_back(channels_.size());
    element->declareChannels(channels_);
  }
  channel_first_.push_back(channels_.size());
  beam_moments_ = model.simulation.beam_moments && shaft_.has_value();
  if (beam_moments_)
    for (const ShaftBeamElement& beam : shaft_->elements()) {
      const std::string owner = beamElementOwner(model.rotors.front().name, beam.meshElement(),
                                                 static_cast<std::size_t>(node_count_));
      channels_.push_back({owner, "bending_moment_a", "N m"});
      channels_.push_back({owner, "bending_moment_b", "N m"});
    }
  for (const auto& h : housings_) {
    channels_.push_back({h.name, "x", "m"});
    channels_.push_back({h.name, "y", "m"});
    channels_.push_back({h.name, "tilt_x", "rad"});
    channels_.push_back({h.name, "tilt_y", "rad"});
  }
  // Sized once, so that derivatives() records without allocating.
  last_state_ = Eigen::VectorXd::Zero(state_size_);
  last_sin_.assign(bodies_.size(), 0.0);
  last_cos_.assign(bodies_.size(), 0.0);
}

int DirectFormulation::bodyIndex(const std::string& name) const {
  for (int k = 0; k < body_count_; ++k)
    if (bodies_[k].name == name) return k;
  return -1;
}

Eigen::VectorXd DirectFormulation::initialState() const {
  Eigen::VectorXd y =
      start_at_equilibrium_ ? staticEquilibrium() : Eigen::VectorXd::Zero(state_size_);
  for (int k = 0; k < body_count_; ++k) y[velocityOffset(k) + 2] = bodies_[k].initial_spin_rad_s;
  return y;
}

bool DirectFormulation::failElement(const std::string& name) {
  // A power loss of the whole element, which reads no state.
  return failElement(name, FailureEvent{}, Eigen::VectorXd::Zero(state_size_));
}

bool DirectFormulation::failElement(const std::string& name, const FailureEvent& failure,
                                    const Eigen::VectorXd& y) {
  last_state_valid_ = false;  // the last evaluation had the elements as they were
  bool found = false;
  for (auto& element : elements_)
    if (element->name() == name && element->canFail()) {
      element->fail(failure, ElementStateView(y.data(), layout_));
      found = true;
    }
  return found;
}

bool DirectFormulation::isFailed(const std::string& name) const {
  for (const auto& element : elements_)
    if (element->name() == name && element->failed()) return true;
  return false;
}

DirectFormulation::FastestElement DirectFormulation::fastestElement() const {
  FastestElement fastest;
  for (const auto& element : elements_) {
    const double rate = element->fastestRate_1_s();
    if (rate > fastest.rate_1_s) fastest = {element->name(), rate};
  }
  return fastest;
}

std::vector<DirectFormulation::ControlLoop> DirectFormulation::controlLoops() const {
  std::vector<ControlLoop> loops;
  for (const auto& element : elements_)
    for (int l = 0; l < element->controlLoopCount(); ++l)
      loops.push_back({element->name(), element->controlLoopName(l), element->controlLoopScale(l)});
  return loops;
}

std::pair<DirectElement*, int> DirectFormulation::controlLoop(int i) const {
  int first = 0;
  for (const auto& element : elements_) {
    const int count = element->controlLoopCount();
    if (i >= first && i < first + count) return {element.get(), i - first};
    first += count;
  }
  throw std::out_of_range("direct formulation: no control loop " + std::to_string(i));
}

double DirectFormulation::controlLoopOutput(int i, const Eigen::VectorXd& y) const {
  const auto [element, loop] = controlLoop(i);
  return element->controlLoopOutput(ElementStateView(y.data(), layout_), loop);
}

void DirectFormulation::setControlLoopInjection(int i, double value) {
  const auto [element, loop] = controlLoop(i);
  last_state_valid_ = false;
  element->setControlLoopInjection(loop, value);
}

void DirectFormulation::writeChannels(const Eigen::VectorXd& y, double* out) const {
  const ElementStateView state(y.data(), layout_);
  for (std::size_t e = 0; e < channel_elements_.size(); ++e) {
    double* first = out + channel_first_[e];
    if (channel_elements_[e]->failed() && !channel_elements_[e]->actsWhenFailed())
      std::fill(first, out + channel_first_[e + 1], 0.0);
    else
      channel_elements_[e]->writeChannels(state, first);
  }
  std::size_t next = channel_first_.back();
  if (beam_moments_)
    for (const ShaftBeamElement& beam : shaft_->elements()) {
      const BeamEndMoments moments = beam.endMoments(beamCoordinates(beam, y).lateral);
      out[next++] = moments.a_N_m;
      out[next++] = moments.b_N_m;
    }
  for (int h = 0; h < housingCount(); ++h, next += 4)
    for (int i = 0; i < 4; ++i) out[next + i] = y[housingOffset(h) + i];
}

void DirectFormulation::shiftBody(Eigen::VectorXd& y, int body, double dx_m, double dy_m) const {
  if (reduced_ && body < node_count_) {
    // The least-norm modal change eta = P^T (P P^T)^-1 d, P the node's x and
    // y rows of Phi: the node moves by exactly d, the state stays in the span.
    Eigen::Matrix<double, 2, Eigen::Dynamic> rows(2, lateral_basis_.cols());
    rows.row(0) = lateral_basis_.row(4 * body);
    rows.row(1) = lateral_basis_.row(4 * body + 1);
    const Eigen::Matrix2d gram = rows * rows.transpose();
    if (!(std::abs(gram.determinant()) > 0))
      throw std::invalid_argument("direct formulation: node " + std::to_string(body) +
                                  " of the reduced rotor cannot be moved on its own");
    const Eigen::VectorXd eta = rows.transpose() * gram.inverse() * Eigen::Vector2d(dx_m, dy_m);
    const Eigen::VectorXd change = lateral_basis_ * eta;
    for (int k = 0; k < node_count_; ++k) {
      y.segment<2>(positionOffset(k)) += change.segment<2>(4 * k);
      y.segment<2>(tiltOffset(k)) += change.segment<2>(4 * k + 2);
    }
    return;
  }
  y[positionOffset(body)] += dx_m;
  y[positionOffset(body) + 1] += dy_m;
}

void DirectFormulation::addGeneralizedForce(int body, double fx, double fy, double torque) const {
  generalized_force_[3 * body] += fx;
  generalized_force_[3 * body + 1] += fy;
  generalized_force_[3 * body + 2] += torque;
}

ContactEvaluation DirectFormulation::evaluateContact(int j, const Eigen::VectorXd& y) const {
  return contacts_[j]->evaluate(ElementStateView(y.data(), layout_));
}

double DirectFormulation::contactPenetration(int j, const Eigen::VectorXd& y) const {
  return contacts_[j]->penetration(ElementStateView(y.data(), layout_));
}

void DirectFormulation::derivatives(double /*t*/, const Eigen::VectorXd& y,
                                    Eigen::VectorXd& dydt) const {
  // Valid again only once the whole evaluation is recorded (an element may throw).
  last_state_valid_ = false;
  // A byte copy (the sizes are equal since construction): under callgrind
  // about two thirds of the instructions of Eigen's assignment, and this is
  // paid at every evaluation.
  std::memcpy(last_state_.data(), y.data(), sizeof(double) * static_cast<std::size_t>(state_size_));
  const Eigen::Index nq = 3 * body_count_;
  dydt.head(nq) = y.segment(nq, nq);  // q' = u
  generalized_force_.setZero();
  if (!housings_.empty()) housing_force_.setZero();

  const ElementStateView state(y.data(), layout_);
  const ElementForceView forces(generalized_force_.data(), housing_force_.data(), dydt.data());
  for (const auto& element : elements_) {
    if (element->failed() && !element->actsWhenFailed()) {
      // No force, and its internal states stop evolving.
      const Eigen::Index z = element->internalStateOffset();
      for (int i = 0; i < element->internalStateCount(); ++i) dydt[z + i] = 0;
      continue;
    }
    element->addForces(state, forces);
  }
  if (node_count_ > 0) addBeamForces(y);

  // Body accelerations from the Lagrange equations (docs/direct-formulation.md):
  //   m (x'' - e th'' sin th - e th'^2 cos th) = Qx + m gx
  //   m (y'' + e th'' cos th - e th'^2 sin th) = Qy + m gy
  //   (J + m e^2) th'' + m e (-x'' sin th + y'' cos th) = Qth + m e (-gx sin th + gy cos th)
  // Eliminating x'' and y'' from the third equation leaves the torque about
  // the centre of mass: J th'' = Qth + e (Qx sin th - Qy cos th).
  // (A reduced rotor's nodes are solved together in reducedAccelerations.)
  for (int k = reduced_ ? node_count_ : 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double qx = generalized_force_[3 * k], qy = generalized_force_[3 * k + 1];
    const double qt = generalized_force_[3 * k + 2];
    double ax = qx / b.mass_kg + gx_, ay = qy / b.mass_kg + gy_, alpha = qt / b.inertia_kg_m2;
    if (b.eccentricity_m != 0) {
      const double phase = y[q + 2] + b.unbalance_phase_rad;
      const double e = b.eccentricity_m, sn = std::sin(phase), cs = std::cos(phase);
      last_sin_[k] = sn;
      last_cos_[k] = cs;
      const double w = y[u + 2];
      alpha = (qt + e * (qx * sn - qy * cs)) / b.inertia_kg_m2;
      ax += e * (alpha * sn + w * w * cs);
      ay += e * (-alpha * cs + w * w * sn);
    }
    dydt[u] = ax;
    dydt[u + 1] = ay;
    dydt[u + 2] = alpha;
  }
  if (node_count_ > 0) flexibleAccelerations(y, dydt);
  if (!housings_.empty()) housingDerivatives(y, dydt);
  last_state_valid_ = true;
}

bool DirectFormulation::isLastEvaluatedState(const Eigen::VectorXd& y) const {
  // Bits, not ==: -0.0 == 0.0, yet an evaluation may tell the two apart.
  return last_state_valid_ && y.size() == last_state_.size() &&
         std::memcmp(y.data(), last_state_.data(), sizeof(double) * static_cast<std::size_t>(y.size())) == 0;
}

bool DirectFormulation::recordsPhase(int k) const {
  return k >= (reduced_ ? node_count_ : 0) && bodies_[k].eccentricity_m != 0;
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
  // At a step end the integrator has just evaluated the derivative there:
  // each working contact's evaluation of it is the one this would repeat
  // (a failed contact applied no force, so it was not evaluated).
  const bool evaluated = isLastEvaluatedState(y);
  for (int j = 0; j < contactCount(); ++j) {
    if (evaluated && !contacts_[j]->failed()) {
      s.contacts[j] = contacts_[j]->lastSample();
      continue;
    }
    const ContactEvaluation e = evaluateContact(j, y);
    s.contacts[j] = {e.penetration_m, e.normal_force_N, e.friction_force_N, e.slip_velocity_m_s};
  }
  s.channels.resize(channels_.size());
  writeChannels(y, s.channels.data());
}

EnergyBreakdown DirectFormulation::energy(const Eigen::VectorXd& y) const {
  EnergyBreakdown out;
  for (int k = 0; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k);
    const double th = y[q + 2] + b.unbalance_phase_rad, e = b.eccentricity_m;
    out.gravity_J -= b.mass_kg * (gx_ * (y[q] + e * std::cos(th)) + gy_ * (y[q + 1] + e * std::sin(th)));
  }
  out.kinetic_J = kineticEnergy(y);
  if (consistent_mass_) {
    // The consistent gravity load replaces the lumped m g of the nodes.
    out.gravity_J = 0;
    for (int k = node_count_; k < body_count_; ++k)
      out.gravity_J -= bodies_[k].mass_kg *
                       (gx_ * y[positionOffset(k)] + gy_ * y[positionOffset(k) + 1]);
    for (int k = 0; k < node_count_; ++k) {
      const double lateral[4] = {y[positionOffset(k)], y[positionOffset(k) + 1], y[tiltOffset(k)],
                                 y[tiltOffset(k) + 1]};
      for (int i = 0; i < 4; ++i) out.gravity_J -= consistent_gravity_[4 * k + i] * lateral[i];
    }
  }
  if (shaft_)
    for (const ShaftBeamElement& beam : shaft_->elements()) {
      const BeamElasticEnergy e = beam.elasticEnergy(beamCoordinates(beam, y));
      out.elastic_J += e.bending_J;
      out.elastic_J += e.torsion_J;
    }
  for (int h = 0; h < housingCount(); ++h)
    out.gravity_J -= housings_[h].mass_kg *
                     (gx_ * y[housingOffset(h)] + gy_ * y[housingOffset(h) + 1]);
  const ElementStateView state(y.data(), layout_);
  for (const auto& element : elements_)
    if (!element->failed() || element->actsWhenFailed())
      out.elastic_J += element->potentialEnergy(state);
  return out;
}

double DirectFormulation::kineticEnergy(const Eigen::VectorXd& y) const {
  return kineticTerms(y, nullptr).kinetic_J;
}

double DirectFormulation::kineticEnergyRate(const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& dydt) const {
  return kineticTerms(y, &dydt).power_W;
}

DirectFormulation::KineticEnergyAndPower DirectFormulation::kineticEnergyAndPower(
    const Eigen::VectorXd& y, const Eigen::VectorXd& dydt) const {
  return kineticTerms(y, &dydt);
}

DirectFormulation::KineticEnergyAndPower DirectFormulation::kineticTerms(
    const Eigen::VectorXd& y, const Eigen::VectorXd* dydt) const {
  // The energy sums: spins of the consistent nodes, rigid bodies, housings,
  // nodes' lateral motion. The power (its rate, d/dt of 1/2 m |v_cg|^2 +
  // 1/2 J w^2 with v_cg = v + e w (-sin th, cos th)) sums: spins of the
  // consistent nodes, housings, nodes, rigid bodies. Each keeps that order
  // (floating-point sums depend on it), so the housings' and nodes' power
  // is summed before the shared body loop and their energy after it.
  KineticEnergyAndPower out;
  double& kinetic_J = out.kinetic_J;
  double& power_W = out.power_W;
  // Consistent mass: the nodes' lateral motion is 1/2 v^T M v below, their
  // unbalance a force (no e^2 inertia), so only their spin counts here.
  const int first_rigid = consistent_mass_ ? node_count_ : 0;
  for (int k = 0; k < first_rigid; ++k) {
    const double w = y[velocityOffset(k) + 2];
    kinetic_J += 0.5 * bodies_[k].inertia_kg_m2 * w * w;
    if (dydt) power_W += bodies_[k].inertia_kg_m2 * w * (*dydt)[velocityOffset(k) + 2];
  }
  if (dydt) {
    const Eigen::VectorXd& rate = *dydt;
    for (int h = 0; h < housingCount(); ++h) {
      const Eigen::Index u = housingRateOffset(h);
      power_W += housings_[h].mass_kg * y.segment<2>(u).dot(rate.segment<2>(u)) +
                 housings_[h].diametral_inertia_kg_m2 * y.segment<2>(u + 2).dot(rate.segment<2>(u + 2));
    }
    if (consistent_mass_) {
      Eigen::VectorXd& rates = lateral_scratch_;
      for (int k = 0; k < node_count_; ++k) {
        rates.segment<2>(4 * k) = rate.segment<2>(velocityOffset(k));
        rates.segment<2>(4 * k + 2) = rate.segment<2>(tiltRateOffset(k));
      }
      lateral_product_.noalias() = shaft_->mass() * rates;
      const Eigen::VectorXd& accelerations = lateral_product_;
      for (int k = 0; k < node_count_; ++k)
        power_W += y.segment<2>(velocityOffset(k)).dot(accelerations.segment<2>(4 * k)) +
                   y.segment<2>(tiltRateOffset(k)).dot(accelerations.segment<2>(4 * k + 2));
    } else {
      for (int k = 0; k < node_count_; ++k)
        power_W += node_diametral_inertia_[k] *
                   y.segment<2>(tiltRateOffset(k)).dot(rate.segment<2>(tiltRateOffset(k)));
    }
  }
  const bool evaluated = isLastEvaluatedState(y);
  for (int k = first_rigid; k < body_count_; ++k) {
    const Body& b = bodies_[k];
    const Eigen::Index q = positionOffset(k), u = velocityOffset(k);
    const double th = y[q + 2] + b.unbalance_phase_rad, w = y[u + 2], e = b.eccentricity_m;
    double sn, cs;
    if (evaluated && recordsPhase(k)) {
      sn = last_sin_[k];  // derivatives() took std::sin and std::cos of this very th
      cs = last_cos_[k];
    } else if (e == 0 && std::isfinite(th)) {
      // No unbalance: every term below that sin or cos enters is e times a
      // finite value, i.e. +-0 with either, and a sign of zero changes no
      // sum here (x - (+-0) is x unless x is 0; the squares and the sums
      // then are +0 either way), so neither need be computed.
      sn = cs = 0;
    } else {
      sn = std::sin(th);
      cs = std::cos(th);
    }
    const double vcx = y[u] - e * w * sn, vcy = y[u + 1] + e * w * cs;
    kinetic_J += 0.5 * b.mass_kg * (vcx * vcx + vcy * vcy) + 0.5 * b.inertia_kg_m2 * w * w;
    if (dydt) {
      const Eigen::VectorXd& rate = *dydt;
      const double alpha = rate[u + 2];
      const double acx = rate[u] - e * (alpha * sn + w * w * cs);
      const double acy = rate[u + 1] + e * (alpha * cs - w * w * sn);
      power_W += b.mass_kg * (vcx * acx + vcy * acy) + b.inertia_kg_m2 * w * alpha;
    }
  }
  for (int h = 0; h < housingCount(); ++h)
    kinetic_J += 0.5 * housings_[h].mass_kg * y.segment<2>(housingRateOffset(h)).squaredNorm() +
                 0.5 * housings_[h].diametral_inertia_kg_m2 *
                     y.segment<2>(housingRateOffset(h) + 2).squaredNorm();
  if (node_count_ == 0) return out;
  if (consistent_mass_) {
    for (int k = 0; k < node_count_; ++k) {
      lateral_scratch_.segment<2>(4 * k) = y.segment<2>(velocityOffset(k));
      lateral_scratch_.segment<2>(4 * k + 2) = y.segment<2>(tiltRateOffset(k));
    }
    kinetic_J += 0.5 * lateral_scratch_.dot(shaft_->mass() * lateral_scratch_);
  } else {
    for (int k = 0; k < node_count_; ++k)
      kinetic_J += 0.5 * node_diametral_inertia_[k] * y.segment<2>(tiltRateOffset(k)).squaredNorm();
  }
  return out;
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
  for (const auto& element : elements_)
    if (element->internalStateCount() > 0)
      element->internalStateScales(length, scale.data() + element->internalStateOffset());
  // A tilt that moves the rotor's ends by the clearance.
  for (int k = 0; k < node_count_; ++k) {
    scale.segment<2>(tiltOffset(k)).setConstant(length / rotor_length_m_);
    scale.segment<2>(tiltRateOffset(k)).setConstant(speed / rotor_length_m_);
  }
  for (int h = 0; h < housingCount(); ++h) {
    scale.segment<4>(housingOffset(h)) << length, length, length / rotor_length_m_,
        length / rotor_length_m_;
    scale.segment<4>(housingRateOffset(h)) << speed, speed, speed / rotor_length_m_,
        speed / rotor_length_m_;
  }
  return scale;
}

// ---------------------------------------------------------------------------
// Flexible rotor

void DirectFormulation::setUpFlexibleRotor(const ModelDescription& model) {
  if (model.rotors.size() != 1 || model.rotor_meshes.size() != 1)
    throw std::invalid_argument("direct formulation: a model has at most one flexible rotor, "
                                "with its mesh");
  const RotorDescription& rotor = model.rotors.front();
  const RotorMesh& mesh = model.rotor_meshes.front();
  node_count_ = static_cast<int>(mesh.nodes.size());
  if (station_count_ != node_count_)
    throw std::invalid_argument("direct formulation: rotor '" + rotor.name + "' has " +
                                std::to_string(node_count_) + " nodes but the model " +
                                std::to_string(station_count_) + " stations");
  for (int k = 0; k < node_count_; ++k) {
    const StationDescription& station = model.stations[k];
    if (station.rotor != rotor.name ||
        std::abs(station.position_m - mesh.nodes[k].position_m) > RotorMesh::kPositionTolerance_m)
      throw std::invalid_argument("direct formulation: station '" + station.name +
                                  "' is not node " + std::to_string(k) + " of rotor '" +
                                  rotor.name + "'");
  }
  consistent_mass_ = rotor.mass == MassDiscretisation::Consistent;
  start_at_equilibrium_ = rotor.start_at_equilibrium;
  rotor_length_m_ = std::max(rotor.length_m(), 1e-3);

  node_diametral_inertia_.resize(node_count_);
  for (int k = 0; k < node_count_; ++k) {
    node_diametral_inertia_[k] = mesh.lumpedInertia(k, rotor).diametral_inertia_kg_m2;
    if (!consistent_mass_ && !(node_diametral_inertia_[k] > 0))
      throw std::invalid_argument("direct formulation: node " + std::to_string(k) + " of rotor '" +
                                  rotor.name + "' has no diametral inertia");
  }
  // The beam elements and the shaft's matrices, once for the forces, the
  // consistent mass and the modal reduction.
  shaft_.emplace(rotor, mesh, rotor.mass);
  const int n4 = 4 * node_count_;
  if (consistent_mass_) {
    consistent_gravity_ = Eigen::VectorXd::Zero(n4);
    disk_gyroscopic_.assign(node_count_, NodeMatrix::Zero());
    for (const ShaftBeamElement& beam : shaft_->elements()) {
      // Uniform weight w = rho A g per length: the standard consistent load
      // (w L / 2 on each end, w L^2 / 12 end moments). In the x-z plane the
      // slope is theta_y; in the y-z plane it is -theta_x, hence the signs.
      const double L = beam.length_m();
      const double wx = beam.massPerLength_kg_m() * gx_, wy = beam.massPerLength_kg_m() * gy_;
      ElementVector load;
      load << wx * L / 2, wy * L / 2, -wy * L * L / 12, wx * L * L / 12,  //
          wx * L / 2, wy * L / 2, wy * L * L / 12, -wx * L * L / 12;
      beam.scatterLateral(load, consistent_gravity_);
    }
    for (const AssembledDisk& disk : shaft_->disks()) {
      const double mass_kg = rotor.disks[disk.disk].mass_kg;
      disk_gyroscopic_[disk.node] += disk.matrices.gyroscopic;
      consistent_gravity_[4 * disk.node] += mass_kg * gx_;
      consistent_gravity_[4 * disk.node + 1] += mass_kg * gy_;
    }
    consistent_mass_factor_.compute(shaft_->mass());
    if (consistent_mass_factor_.info() != Eigen::Success)
      throw std::invalid_argument("direct formulation: the consistent mass matrix of rotor '" +
                                  rotor.name + "' is not positive definite");
  }
  tilt_offset_ = state_size_;
  state_size_ += 4 * node_count_;
  tilt_force_ = Eigen::VectorXd::Zero(2 * node_count_);
  lateral_scratch_ = Eigen::VectorXd::Zero(n4);
  lateral_product_ = Eigen::VectorXd::Zero(n4);
  if (rotor.reduction == RotorReduction::Modal) setUpModalReduction(model);
}

void DirectFormulation::setUpModalReduction(const ModelDescription& model) {
  const RotorDescription& rotor = model.rotors.front();
  const int n = node_count_, n4 = 4 * n;
  cutoff_rad_s_ = rotor.modes_below_rad_s;
  if (!(cutoff_rad_s_ > 0)) {
    // An impact excites the shaft up to about the contact's own frequency
    // (the journal's node mass on the contact stiffness); the static
    // corrections at the contact nodes carry the local compliance above it.
    // On the compressor drop this cut-off keeps the first-impact peaks to
    // 0.1 % and the first contacts to 0.01 us of the full model, and the
    // step is then the contacts' (docs/performance.md, "Flexible rotors").
    double fastest_rad_s = 0;
    for (const auto& c : model.ring_contacts) {
      const double period = contactPeriod(model, c);
      if (std::isfinite(period)) fastest_rad_s = std::max(fastest_rad_s, 2 * M_PI / period);
    }
    if (!(fastest_rad_s > 0))
      throw std::invalid_argument("direct formulation: rotor '" + rotor.name +
                                  "' has reduction=\"modal\" without modes_below and no contact "
                                  "to derive it from; give modes_below");
    cutoff_rad_s_ = fastest_rad_s;
  }

  // The nodes where forces that are not the shaft's act: every element's
  // node and every node with an unbalance. Each gets a static correction
  // for a force along x and y (lateral) and a torque (torsion).
  std::vector<bool> attached(n, false);
  auto attach = [&](int body) {
    if (body >= 0 && body < n) attached[body] = true;
  };
  std::vector<int> acted_on;
  for (const auto& element : elements_) element->actedOnBodies(acted_on);
  for (const int body : acted_on) attach(body);
  for (int k = 0; k < n; ++k)
    if (bodies_[k].eccentricity_m != 0) attach(k);

  // Lateral: M and K of the free rotor as derivatives() applies them.
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n4, n4);
  const Eigen::MatrixXd& stiffness = shaft_->stiffness();
  if (consistent_mass_) {
    mass = shaft_->mass();
  } else {
    for (int k = 0; k < n; ++k) {
      mass(4 * k, 4 * k) = mass(4 * k + 1, 4 * k + 1) = bodies_[k].mass_kg;
      mass(4 * k + 2, 4 * k + 2) = mass(4 * k + 3, 4 * k + 3) = node_diametral_inertia_[k];
    }
  }
  int attachment_count = 0;
  for (int k = 0; k < n; ++k) attachment_count += attached[k] ? 1 : 0;
  Eigen::MatrixXd loads = Eigen::MatrixXd::Zero(n4, 2 * attachment_count + 1);
  int column = 0;
  for (int k = 0; k < n; ++k)
    if (attached[k]) {
      loads(4 * k, column++) = 1;
      loads(4 * k + 1, column++) = 1;
    }
  // Gravity: the rotor's own weight (the static sag then is exact too).
  if (consistent_mass_) {
    loads.col(column) = consistent_gravity_;
  } else {
    for (int k = 0; k < n; ++k) {
      loads(4 * k, column) = bodies_[k].mass_kg * gx_;
      loads(4 * k + 1, column) = bodies_[k].mass_kg * gy_;
    }
  }
  if (loads.col(column).norm() == 0) loads.conservativeResize(Eigen::NoChange, column);
  const ReducedBasis lateral = reducedBasis(mass, stiffness, loads, cutoff_rad_s_);
  lateral_basis_ = lateral.vectors;
  lateral_basis_transposed_ = lateral.vectors.transpose();
  lateral_mass_basis_ = mass * lateral.vectors;
  lateral_frequencies_ = lateral.frequencies_rad_s;
  lateral_modes_kept_ = lateral.modes_kept;

  // Torsion: the node spin angles with their polar inertias and the beams'
  // G J / L; torques act at the attachment nodes.
  Eigen::MatrixXd polar = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) polar(k, k) = bodies_[k].inertia_kg_m2;
  const Eigen::MatrixXd& torsion = shaft_->torsionalStiffness();
  Eigen::MatrixXd torques = Eigen::MatrixXd::Zero(n, attachment_count);
  column = 0;
  for (int k = 0; k < n; ++k)
    if (attached[k]) torques(k, column++) = 1;
  const ReducedBasis torsional = reducedBasis(polar, torsion, torques, cutoff_rad_s_);
  torsional_basis_ = torsional.vectors;
  torsional_basis_transposed_ = torsional.vectors.transpose();
  torsional_frequencies_ = torsional.frequencies_rad_s;

  modal_scratch_ = Eigen::VectorXd::Zero(lateral_basis_.cols());
  torsion_force_ = Eigen::VectorXd::Zero(n);
  torsion_modal_ = Eigen::VectorXd::Zero(torsional_basis_.cols());
  torsion_acceleration_ = Eigen::VectorXd::Zero(n);
  reduced_ = true;
}

void DirectFormulation::reducedAccelerations(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const {
  // Torsion first (the unbalance force needs the spin accelerations): the
  // torque about each node's mass centre, J th'' = Qth + e (Qx sin - Qy cos)
  // as in the lumped body equations, projected onto the torsional basis.
  for (int k = 0; k < node_count_; ++k) {
    const Body& b = bodies_[k];
    double torque = generalized_force_[3 * k + 2];
    if (b.eccentricity_m != 0) {
      const double phase = y[positionOffset(k) + 2] + b.unbalance_phase_rad;
      torque += b.eccentricity_m * (generalized_force_[3 * k] * std::sin(phase) -
                                    generalized_force_[3 * k + 1] * std::cos(phase));
    }
    torsion_force_[k] = torque;
  }
  torsion_modal_.noalias() = torsional_basis_transposed_ * torsion_force_;
  torsion_acceleration_.noalias() = torsional_basis_ * torsion_modal_;
  for (int k = 0; k < node_count_; ++k) dydt[velocityOffset(k) + 2] = torsion_acceleration_[k];

  // Lateral: the node forces, weight and unbalance force m e (w^2 cos + a sin,
  // w^2 sin - a cos) included, then qdd = Phi Phi^T f.
  Eigen::VectorXd& force = lateral_scratch_;
  for (int k = 0; k < node_count_; ++k) {
    const Body& b = bodies_[k];
    double fx = generalized_force_[3 * k], fy = generalized_force_[3 * k + 1];
    if (!consistent_mass_) {
      fx += b.mass_kg * gx_;
      fy += b.mass_kg * gy_;
    }
    if (b.eccentricity_m != 0) {
      const double phase = y[positionOffset(k) + 2] + b.unbalance_phase_rad;
      const double w = y[velocityOffset(k) + 2], alpha = torsion_acceleration_[k];
      const double me = b.mass_kg * b.eccentricity_m, sn = std::sin(phase), cs = std::cos(phase);
      fx += me * (w * w * cs + alpha * sn);
      fy += me * (w * w * sn - alpha * cs);
    }
    force[4 * k] = fx;
    force[4 * k + 1] = fy;
    force.segment<2>(4 * k + 2) = tilt_force_.segment<2>(2 * k);
  }
  if (consistent_mass_) force += consistent_gravity_;
  modal_scratch_.noalias() = lateral_basis_transposed_ * force;
  lateral_product_.noalias() = lateral_basis_ * modal_scratch_;
  for (int k = 0; k < node_count_; ++k) {
    dydt.segment<2>(velocityOffset(k)) = lateral_product_.segment<2>(4 * k);
    dydt.segment<2>(tiltRateOffset(k)) = lateral_product_.segment<2>(4 * k + 2);
  }
}

BeamCoordinates DirectFormulation::beamCoordinates(const ShaftBeamElement& beam,
                                                   const Eigen::VectorXd& y) const {
  BeamCoordinates q;
  for (int end = 0; end < 2; ++end) {
    const int node = beam.dofMap().node(end);
    const int first = kDofsPerNode * end;
    q.lateral.segment<2>(first + kDofX) = y.segment<2>(positionOffset(node));
    q.lateral.segment<2>(first + kDofThetaX) = y.segment<2>(tiltOffset(node));
    q.lateral_rate.segment<2>(first + kDofX) = y.segment<2>(velocityOffset(node));
    q.lateral_rate.segment<2>(first + kDofThetaX) = y.segment<2>(tiltRateOffset(node));
    q.spin_angle[end] = y[positionOffset(node) + 2];
    q.spin_rate[end] = y[velocityOffset(node) + 2];
  }
  return q;
}

void DirectFormulation::addBeamForces(const Eigen::VectorXd& y) const {
  tilt_force_.setZero();
  for (const ShaftBeamElement& beam : shaft_->elements()) {
    const BeamForce f = beam.generalizedForce(beamCoordinates(beam, y));
    const int a = beam.dofMap().node_a, b = beam.dofMap().node_b;
    addGeneralizedForce(a, f.lateral[kDofX], f.lateral[kDofY], f.torque[0]);
    addGeneralizedForce(b, f.lateral[kDofsPerNode + kDofX], f.lateral[kDofsPerNode + kDofY],
                        f.torque[1]);
    tilt_force_.segment<2>(2 * a) += f.lateral.segment<2>(kDofThetaX);
    tilt_force_.segment<2>(2 * b) += f.lateral.segment<2>(kDofsPerNode + kDofThetaX);
  }
  // Gyroscopic moments of the spinning node bodies (lumped) or of the disks
  // (consistent; the shaft's are in the beams): for a body of polar inertia
  // Ip spinning at w with small tilts, d/dt of Ip w (theta_y, -theta_x, 1)
  // gives Id theta_x'' + Ip w theta_y' = M_x and Id theta_y'' - Ip w theta_x' = M_y.
  for (int k = 0; k < node_count_; ++k) {
    const double spin = y[velocityOffset(k) + 2];
    const Eigen::Vector2d tilt_rate = y.segment<2>(tiltRateOffset(k));
    if (consistent_mass_) {
      Eigen::Vector4d rate;
      rate << y.segment<2>(velocityOffset(k)), tilt_rate;
      const Eigen::Vector4d f = -spin * (disk_gyroscopic_[k] * rate);
      addGeneralizedForce(k, f[0], f[1], 0.0);
      tilt_force_.segment<2>(2 * k) += f.segment<2>(2);
    } else {
      const double polar = bodies_[k].inertia_kg_m2;
      tilt_force_[2 * k] -= polar * spin * tilt_rate[1];
      tilt_force_[2 * k + 1] += polar * spin * tilt_rate[0];
    }
  }
}

void DirectFormulation::flexibleAccelerations(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const {
  const Eigen::Index n2 = 2 * node_count_;
  dydt.segment(tilt_offset_, n2) = y.segment(tilt_offset_ + n2, n2);
  if (reduced_) {
    reducedAccelerations(y, dydt);
    return;
  }
  if (!consistent_mass_) {
    for (int k = 0; k < node_count_; ++k)
      dydt.segment<2>(tiltRateOffset(k)) = tilt_force_.segment<2>(2 * k) / node_diametral_inertia_[k];
    return;
  }
  // Consistent mass: one coupled solve for every node's (x, y, theta_x,
  // theta_y). A node's unbalance is a force here, with the spin acceleration
  // the body equations above found.
  Eigen::VectorXd& rhs = lateral_scratch_;
  for (int k = 0; k < node_count_; ++k) {
    const Body& b = bodies_[k];
    double fx = generalized_force_[3 * k], fy = generalized_force_[3 * k + 1];
    if (b.eccentricity_m != 0) {
      const double phase = y[positionOffset(k) + 2] + b.unbalance_phase_rad;
      const double w = y[velocityOffset(k) + 2], alpha = dydt[velocityOffset(k) + 2];
      const double me = b.mass_kg * b.eccentricity_m;
      fx += me * (w * w * std::cos(phase) + alpha * std::sin(phase));
      fy += me * (w * w * std::sin(phase) - alpha * std::cos(phase));
    }
    rhs[4 * k] = fx;
    rhs[4 * k + 1] = fy;
    rhs.segment<2>(4 * k + 2) = tilt_force_.segment<2>(2 * k);
  }
  rhs += consistent_gravity_;
  lateral_product_ = consistent_mass_factor_.solve(rhs);
  for (int k = 0; k < node_count_; ++k) {
    dydt.segment<2>(velocityOffset(k)) = lateral_product_.segment<2>(4 * k);
    dydt.segment<2>(tiltRateOffset(k)) = lateral_product_.segment<2>(4 * k + 2);
  }
}

Eigen::VectorXd DirectFormulation::staticEquilibrium() const {
  // Unknowns are amplitudes z along directions in the state (columns of
  // `directions`): every body's x, y, every node's tilts and every housing's
  // coordinates, or for a
  // reduced rotor its lateral modal coordinates in place of the nodes'. The
  // residual is the matching generalised accelerations (rows of `weights`
  // applied to dy/dt; for a mode, Phi^T M qdd) with all rates (spins
  // included) zero, so that neither the unbalance nor friction acts.
  const int first_body = reduced_ ? node_count_ : 0;
  const Eigen::Index modal = reduced_ ? lateral_basis_.cols() : 0;
  // Element states that are unknowns too (a controlled AMB's integral and
  // coil currents), with their rates as residuals.
  std::vector<Eigen::Index> element_states;
  for (const auto& element : elements_)
    for (int i = 0; i < element->internalStateCount(); ++i)
      if (element->internalStateInEquilibrium(i))
        element_states.push_back(element->internalStateOffset() + i);
  const Eigen::Index n = 2 * (body_count_ - first_body) +
                         (reduced_ ? modal : 2 * node_count_) + 4 * housingCount() +
                         static_cast<Eigen::Index>(element_states.size());
  Eigen::MatrixXd directions = Eigen::MatrixXd::Zero(state_size_, n), weights = Eigen::MatrixXd::Zero(n, state_size_);
  Eigen::Index j = 0;
  for (Eigen::Index m = 0; m < modal; ++m, ++j)
    for (int k = 0; k < node_count_; ++k)
      for (int i = 0; i < 2; ++i) {
        directions(positionOffset(k) + i, j) = lateral_basis_(4 * k + i, m);
        directions(tiltOffset(k) + i, j) = lateral_basis_(4 * k + 2 + i, m);
        weights(j, velocityOffset(k) + i) = lateral_mass_basis_(4 * k + i, m);
        weights(j, tiltRateOffset(k) + i) = lateral_mass_basis_(4 * k + 2 + i, m);
      }
  for (int k = first_body; k < body_count_; ++k)
    for (int i = 0; i < 2; ++i, ++j) {
      directions(positionOffset(k) + i, j) = 1;
      weights(j, velocityOffset(k) + i) = 1;
    }
  if (!reduced_)
    for (int k = 0; k < node_count_; ++k)
      for (int i = 0; i < 2; ++i, ++j) {
        directions(tiltOffset(k) + i, j) = 1;
        weights(j, tiltRateOffset(k) + i) = 1;
      }
  for (int h = 0; h < housingCount(); ++h)
    for (int i = 0; i < 4; ++i, ++j) {
      directions(housingOffset(h) + i, j) = 1;
      weights(j, housingRateOffset(h) + i) = 1;
    }
  for (const Eigen::Index z : element_states) {
    directions(z, j) = 1;
    weights(j, z) = 1;
    ++j;
  }
  // The scale of an amplitude: where its largest coordinate reaches that
  // coordinate's own scale (for a unit direction, that scale).
  const Eigen::VectorXd state_scales = stateScales();
  Eigen::VectorXd scales(n);
  for (Eigen::Index c = 0; c < n; ++c) {
    scales[c] = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < state_size_; ++i)
      if (directions(i, c) != 0) scales[c] = std::min(scales[c], state_scales[i] / std::abs(directions(i, c)));
  }

  Eigen::VectorXd z = Eigen::VectorXd::Zero(n), dydt(state_size_);
  auto residual = [&](const Eigen::VectorXd& amplitudes) {
    const Eigen::VectorXd state = directions * amplitudes;
    derivatives(0, state, dydt);
    return Eigen::VectorXd(weights * dydt);
  };
  Eigen::MatrixXd jacobian(n, n);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::VectorXd r0 = residual(z);
    for (Eigen::Index c = 0; c < n; ++c) {
      // Central differences on a millionth of the coordinate's scale: the
      // forces are linear except at contacts, where this resolves the kink.
      const double h = 1e-6 * scales[c];
      Eigen::VectorXd shifted = z;
      shifted[c] += h;
      const Eigen::VectorXd r_plus = residual(shifted);
      shifted[c] -= 2 * h;
      jacobian.col(c) = (r_plus - residual(shifted)) / (2 * h);
    }
    const Eigen::VectorXd step = jacobian.fullPivLu().solve(-r0);
    if (!step.allFinite())
      throw std::runtime_error("direct formulation: no static equilibrium (a body without "
                               "support?)");
    z += step;
    const double largest = step.cwiseAbs().cwiseQuotient(scales).maxCoeff();
    if (largest < 1e-10) return directions * z;
  }
  throw std::runtime_error("direct formulation: the static equilibrium did not converge in 30 "
                           "Newton steps");
}

// ---------------------------------------------------------------------------
// Housings on mounts

void DirectFormulation::setUpHousings() {
  for (const auto& h : housings_)
    if (!(h.mass_kg > 0) || !(h.diametral_inertia_kg_m2 > 0))
      throw std::invalid_argument("direct formulation: housing '" + h.name +
                                  "' needs a positive mass and diametral inertia");
  housing_offset_ = state_size_;
  state_size_ += 8 * housingCount();
  housing_force_ = Eigen::VectorXd::Zero(4 * housingCount());
}

void DirectFormulation::housingDerivatives(const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const {
  for (int h = 0; h < housingCount(); ++h) {
    const Housing& housing = housings_[h];
    const Eigen::Index q = housingOffset(h), u = housingRateOffset(h);
    dydt.segment<4>(q) = y.segment<4>(u);
    const double* f = housing_force_.data() + 4 * h;
    dydt[u] = f[0] / housing.mass_kg + gx_;
    dydt[u + 1] = f[1] / housing.mass_kg + gy_;
    dydt[u + 2] = f[2] / housing.diametral_inertia_kg_m2;
    dydt[u + 3] = f[3] / housing.diametral_inertia_kg_m2;
  }
}

}  // namespace rotordrop::direct
