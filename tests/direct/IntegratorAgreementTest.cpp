// The direct formulation's two integrators against each other on the paper
// cases: the paper's RK4 at h = 1e-5 s and Dormand-Prince 5(4) at a tight
// tolerance agree on the metrics that docs/sensitivity.md found robust
// against nanometre perturbations of the drop (the others are not expected
// to agree point to point between any two integrations).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop {
namespace {

constexpr double kContactThreshold_N = 1.0;

/// The metrics docs/sensitivity.md found robust in all of cases B, C and E
/// (spread under 1 nm perturbations of the drop within the comparison's
/// tolerance, in both engines): first impact peak force per contact, peak
/// force over [drop, drop + 0.1 s] per contact, and mean race spin over the
/// two windows [drop, drop + 0.1 s] and [drop + 0.1 s, drop + 0.2 s]. Mean
/// force, impact count and contact fraction are robust in B and C but not in
/// E, so they are left out. Computed here from the samples.
struct RobustMetrics {
  std::vector<std::pair<std::string, double>> values;
  void add(const std::string& name, double v) { values.push_back({name, v}); }
};

RobustMetrics robustMetrics(const ModelDescription& m, const Trajectory& t, double drop_s) {
  RobustMetrics r;
  for (std::size_t j = 0; j < m.ring_contacts.size(); ++j) {
    const std::string name = m.ring_contacts[j].name;
    r.add(name + " first impact peak force", firstImpactPeak(t, j, kContactThreshold_N).peak_force_N);
    // Peak normal force over the first window after the drop, [drop, drop + 0.1 s].
    double peak = 0;
    for (const auto& s : t.samples)
      if (s.time_s >= drop_s && s.time_s <= drop_s + 0.1 + 1e-12) peak = std::max(peak, s.contacts[j].normal_force_N);
    r.add(name + " window 1 peak force", peak);
  }
  for (std::size_t k = 0; k < m.races.size(); ++k)
    for (const double end : {drop_s + 0.1, drop_s + 0.2}) {
      double sum = 0;
      int count = 0;
      for (const auto& s : t.samples)
        if (s.time_s >= end - 0.1 && s.time_s <= end + 1e-12) sum += s.races[k].spin_rad_s, ++count;
      r.add(m.races[k].name + " mean spin to " + std::to_string(end) + " s", sum / count);
    }
  return r;
}

class RungeKutta4AgreesWithAdaptive : public ::testing::TestWithParam<const char*> {};

TEST_P(RungeKutta4AgreesWithAdaptive, OnTheRobustMetrics) {
  const std::string file = std::string(ROTORDROP_MODELS_DIR) + "/cases/" + GetParam();
  ModelDescription m = readModelFile(file, {{"simulation.output_interval", "1e-5"}});
  const double drop_s = m.failures.front().time_s;
  m.simulation.integrator = IntegratorKind::RungeKutta4Fixed;
  m.simulation.fixed_step_s = 1e-5;
  const Trajectory rk4 = simulateDirect(m);
  m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
  m.simulation.accuracy = 1e-10;
  const Trajectory adaptive = simulateDirect(m);

  for (std::size_t j = 0; j < m.ring_contacts.size(); ++j) {
    const double a = firstContactTime(rk4, j), b = firstContactTime(adaptive, j);
    ASSERT_FALSE(std::isnan(a) || std::isnan(b)) << m.ring_contacts[j].name << " must be hit in this case";
    EXPECT_NEAR(a, b, 1e-6) << m.ring_contacts[j].name << " first contact time";
  }
  const RobustMetrics x = robustMetrics(m, rk4, drop_s), y = robustMetrics(m, adaptive, drop_s);
  ASSERT_EQ(x.values.size(), y.values.size());
  double worst_ratio = 0;
  std::string worst;
  for (std::size_t i = 0; i < x.values.size(); ++i) {
    const double a = x.values[i].second, b = y.values[i].second;
    // 0.5 %, with the absolute floors the robustness classification used
    // (rotordrop compare: 1 N, 0.5 rad/s) for quantities near zero.
    double floor = 1.0;
    if (x.values[i].first.find("spin") != std::string::npos) floor = 0.5;
    const double tolerance = std::max(0.005 * std::abs(b), floor);
    EXPECT_NEAR(a, b, tolerance) << x.values[i].first;
    const double ratio = tolerance > 0 ? std::abs(a - b) / tolerance : (a == b ? 0.0 : 1e9);
    if (ratio > worst_ratio) worst_ratio = ratio, worst = x.values[i].first;
  }
  std::printf("largest |rk4 - adaptive| / tolerance: %.3g (%s)\n", worst_ratio, worst.c_str());
}

INSTANTIATE_TEST_SUITE_P(PaperCases, RungeKutta4AgreesWithAdaptive,
                         ::testing::Values("B_journal_lost_Kb1e7_Cb200.xml", "C_journal_lost_Kb1e7_Cb1000.xml",
                                           "E_journal_lost_Kb5e7_Cb1000.xml"));

}  // namespace
}  // namespace rotordrop
