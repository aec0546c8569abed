// Failures set off by a condition (a displacement limit, an overload) with
// a delay, in both engines, against closed forms: a mass falling freely from
// rest reaches a displacement a at sqrt(2 a / g); a mass released at the
// centre of a spring k under gravity carries |F| = m g (1 - cos w t), so its
// force reaches a level F at acos(1 - F / (m g)) / w.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/RunSummary.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

constexpr double kG = 9.81;

/// One 1 kg station on two magnetic bearings: "amb" (k, no damping) and
/// "spare" (no force at all), gravity along x; the failures as given.
std::string rig(const std::string& failures, double stiffness_N_m, const std::string& simulation) {
  return R"(<rotordrop format="1">
  <gravity x="9.81" y="0"/>
  <station name="m" mass="1" polar_inertia="0.01" shaft_radius="0.02"/>
  <magnetic_bearing name="amb" station="m" stiffness=")" +
         std::to_string(stiffness_N_m) + R"(" damping="0"/>
  <magnetic_bearing name="spare" station="m" stiffness="0" damping="0"/>
  )" + failures + "\n  " + simulation + "\n</rotordrop>";
}

const std::string kDormandPrince =
    R"(<simulation end_time="0.01" output_interval="1e-4" integrator="dormand-prince" accuracy="1e-8"/>)";
const std::string kRk4 =
    R"(<simulation end_time="0.01" output_interval="1e-4" integrator="rk4" step="3e-4"/>)";
const std::string kSimbody =
    R"(<simulation end_time="0.01" output_interval="1e-4" integrator="rk-merson" accuracy="1e-8"/>)";

const FailureRecord* recordOf(const Trajectory& run, std::size_t failure) {
  for (const auto& record : run.failures)
    if (record.failure == failure) return &record;
  return nullptr;
}

const std::string kFreeFallTrip = R"(<failure time="0" elements="amb"/>
  <failure elements="spare" trigger="displacement" station="m" above="0.2e-3"/>)";

TEST(TriggeredFailure, DisplacementTripOfAFreeFallIsAtTheClosedFormTimeInBothEngines) {
  const double expected_s = std::sqrt(2 * 0.2e-3 / kG);
  for (const std::string& simulation : {kDormandPrince, kRk4}) {
    SCOPED_TRACE(simulation);
    const Trajectory run = simulateDirect(readModelString(rig(kFreeFallTrip, 1e4, simulation), "fall.xml"));
    ASSERT_EQ(run.failures.size(), 2u);
    const FailureRecord* trip = recordOf(run, 1);
    ASSERT_NE(trip, nullptr);
    // Both integrators are exact on the parabola; what is left is the location.
    EXPECT_NEAR(trip->condition_time_s, expected_s, 1e-12);
    EXPECT_EQ(trip->time_s, trip->condition_time_s);
    EXPECT_TRUE(std::isnan(recordOf(run, 0)->condition_time_s));
  }
  const Trajectory simbody = simulateWithSimbody(readModelString(rig(kFreeFallTrip, 1e4, kSimbody), "fall.xml"));
  const FailureRecord* trip = recordOf(simbody, 1);
  ASSERT_NE(trip, nullptr);
  EXPECT_NEAR(trip->condition_time_s, expected_s, 1e-8);
}

TEST(TriggeredFailure, SummaryJsonSaysWhenEachEngineTripped) {
  for (int engine = 0; engine < 2; ++engine) {
    const ModelDescription model =
        readModelString(rig(kFreeFallTrip, 1e4, engine ? kSimbody : kDormandPrince), "fall.xml");
    const Trajectory run = engine ? simulateWithSimbody(model) : simulateDirect(model);
    std::ostringstream out;
    writeRunSummaryJson(out, model, run, computeDropMetrics(model, run));
    const std::string json = out.str();
    // The run's own record (only the run knows when a trigger was met).
    EXPECT_NE(json.find("\"trigger\": \"displacement\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"condition_time_s\": 0.00638"), std::string::npos) << json;  // sqrt(2 a / g)
    EXPECT_NE(json.find("\"acted\": true"), std::string::npos) << json;
  }
}

