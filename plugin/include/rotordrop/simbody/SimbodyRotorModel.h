#pragma once
// Builds the Simbody system of a ModelDescription with rotordrop's elements.

#include <map>
#include <string>
#include <vector>

#include <Simbody.h>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/FailableForce.h"
#include "rotordrop/simbody/RingContact.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// The multibody system of a rotor-drop model. Each station and race is a
/// body on a MobilizedBody::Planar from Ground (q = [theta, x, y], u = its
/// rates) whose origin is the geometric centre; a station's mass centre sits
/// at (e_u, 0, 0) in the body, with J about the mass centre, so Simbody itself
/// produces the unbalance coupling. Gravity is a Force::Gravity; every other
/// force is a rotordrop FailableForce, failed on schedule by an
/// ElementFailureHandler per failure time.
class SimbodyRotorModel {
 public:
  explicit SimbodyRotorModel(const ModelDescription& model);
  SimbodyRotorModel(const SimbodyRotorModel&) = delete;
  SimbodyRotorModel& operator=(const SimbodyRotorModel&) = delete;

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  /// For adding further forces of one's own before makeInitialState().
  SimTK::GeneralForceSubsystem& forces() { return forces_; }
  const ModelDescription& description() const { return model_; }

  /// State at t = 0 (realizing the topology first): all coordinates zero,
  /// stations at their initial spin, elements working, friction anchors relaxed.
  SimTK::State makeInitialState();

  const std::vector<SimTK::MobilizedBody::Planar>& stations() const { return stations_; }
  const std::vector<SimTK::MobilizedBody::Planar>& races() const { return races_; }
  const std::vector<RingContact>& contacts() const { return contacts_; }
  /// The force element with this model name; throws std::out_of_range.
  const FailableForce& element(const std::string& name) const;

  /// Trajectory with names filled and no samples.
  Trajectory emptyTrajectory() const;
  /// The sample of a state realized to at least Stage::Velocity.
  TrajectorySample sample(const SimTK::State& state) const;

 private:
  void addBodies();
  void addElements();
  void addEvents();
  const SimTK::MobilizedBody& stationBody(const std::string& name) const;

  ModelDescription model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBody::Planar> stations_;
  std::vector<SimTK::MobilizedBody::Planar> races_;
  std::vector<RingContact> contacts_;
  std::map<std::string, FailableForce> elements_;
};

}  // namespace rotordrop
