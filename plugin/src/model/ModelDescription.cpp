#include "rotordrop/model/ModelDescription.h"

#include <algorithm>
#include <stdexcept>

namespace rotordrop {
namespace {
template <class Items>
int indexByName(const Items& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

const char* keyword(NormalForceLaw law) {
  switch (law) {
    case NormalForceLaw::LinearSpringDamper: return "linear";
    case NormalForceLaw::HertzViscous: return "hertz";
    case NormalForceLaw::HertzHuntCrossley: return "hunt-crossley";
  }
  throw std::invalid_argument("unknown NormalForceLaw value");
}

const char* keyword(FrictionLaw law) {
  switch (law) {
    case FrictionLaw::ElasticStickSlip: return "stick-slip";
    case FrictionLaw::Stribeck: return "stribeck";
    case FrictionLaw::None: return "none";
  }
  throw std::invalid_argument("unknown FrictionLaw value");
}

const char* keyword(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::RungeKuttaMersonAdaptive: return "rk-merson";
    case IntegratorKind::RungeKutta3Fixed: return "rk3";
    case IntegratorKind::RungeKuttaMersonFixed: return "rk-merson-fixed";
    case IntegratorKind::CPodes: return "cpodes";
    case IntegratorKind::CPodesThenRungeKuttaMerson: return "cpodes-rk-merson";
    case IntegratorKind::RungeKutta4Fixed: return "rk4";
    case IntegratorKind::DormandPrinceAdaptive: return "dormand-prince";
  }
  throw std::invalid_argument("unknown IntegratorKind value");
}

const char* keyword(MassDiscretisation mass) {
  switch (mass) {
    case MassDiscretisation::Lumped: return "lumped";
    case MassDiscretisation::Consistent: return "consistent";
  }
  throw std::invalid_argument("unknown MassDiscretisation value");
}

const char* keyword(RotorReduction reduction) {
  switch (reduction) {
    case RotorReduction::None: return "none";
    case RotorReduction::Modal: return "modal";
  }
  throw std::invalid_argument("unknown RotorReduction value");
}

const char* keyword(FailureMode mode) {
  switch (mode) {
    case FailureMode::PowerLoss: return "power_loss";
    case FailureMode::Sensor: return "sensor";
    case FailureMode::Amplifier: return "amplifier";
    case FailureMode::SensorStuck: return "sensor_stuck";
  }
  throw std::invalid_argument("unknown FailureMode value");
}

const char* keyword(FailureAxis axis) {
  switch (axis) {
    case FailureAxis::Both: return "both";
    case FailureAxis::X: return "x";
    case FailureAxis::Y: return "y";
  }
  throw std::invalid_argument("unknown FailureAxis value");
}

const char* keyword(AmbForceLaw law) {
  switch (law) {
    case AmbForceLaw::Linearised: return "linearised";
    case AmbForceLaw::Nonlinear: return "nonlinear";
  }
  throw std::invalid_argument("unknown AmbForceLaw value");
}

const char* keyword(AmbController controller) {
  switch (controller) {
    case AmbController::Pid: return "pid";
    case AmbController::TransferFunction: return "transfer_function";
  }
  throw std::invalid_argument("unknown AmbController value");
}

const char* keyword(FailureTrigger trigger) {
  switch (trigger) {
    case FailureTrigger::Time: return "time";
    case FailureTrigger::Displacement: return "displacement";
    case FailureTrigger::Channel: return "channel";
  }
  throw std::invalid_argument("unknown FailureTrigger value");
}

int ModelDescription::stationIndex(const std::string& name) const {
  return indexByName(stations, name);
}

int ModelDescription::raceIndex(const std::string& name) const {
  return indexByName(races, name);
}

int ModelDescription::housingIndex(const std::string& name) const {
  return indexByName(housings, name);
}

std::optional<double> ModelDescription::failureTime(const std::string& element) const {
  std::optional<double> earliest;
  for (const auto& failure : failures)
    if (!failure.triggered() &&
        std::find(failure.elements.begin(), failure.elements.end(), element) !=
            failure.elements.end())
      if (!earliest || failure.time_s < *earliest) earliest = failure.time_s;
  return earliest;
}

double ModelDescription::ringRadius(const RingContactDescription& contact) const {
  const int station = stationIndex(contact.station);
  if (station < 0)
    throw std::invalid_argument("ring contact '" + contact.name +
                                "' names unknown station '" + contact.station + "'");
  return stations[station].shaft_radius_m + contact.radial_clearance_m;
}

}  // namespace rotordrop