TEST(TriggeredFailure, TheCutStepEmitsNoSampleBeyondTheTriggerAndStaysOnTheGrid) {
  // The trip lies inside a step (RK4: 0.3 ms steps, the trip at 6.386 ms);
  // every sample is still on the 0.1 ms grid, exactly once, and on the
  // parabola, so nothing of the cut step past the trip was output twice or
  // from a stale state.
  for (const std::string& simulation : {kDormandPrince, kRk4}) {
    SCOPED_TRACE(simulation);
    const Trajectory run = simulateDirect(readModelString(rig(kFreeFallTrip, 1e4, simulation), "fall.xml"));
    ASSERT_EQ(run.samples.size(), 101u);
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const double t = run.samples[k].time_s;
      EXPECT_NEAR(t, static_cast<double>(k) * 1e-4, 1e-15) << k;
      EXPECT_NEAR(run.samples[k].stations[0].x_m, 0.5 * kG * t * t, 1e-14) << "t = " << t;
    }
  }
}

TEST(TriggeredFailure, OverloadTripActsAfterItsDelayAndTheSpringForceFollowsTheClosedForm) {
  // |amb.force_x| = m g (1 - cos w t) reaches m g / 2 at (pi / 3) / w; the
  // AMB fails 2 ms later and reports zero from then on.
  const double k = 1e4, w = std::sqrt(k / 1.0);
  const double met_s = (M_PI / 3) / w, fails_s = met_s + 0.002;
  const std::string failure =
      R"(<failure elements="amb" trigger="channel" channel="amb.force_x" above="4.905" delay="0.002"/>)";
  const std::string simulation =
      R"(<simulation end_time="0.02" output_interval="1e-4" integrator="dormand-prince" accuracy="1e-9"/>)";
  const Trajectory run = simulateDirect(readModelString(rig(failure, k, simulation), "overload.xml"));
  ASSERT_EQ(run.failures.size(), 1u);
  EXPECT_NEAR(run.failures[0].condition_time_s, met_s, 1e-9);
  EXPECT_EQ(run.failures[0].time_s, run.failures[0].condition_time_s + 0.002);  // exactly the delay
  const int force = run.channelIndex("amb.force_x");
  ASSERT_GE(force, 0);
  for (const auto& sample : run.samples) {
    const double t = sample.time_s, value = sample.channels[static_cast<std::size_t>(force)];
    if (t < fails_s - 1e-9)
      EXPECT_NEAR(value, -kG * (1 - std::cos(w * t)), 1e-6) << "t = " << t;
    else if (t > fails_s + 1e-9)
      EXPECT_EQ(value, 0.0) << "t = " << t;
  }

  const std::string simbody_simulation =
      R"(<simulation end_time="0.02" output_interval="1e-4" integrator="rk-merson" accuracy="1e-8"/>)";
  const Trajectory simbody = simulateWithSimbody(readModelString(rig(failure, k, simbody_simulation), "overload.xml"));
  ASSERT_EQ(simbody.failures.size(), 1u);
  EXPECT_NEAR(simbody.failures[0].condition_time_s, met_s, 1e-7);
  EXPECT_DOUBLE_EQ(simbody.failures[0].time_s, simbody.failures[0].condition_time_s + 0.002);
  const int simbody_force = simbody.channelIndex("amb.force_x");
  for (const auto& sample : simbody.samples)
    if (sample.time_s > simbody.failures[0].time_s + 1e-9)
      EXPECT_EQ(sample.channels[static_cast<std::size_t>(simbody_force)], 0.0) << sample.time_s;
}

