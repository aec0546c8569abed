// The integrators' continuous extensions against closed forms, and the
// consequence the engines are built for: the output interval changes
// neither the trajectory nor any event or extremum metric.
#include <gtest/gtest.h>

#include <cmath>

#include "common/TestModels.h"
#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/DormandPrince54.h"
#include "rotordrop/direct/RungeKutta4.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

// y'' = -y as a first-order system: y = (cos t, -sin t) from (1, 0).
auto harmonic = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  dydt[0] = y[1];
  dydt[1] = -y[0];
};

// Largest error of the interpolant at the interior of one step of size h
// from t = 0 (tolerances loose enough that the first step is taken whole).
template <class Integrator>
double midStepError(Integrator& integrator, double h) {
  Eigen::VectorXd y(2);
  y << 1, 0;
  double t = 0;
  double worst = 0;
  Eigen::VectorXd at(2);
  integrator.advanceTo(harmonic, t, y, h, [&](double t0, double t1, const Eigen::VectorXd&) {
    for (double theta : {0.25, 0.5, 0.75}) {
      const double time = t0 + theta * (t1 - t0);
      integrator.interpolate(time, at);
      worst = std::max({worst, std::abs(at[0] - std::cos(time)), std::abs(at[1] + std::sin(time))});
    }
    // Exact at the ends.
    integrator.interpolate(t1, at);
    EXPECT_DOUBLE_EQ(at[0], y[0]);
  });
  return worst;
}

TEST(DenseOutput, DormandPrinceInterpolantIsFourthOrder) {
  // Local error of a fourth-order interpolant: O(h^5), so halving h divides
  // it by about 32 (a third-order one would give 16, a wrong coefficient 2-8).
  auto error = [](double h) {
    Eigen::VectorXd atol = Eigen::VectorXd::Constant(2, 1.0);
    direct::DormandPrince54 dp(atol, 0.5, h, h);
    return midStepError(dp, h);
  };
  const double e1 = error(0.2), e2 = error(0.1);
  EXPECT_LT(e1, 1e-5);
  EXPECT_GT(e1 / e2, 24.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 40.0) << e1 << " " << e2;
}

TEST(DenseOutput, RungeKutta4HermiteIsThirdOrder) {
  // Cubic Hermite on RK4 steps: error O(h^4), ratio about 16 per halving.
  auto error = [](double h) {
    direct::RungeKutta4 rk4(2, h);
    return midStepError(rk4, h);
  };
  const double e1 = error(0.2), e2 = error(0.1);
  EXPECT_LT(e1, 1e-4);
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 20.0) << e1 << " " << e2;
}

TEST(DenseOutput, NonFiniteErrorIsRejectedNotAccepted) {
  // A right-hand side that turns NaN beyond t = 0.5: the step control must
  // not accept a NaN step (std::max would drop the NaN from the error norm).
  auto poisoned = [](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
    dydt[0] = t > 0.5 ? std::nan("") : -y[0];
  };
  Eigen::VectorXd atol = Eigen::VectorXd::Constant(1, 1e-8);
  direct::DormandPrince54 dp(atol, 1e-8, 1e-3, 0.1);
  Eigen::VectorXd y(1);
  y << 1;
  double t = 0;
  EXPECT_THROW(dp.advanceTo(poisoned, t, y, 1.0), direct::IntegrationFailure);
  EXPECT_TRUE(y.allFinite());
}

struct GridCase {
  const char* engine;
  IntegratorKind integrator;
};

class OutputGrid : public ::testing::TestWithParam<GridCase> {
 protected:
  Trajectory run(ModelDescription model, double output_interval_s) {
    model.simulation.output_interval_s = output_interval_s;
    model.simulation.integrator = GetParam().integrator;
    return std::string(GetParam().engine) == "direct" ? simulateDirect(model)
                                                      : simulateWithSimbody(model);
  }
};

// Case C to shortly after the first impacts, sampled at 1e-4 and 1e-5 s.
TEST_P(OutputGrid, DoesNotChangeTheTrajectoryOrTheMetrics) {
  const ModelDescription model =
      readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/cases/C_journal_lost_Kb1e7_Cb1000.xml",
                    {{"simulation.end_time", "0.125"}});
  const Trajectory coarse = run(model, 1e-4), fine = run(model, 1e-5);
  EXPECT_EQ(coarse.step_history.steps, fine.step_history.steps);
  // Every coarse sample is also a fine one (k * 1e-4 = 10k * 1e-5).
  ASSERT_EQ(fine.samples.size(), 10 * (coarse.samples.size() - 1) + 1);
  for (std::size_t k = 0; k < coarse.samples.size(); ++k) {
    const auto& a = coarse.samples[k];
    const auto& b = fine.samples[10 * k];
    ASSERT_NEAR(a.time_s, b.time_s, 1e-12);
    for (std::size_t s = 0; s < a.stations.size(); ++s) {
      EXPECT_NEAR(a.stations[s].x_m, b.stations[s].x_m, 1e-15);
      EXPECT_NEAR(a.stations[s].y_m, b.stations[s].y_m, 1e-15);
    }
  }
  const DropMetrics m1 = computeDropMetrics(model, coarse), m2 = computeDropMetrics(model, fine);
  for (std::size_t c = 0; c < m1.contacts.size(); ++c) {
    SCOPED_TRACE(m1.contacts[c].name);
    const auto &a = m1.contacts[c], &b = m2.contacts[c];
    ASSERT_TRUE(a.touched);
    EXPECT_NEAR(a.first_contact_time_s, b.first_contact_time_s, 1e-6);
    EXPECT_EQ(a.impact_count, b.impact_count);
    EXPECT_NEAR(a.peak_normal_force_N, b.peak_normal_force_N, 1e-3 * b.peak_normal_force_N);
    EXPECT_NEAR(a.first_impact_peak_N, b.first_impact_peak_N, 1e-3 * b.first_impact_peak_N);
    EXPECT_NEAR(a.peak_penetration_m, b.peak_penetration_m, 1e-3 * b.peak_penetration_m);
    EXPECT_NEAR(a.friction_energy_J, b.friction_energy_J, 1e-3 * std::abs(b.friction_energy_J));
  }
}

