#pragma once
// What the failures so far have done to a controlled magnetic bearing, per
// lateral axis (docs/theory.md, "Controlled magnetic bearing", "Faults").
// Both engines keep one per bearing (the direct element in a member, the
// Simbody element in a discrete variable of the State) and apply to it each
// failure that names the bearing, in time order, so that several failures
// compose the same way in both: a power loss is for good, a later sensor
// fault replaces an earlier one's reading, a later amplifier fault its
// saturation. A stuck sensor freezes the reading it gives at the failure
// instant (through any earlier sensor fault), which later sensor faults
// replace as any reading law. The laws that read it stay in each engine's
// element.

#include <algorithm>
#include <limits>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// One axis of a controlled AMB under its faults; the defaults are the
/// healthy axis.
struct AmbAxisFault {
  /// The amplifier lost its power: the coils discharge with L/R.
  bool power_lost = false;
  /// The controller sees sensor_gain x + sensor_offset_m for the sensor's
  /// true x (and sensor_gain x_dot for its rate: the offset is constant).
  double sensor_gain = 1;
  double sensor_offset_m = 0;
  /// An amplifier fault's saturation of |ic| [A]; the bearing's own
  /// current_limit still applies (the smaller one acts).
  double current_limit_A = std::numeric_limits<double>::infinity();

  double sensed_m(double x_m) const { return sensor_gain * x_m + sensor_offset_m; }
  double sensedRate_m_s(double v_m_s) const { return sensor_gain * v_m_s; }
  double currentLimit_A(double bearing_limit_A) const {
    return std::min(bearing_limit_A, current_limit_A);
  }
};

/// Both axes (0: x, 1: y) of a controlled AMB under its faults.
struct AmbFaultState {
  AmbAxisFault axis[2];

  /// Applies one failure that names the bearing to the axes it acts on;
  /// sensor_m is the sensor's true displacement per axis at the failure
  /// instant (what a stuck sensor freezes; the other modes do not read it).
  void apply(const FailureEvent& failure, const double (&sensor_m)[2]) {
    for (int a = 0; a < 2; ++a) {
      if (!failure.actsOnAxis(a)) continue;
      AmbAxisFault& fault = axis[a];
      switch (failure.mode) {
        case FailureMode::PowerLoss: fault.power_lost = true; break;
        case FailureMode::Sensor:
          fault.sensor_gain = failure.sensor_gain;
          fault.sensor_offset_m = failure.sensor_offset_m;
          break;
        case FailureMode::Amplifier: fault.current_limit_A = failure.current_limit_A; break;
        case FailureMode::SensorStuck:
          // The reading the controller had, held: gain 0, its value as the
          // offset, so its rate reads 0.
          fault.sensor_offset_m = fault.sensed_m(sensor_m[a]);
          fault.sensor_gain = 0;
          break;
      }
    }
  }
  /// Both axes lost power: the whole bearing failed as it did before the
  /// fault modes (the element's failed flag).
  bool powerLost() const { return axis[0].power_lost && axis[1].power_lost; }
};

}  // namespace rotordrop