TEST(TriggeredFailure, TheDropWindowsStartWhenTheTriggeredFailureActs) {
  // The only failure is the overload trip above: the machine drops at
  // (pi / 3) / w + delay, which no schedule in the model says. The metrics
  // must take the drop from the run, not see a run without a drop.
  const double k = 1e4, w = std::sqrt(k / 1.0);
  const double fails_s = (M_PI / 3) / w + 0.002;
  const std::string failure =
      R"(<failure elements="amb" trigger="channel" channel="amb.force_x" above="4.905" delay="0.002"/>)";
  const std::string simulation =
      R"(<simulation end_time="0.02" output_interval="1e-4" integrator="dormand-prince" accuracy="1e-9"/>)";
  const ModelDescription model = readModelString(rig(failure, k, simulation), "overload.xml");
  const std::vector<std::string> labels = possibleWindowLabels(model, 0.02);
  EXPECT_EQ(labels, (std::vector<std::string>{"before drop", "drop", "after drop"}));
  for (int engine = 0; engine < 2; ++engine) {
    SCOPED_TRACE(engine ? "simbody" : "direct");
    const ModelDescription run_model =
        engine ? readModelString(rig(failure, k, R"(<simulation end_time="0.02" output_interval="1e-4" integrator="rk-merson" accuracy="1e-8"/>)"), "overload.xml")
               : model;
    const Trajectory run = engine ? simulateWithSimbody(run_model) : simulateDirect(run_model);
    const DropMetrics metrics = computeDropMetrics(run_model, run);
    EXPECT_NEAR(metrics.drop_time_s, fails_s, engine ? 1e-7 : 1e-9);
    ASSERT_EQ(metrics.windows.size(), 2u);  // the 0.1 s drop window reaches the end
    EXPECT_EQ(metrics.windows[0].label, "before drop");
    EXPECT_EQ(metrics.windows[0].end_s, metrics.drop_time_s);
    EXPECT_EQ(metrics.windows[1].label, "drop");
    EXPECT_EQ(metrics.windows[1].start_s, metrics.drop_time_s);
  }
  // Without the run's records (a trajectory read back from its CSV) only the
  // schedule is known, and it has no failure.
  Trajectory read_back = simulateDirect(model);
  read_back.failures.clear();
  EXPECT_TRUE(std::isnan(dropTime(model, read_back)));
}

TEST(TriggeredFailure, TheStepHistorySeesTheCutStepEndAtTheTrip) {
  // Without delay the AMB fails at the trip: the largest |force| any step
  // saw is the trip level, not the end of a step that went past it.
  const std::string failure =
      R"(<failure elements="amb" trigger="channel" channel="amb.force_x" above="4.905"/>)";
  // The trip is at 10.47 ms.
  for (const std::string& simulation :
       {std::string(R"(<simulation end_time="0.02" output_interval="1e-4" integrator="dormand-prince" accuracy="1e-8"/>)"),
        std::string(R"(<simulation end_time="0.02" output_interval="1e-4" integrator="rk4" step="3e-4"/>)")}) {
    SCOPED_TRACE(simulation);
    const Trajectory run = simulateDirect(readModelString(rig(failure, 1e4, simulation), "overload.xml"));
    ASSERT_EQ(run.failures.size(), 1u);
    const int force = run.channelIndex("amb.force_x");
    const ChannelStepRecord& record = run.step_history.channels.at(static_cast<std::size_t>(force));
    EXPECT_NEAR(record.min_value, -4.905, 1e-9);
    EXPECT_NEAR(record.min_time_s, run.failures[0].time_s, 1e-12);
  }
}