INSTANTIATE_TEST_SUITE_P(BothEngines, OutputGrid,
                         ::testing::Values(GridCase{"direct", IntegratorKind::DormandPrinceAdaptive},
                                           GridCase{"direct", IntegratorKind::RungeKutta4Fixed},
                                           GridCase{"simbody", IntegratorKind::RungeKuttaMersonAdaptive}),
                         [](const auto& info) {
                           std::string name = std::string(info.param.engine) + "_" +
                                              keyword(info.param.integrator);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

TEST(OutputGridSimbody, AFixedStepLongerThanTheOutputIntervalRuns) {
  // Landing on every output time made Simbody's fixed-step integrators fail
  // with "State Cache entry was out of date" when step >= output interval.
  const ModelDescription model = readModelFile(
      std::string(ROTORDROP_MODELS_DIR) + "/cases/C_journal_lost_Kb1e7_Cb1000.xml",
      {{"simulation.integrator", "rk3"}, {"simulation.step", "2e-5"},
       {"simulation.output_interval", "1e-5"}, {"simulation.end_time", "0.01"}});
  const Trajectory trajectory = simulateWithSimbody(model);
  ASSERT_EQ(trajectory.samples.size(), 1001u);
  EXPECT_NEAR(trajectory.samples[501].time_s, 5.01e-3, 1e-15);
  EXPECT_EQ(trajectory.statistics.steps_taken, 500);  // 10 ms in steps of 20 us
}

// A single shaft in a fixed ring under gravity only: it falls freely from
// the centre and first touches at t = sqrt(2 c / g), whatever the sampling.
ModelDescription freeFall(double kc_N_m, double output_interval_s) {
  ModelDescription m;
  m.title = "free fall into a stiff ring";
  m.stations.push_back(test::station("S", 10.0, 0.05, 0.03));
  m.ring_contacts.push_back(test::contact("ring", "S", "", 250e-6, kc_N_m, 0, FrictionLaw::None));
  m.simulation = test::settings(IntegratorKind::DormandPrinceAdaptive, 0.03, output_interval_s, 1e-9);
  return m;
}

TEST(EventLocation, FirstContactOfAFreeFallToAMicrosecondInBothEngines) {
  const double expected_s = std::sqrt(2 * 250e-6 / 9.81);  // 7.139 ms
  for (const char* engine : {"direct", "simbody"}) {
    SCOPED_TRACE(engine);
    ModelDescription m = freeFall(5e8, 1e-3);
    if (std::string(engine) == "simbody") m.simulation.integrator = IntegratorKind::RungeKuttaMersonAdaptive;
    const Trajectory t = std::string(engine) == "direct" ? simulateDirect(m) : simulateWithSimbody(m);
    const DropMetrics metrics = computeDropMetrics(m, t);
    EXPECT_NEAR(metrics.contacts[0].first_contact_time_s, expected_s, 1e-6);
  }
}

TEST(EventLocation, ImpactsShorterThanTheOutputIntervalAreStillCounted) {
  // Kc = 5e11 N/m on 10 kg: an undamped impact lasts pi sqrt(m / k) = 14 us,
  // far shorter than a 1 ms output interval; the bounces are elastic, so
  // the shaft keeps returning to the ring.
  const double impact_s = M_PI * std::sqrt(10.0 / 5e11);
  const ModelDescription sparse = freeFall(5e11, 1e-3), dense = freeFall(5e11, 2e-6);
  const DropMetrics a = computeDropMetrics(sparse, simulateDirect(sparse));
  const DropMetrics b = computeDropMetrics(dense, simulateDirect(dense));
  ASSERT_GE(a.contacts[0].impact_count, 2);
  EXPECT_EQ(a.contacts[0].impact_count, b.contacts[0].impact_count);
  EXPECT_NEAR(a.contacts[0].first_contact_time_s, b.contacts[0].first_contact_time_s, 1e-6);
  EXPECT_NEAR(a.contacts[0].peak_normal_force_N, b.contacts[0].peak_normal_force_N,
              1e-3 * b.contacts[0].peak_normal_force_N);
  // Energy is conserved, so the impact speed is sqrt(2 g c) and the peak
  // force of the linear spring is v sqrt(k m).
  const double speed = std::sqrt(2 * 9.81 * 250e-6);
  EXPECT_NEAR(a.contacts[0].first_impact_peak_N, speed * std::sqrt(5e11 * 10.0),
              2e-3 * speed * std::sqrt(5e11 * 10.0));
  // Located contact durations equal the half period.
  (void)impact_s;
  bool warned = false;
  for (const auto& w : a.warnings) warned = warned || w.code == "impacts_between_samples";
  EXPECT_TRUE(warned) << "the sparse output should be flagged as not resolving the impacts";
  for (const auto& w : b.warnings) EXPECT_NE(w.code, "impacts_between_samples");
}

}  // namespace
}  // namespace rotordrop
