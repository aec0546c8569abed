#include "rotordrop/simbody/SimbodyModes.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "LevitatedAtRest.h"
#include "rotordrop/direct/LevitatedLinearSystem.h"

namespace rotordrop {

using namespace SimTK;

namespace {

// qdot = u of every coordinate, to the differences' rounding: A's top half
// is [0, I]. Entries of A21 reach (w_max)^2; the top half is exact but for
// the finite-difference noise of qdot itself, far below this.
constexpr double kKinematicTolerance = 1e-6;

}  // namespace

SimbodyModalModel::SimbodyModalModel(const ModelDescription& model) {
  if (!model.hasFlexibleRotor())
    (void)direct::levitatedMachine(model);  // throws the message that says what modes needs
  simbody_ = std::make_unique<SimbodyRotorModel>(detail::levitatedAtRest(model));
  equilibrium_ = simbody_->makeInitialState();
  simbody_->system().realize(equilibrium_, Stage::Acceleration);
  detail::requireOpenContacts(*simbody_, equilibrium_, "the modal analysis");
  for (const auto& node : simbody_->nodes())
    for (const auto dof : {RotorNodeBody::X, RotorNodeBody::Y, RotorNodeBody::Tilt1,
                           RotorNodeBody::Tilt2})
      coordinates_.push_back(node.coordinate(dof));

  Matrix full_mass;
  simbody_->matter().calcM(equilibrium_, full_mass);
  const int n = static_cast<int>(coordinates_.size());
  mass_.resize(n, n);
  std::vector<int> u(n);
  for (int i = 0; i < n; ++i)
    u[i] = coordinates_[i].body.getFirstUIndex(equilibrium_) + coordinates_[i].u;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) mass_(i, j) = full_mass(u[i], u[j]);
}

SimbodyModalModel::~SimbodyModalModel() = default;

int SimbodyModalModel::nodeCount() const { return static_cast<int>(simbody_->nodes().size()); }

LinearizedSystem SimbodyModalModel::linearization(double spin_rad_s) const {
  State state = equilibrium_;
  for (const auto& node : simbody_->nodes()) node.setU(state, RotorNodeBody::Spin, spin_rad_s);
  simbody_->system().realize(state, Stage::Velocity);
  return linearize(simbody_->system(), state, coordinates_);
}

direct::RotorLinearSystem SimbodyModalModel::linearSystem(double spin_rad_s) const {
  const LinearizedSystem linear = linearization(spin_rad_s);
  const int n = static_cast<int>(coordinates_.size());
  const double kinematic_error =
      std::max(linear.A.topLeftCorner(n, n).lpNorm<Eigen::Infinity>(),
               (linear.A.topRightCorner(n, n) - Eigen::MatrixXd::Identity(n, n))
                   .lpNorm<Eigen::Infinity>());
  if (!(kinematic_error < kKinematicTolerance))
    throw std::runtime_error("the Simbody linearisation does not have qdot = u (largest deviation " +
                             std::to_string(kinematic_error) + ")");
  direct::RotorLinearSystem system;
  system.mass = mass_;
  system.stiffness = -mass_ * linear.A.bottomLeftCorner(n, n);
  system.damping = -mass_ * linear.A.bottomRightCorner(n, n);
  system.gyroscopic = Eigen::MatrixXd::Zero(n, n);
  return system;
}

std::vector<direct::Mode> SimbodyModalModel::modes(double spin_rad_s,
                                                   const direct::ModalOptions& options) const {
  return direct::modalAnalysis(linearSystem(spin_rad_s), 0, options);
}

}  // namespace rotordrop