TEST(TriggeredFailure, ATriggerThatIsNeverMetChangesNothing) {
  const std::string scheduled = R"(<failure time="0.002" elements="amb"/>)";
  const std::string never = scheduled + R"(
  <failure elements="spare" trigger="displacement" station="m" above="1"/>
  <failure elements="spare" trigger="channel" channel="amb.force_y" above="1e6" delay="0.001"/>)";
  for (const std::string& simulation : {kDormandPrince, kRk4}) {
    SCOPED_TRACE(simulation);
    const Trajectory a = simulateDirect(readModelString(rig(scheduled, 1e4, simulation), "a.xml"));
    const Trajectory b = simulateDirect(readModelString(rig(never, 1e4, simulation), "b.xml"));
    ASSERT_EQ(a.samples.size(), b.samples.size());
    EXPECT_EQ(a.statistics.steps_taken, b.statistics.steps_taken);
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      EXPECT_EQ(a.samples[k].time_s, b.samples[k].time_s);
      EXPECT_EQ(a.samples[k].stations[0].x_m, b.samples[k].stations[0].x_m) << k;
      EXPECT_EQ(a.samples[k].stations[0].y_m, b.samples[k].stations[0].y_m) << k;
      EXPECT_EQ(a.samples[k].channels, b.samples[k].channels) << k;
    }
    ASSERT_EQ(b.failures.size(), 1u);  // only the scheduled one acted
    EXPECT_EQ(b.failures[0].failure, 0u);
  }
  const Trajectory a = simulateWithSimbody(readModelString(rig(scheduled, 1e4, kSimbody), "a.xml"));
  const Trajectory b = simulateWithSimbody(readModelString(rig(never, 1e4, kSimbody), "b.xml"));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    EXPECT_EQ(a.samples[k].stations[0].x_m, b.samples[k].stations[0].x_m) << k;
  ASSERT_EQ(b.failures.size(), 1u);
}

TEST(TriggeredFailure, AConditionThatHoldsAtTheStartFiresAtZero) {
  // The mass is moved 1 mm at t = 0, beyond a 0.5 mm limit: no sign change
  // ever shows it, the check after the start's events does.
  const std::string failures = R"(<failure elements="amb" trigger="displacement" station="m" above="0.5e-3" delay="1e-3"/>
  <perturbation time="0" body="m" dx="1e-3"/>)";
  const Trajectory direct = simulateDirect(readModelString(rig(failures, 1e4, kDormandPrince), "start.xml"));
  ASSERT_EQ(direct.failures.size(), 1u);
  EXPECT_EQ(direct.failures[0].condition_time_s, 0.0);
  EXPECT_EQ(direct.failures[0].time_s, 1e-3);
  const Trajectory simbody = simulateWithSimbody(readModelString(rig(failures, 1e4, kSimbody), "start.xml"));
  ASSERT_EQ(simbody.failures.size(), 1u);
  EXPECT_EQ(simbody.failures[0].condition_time_s, 0.0);
  EXPECT_EQ(simbody.failures[0].time_s, 1e-3);
}

TEST(TriggeredFailure, BothEnginesTripTheShippedCompressorAtTheSameTime) {
  // models/compressor/drop_protective_trip.xml: the NDE AMB loses power, the
  // NDE sensor point sinks, and the DE AMB trips at 0.15 mm (+2 ms). Both
  // engines start levitated, so a power loss at the start checks the same
  // laws at a tenth of the cost; the run ends just after the trip acts.
  ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) +
                                     "/compressor/drop_protective_trip.xml");
  ASSERT_EQ(m.failures.size(), 2u);
  ASSERT_TRUE(m.failures[1].triggered());
  m.failures[0].time_s = 0;
  m.simulation.end_time_s = 0.0085;
  const Trajectory simbody = simulateWithSimbody(m);
  m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
  const Trajectory direct = simulateDirect(m);
  const FailureRecord* a = recordOf(direct, 1);
  const FailureRecord* b = recordOf(simbody, 1);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  // The trip comes a few ms after the power loss (the coil currents decay
  // with L/R = 4 ms, then the end falls 0.15 mm), before the run's end.
  EXPECT_GT(a->condition_time_s, 0.003);
  EXPECT_LT(a->time_s, m.simulation.end_time_s);
  // The two engines agree on it to 1e-6 relative (measured: 5e-13 s).
  EXPECT_NEAR(a->condition_time_s, b->condition_time_s, 1e-6 * a->condition_time_s);
  EXPECT_DOUBLE_EQ(a->time_s - a->condition_time_s, 0.002);
  EXPECT_DOUBLE_EQ(b->time_s - b->condition_time_s, 0.002);
}

}  // namespace
}  // namespace rotordrop
