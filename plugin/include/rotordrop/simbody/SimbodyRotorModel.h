#pragma once
// Builds the Simbody system of a ModelDescription with rotordrop's elements.

#include "rotordrop/simbody/SimbodyBuildFlavour.h"  // NDEBUG must match Simbody's
#include <map>
#include <string>
#include <vector>

#include <Simbody.h>

#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/simbody/DriveTorque.h"
#include "rotordrop/simbody/FailableForce.h"
#include "rotordrop/simbody/FailureTrigger.h"
#include "rotordrop/simbody/FluidFilmBearing.h"
#include "rotordrop/simbody/HousingMount.h"
#include "rotordrop/simbody/MagneticBearing.h"
#include "rotordrop/simbody/ControlledMagneticBearing.h"
#include "rotordrop/simbody/RaceSupport.h"
#include "rotordrop/simbody/BallBearing.h"
#include "rotordrop/simbody/HousingStop.h"
#include "rotordrop/simbody/RingContact.h"
#include "rotordrop/simbody/RotorNodeBody.h"
#include "rotordrop/simbody/SimbodyElementContext.h"
#include "rotordrop/simbody/SimbodyLinearization.h"
#include "rotordrop/simbody/TimoshenkoBeam.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// The multibody system of a rotor-drop model. Each race is a body on a
/// MobilizedBody::Planar from Ground (q = [theta, x, y], u = its rates) whose
/// origin is the geometric centre, its plane at z = the race's position.
/// The rotor is either
///  - lumped (the paper's form): each station a Planar body like a race,
///    its mass centre at (e_u, 0, 0) in the body, with J about the mass centre,
///    so Simbody itself produces the unbalance coupling; or
///  - flexible (model.hasFlexibleRotor()): one RotorNodeBody (5 DOF) per node
///    of model.rotor_meshes[0], joined by a TimoshenkoBeam per mesh element;
///    the model's stations with that rotor are its nodes (matched by
///    position_m), and the elements attach to their nodes' bodies.
/// Gravity is a Force::Gravity; every other force except the beams is a
/// rotordrop FailableForce, failed on schedule by an ElementFailureHandler per
/// failure time.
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
  /// stations (flexible: every node at the rotor's initial spin) and races at
  /// their initial spin, elements working, friction anchors relaxed; for a
  /// flexible rotor with start_at_equilibrium, then moved to its static
  /// equilibrium (findStaticEquilibrium). Throws std::runtime_error if that
  /// does not converge.
  SimTK::State makeInitialState();

  /// Moves the lateral and tilt coordinates of the nodes and races (or, for a
  /// lumped rotor, the stations' and races' x, y) to where all forces
  /// balance at the state's speeds, every element as the state has it:
  /// solveStaticEquilibrium on equilibriumCoordinates().
  StaticEquilibriumResult findStaticEquilibrium(SimTK::State& state) const;
  /// Every lateral and tilt coordinate: per node x, y, theta_x, theta_y (in
  /// node order), per lumped station x, y, then per race x, y. Spin angles
  /// and rates are not included (cyclic coordinates, parameters of a
  /// linearisation).
  std::vector<GeneralizedCoordinate> equilibriumCoordinates() const;
  /// The elements' Z states the static equilibrium solves for beside those
  /// coordinates (each controlled AMB's equilibriumStates(), in model order;
  /// empty without one): the states of the closed loop, which a
  /// linearisation of it takes too (SimbodyClosedLoopPoles.h). state must be
  /// realized to at least Stage::Model.
  std::vector<SimTK::ZIndex> equilibriumElementStates(const SimTK::State& state) const;

  /// The lumped stations' bodies (empty for a flexible rotor).
  const std::vector<SimTK::MobilizedBody::Planar>& stations() const { return stations_; }
  /// The flexible rotor's nodes in mesh order, and its beam elements
  /// (element k between nodes k and k+1; empty for a lumped rotor).
  const std::vector<RotorNodeBody>& nodes() const { return nodes_; }
  /// The model's housings (ModelDescription::housings): RotorNodeBody chains
  /// whose spin is held at zero (Motion::Steady), so a casing translates and
  /// tilts but does not turn, carried by HousingMounts to Ground.
  const std::vector<RotorNodeBody>& housings() const { return housings_; }
  const std::vector<TimoshenkoBeam>& beams() const { return beams_; }
  /// The body of the station with this model name (a Planar station or a node body).
  const SimTK::MobilizedBody& stationBody(const std::string& name) const;
  const std::vector<SimTK::MobilizedBody::Planar>& races() const { return races_; }
  const std::vector<RingContact>& contacts() const { return contacts_; }
  /// The force element with this model name; throws std::out_of_range.
  const FailableForce& element(const std::string& name) const;

  /// The elements' output channels, modelOutputChannels(description())
  /// (trajectory/ModelOutputChannels.h): the order sampleChannels fills.
  const std::vector<OutputChannel>& channels() const { return channels_; }
  /// Each channel's value at a state realized to at least Stage::Velocity,
  /// from the elements' own reports (a failed element reports zeros). values
  /// is resized to channels().size(): no allocation once it has that size.
  void sampleChannels(const SimTK::State& state, std::vector<double>& values) const;

  /// Trajectory with names and channels filled and no samples.
  Trajectory emptyTrajectory() const;
  /// The sample of a state realized to at least Stage::Velocity.
  TrajectorySample sample(const SimTK::State& state) const;

  /// The failures that acted up to the state's time and the triggers met
  /// by then (Trajectory::failures), in the order they were met.
  std::vector<FailureRecord> failureRecords(const SimTK::State& state) const;
  /// The localisation window of the triggered failures' events (Simbody's
  /// EventTriggerInfo, relative to its time scale and accuracy).
  static constexpr double kTriggerWindow = 1e-6;

 private:
  void addBodies();
  void addFlexibleRotor();
  void addHousings();
  /// The body carrying a stator at axial position_m (a housing, or Ground
  /// when housing is empty) and the stator centre in that body.
  std::pair<const SimTK::MobilizedBody*, SimTK::Vec3> statorOf(const std::string& housing,
                                                             double position_m) const;
  void addElements();
  /// The kinds declared beside their elements (RegisteredElements.h).
  void addRegisteredElements();
  void addEvents();
  /// The triggered failures' handlers (FailureTrigger.h).
  void addFailureTriggers();
  /// Axial position of a station (0 for lumped stations).
  double stationPosition(int station) const;

  ModelDescription model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBody::Planar> stations_;
  std::vector<RotorNodeBody> nodes_;
  std::vector<RotorNodeBody> housings_;
  std::vector<TimoshenkoBeam> beams_;
  /// Flexible rotor: the node of each model station.
  std::vector<int> station_nodes_;
  std::vector<SimTK::MobilizedBody::Planar> races_;
  std::vector<RingContact> contacts_;
  std::map<std::string, FailableForce> elements_;
  /// The elements that report channels, each kind in model order.
  std::vector<MagneticBearing> magnetic_bearings_;
  std::vector<FluidFilmBearing> fluid_film_bearings_;
  std::vector<RaceSupport> race_supports_;
  std::vector<HousingMount> mounts_;
  std::vector<ControlledMagneticBearing> controlled_magnetic_bearings_;
  std::vector<OutputChannel> channels_;
  std::vector<DriveTorque> drives_;
  std::vector<BallBearing> ball_bearings_;
  /// The registered kinds' elements (kind order, then model order) and how
  /// many channels each writes.
  std::vector<NamedSimbodyElement> registered_;
  std::vector<std::size_t> registered_channel_counts_;
  /// The race supports' housing stops, not failing elements.
  std::vector<HousingStop> housing_stops_;
  /// Each triggered failure's clock, with its index in model_.failures.
  std::vector<std::pair<std::size_t, FailureTriggerClock>> trigger_clocks_;
  /// Made by addFailureTriggers, added to the system last (addEvents).
  TriggerCheckHandler* trigger_check_ = nullptr;
};

}  // namespace rotordrop
