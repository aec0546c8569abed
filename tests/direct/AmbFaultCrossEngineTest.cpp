// The two engines on the shipped compressor rotor on controlled AMBs
// (models/compressor/drop_controlled_ambs.xml) with faults instead of its
// power loss: at 2 ms the non-drive-end sensor's x axis drifts (gain 0.8,
// offset 30 um) and the drive-end AMB's x axis (the load's) loses power,
// while its y axis keeps controlling. They share only the model
// description, so their agreement checks both implementations of the fault
// laws (AmbFaultState.h applied in each engine's element).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/CrossEngineChecks.h"
#include "common/OneMassAmbModel.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

using test::channelValue;

TEST(AmbFaultCrossEngine, SensorDriftAndOneAxisPowerLossAgreeInBothEngines) {
  ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) +
                                     "/compressor/drop_controlled_ambs.xml");
  ASSERT_EQ(m.failures.size(), 1u);
  // The rotor starts levitated (the static equilibrium with the integrals),
  // so a short levitated phase suffices; the drive end reaches its ring
  // some 6 ms after the power loss.
  const double t_f = 0.002;
  FailureEvent sensor;
  sensor.time_s = t_f;
  sensor.elements = {"amb_nde"};
  sensor.mode = FailureMode::Sensor;
  sensor.axis = FailureAxis::X;
  sensor.sensor_gain = 0.8;
  sensor.sensor_offset_m = 30e-6;
  FailureEvent power_loss;
  power_loss.time_s = t_f;
  power_loss.elements = {"amb_de"};
  power_loss.axis = FailureAxis::X;
  m.failures = {sensor, power_loss};
  m.simulation.end_time_s = t_f + 0.007;

  const Trajectory simbody = simulateWithSimbody(m);
  m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
  const Trajectory direct_run = simulateDirect(m);
  ASSERT_EQ(simbody.samples.size(), direct_run.samples.size());

  // Up to the first impact, if the drive end reaches its ring (the drop is
  // the paper cases' business), else to the end.
  const double until = expectStationsAgreeBeforeAnyContact(m, simbody, direct_run, 3e-6);
  EXPECT_GT(until, t_f + 2e-3) << "the force decays over milliseconds, not in one step";
  const double clearance = m.ring_contacts[0].radial_clearance_m;

  const double i0 = m.controlled_magnetic_bearings[0].bias_current_A;
  const double load = 0.5 * 192 * 9.81;
  std::size_t compared = 0;
  for (std::size_t k = 0; k < direct_run.samples.size(); ++k) {
    if (direct_run.samples[k].time_s >= until) break;
    for (const auto& amb : m.controlled_magnetic_bearings)
      for (const char* axis : {"x", "y"}) {
        for (const char* quantity : {"control_current_", "sensed_"}) {
          const std::string column = amb.name + "." + quantity + axis;
          const double scale = quantity[0] == 'c' ? i0 : clearance;
          EXPECT_NEAR(channelValue(simbody, k, column), channelValue(direct_run, k, column),
                      3e-6 * scale)
              << column << " at " << direct_run.samples[k].time_s;
        }
        const std::string force = amb.name + ".force_" + axis;
        EXPECT_NEAR(channelValue(simbody, k, force), channelValue(direct_run, k, force), 3e-6 * load)
            << force << " at " << direct_run.samples[k].time_s;
      }
    ++compared;
  }
  EXPECT_GT(compared, 60u);

  // What the faults did, in both: the drive end's x current decays while
  // its y axis stays at the sensor centre.
  const std::size_t at_fault = test::firstSampleAt(direct_run, t_f);
  const std::size_t later = test::firstSampleAt(direct_run, t_f + 0.004);
  ASSERT_LT(direct_run.samples[later].time_s, until);
  const double air_gap = m.controlled_magnetic_bearings[0].air_gap_m;
  for (const Trajectory* t : {&simbody, &direct_run}) {
    EXPECT_LT(std::abs(channelValue(*t, later, "amb_de.control_current_x")),
              0.5 * std::abs(channelValue(*t, at_fault, "amb_de.control_current_x")));
    EXPECT_LT(std::abs(channelValue(*t, later, "amb_de.sensed_y")), 0.02 * air_gap);
  }
}

}  // namespace
}  // namespace rotordrop
