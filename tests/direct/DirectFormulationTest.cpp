// Unit tests of the direct formulation on hand-built models with answers
// known independently of the code (closed-form solutions, conservation laws).

#include <cmath>

#include <gtest/gtest.h>

#include "common/TestModels.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/DirectFormulation.h"

namespace rotordrop {
namespace {

using test::contact;
using test::magnet;
using test::race;
using test::settings;
using test::station;
using test::support;

constexpr double kPi = 3.14159265358979323846;
const IntegratorKind kBoth[] = {IntegratorKind::RungeKutta4Fixed, IntegratorKind::DormandPrinceAdaptive};

class DirectBothIntegrators : public ::testing::TestWithParam<IntegratorKind> {};
INSTANTIATE_TEST_SUITE_P(Integrators, DirectBothIntegrators, ::testing::ValuesIn(kBoth));

// A body with no elements falls freely: x = g t^2 / 2. RK4 and DP5 are exact
// for a quadratic, so only rounding remains.
TEST_P(DirectBothIntegrators, FreeFallIsExact) {
  ModelDescription m;
  m.stations = {station("S", 2.0, 0.1, 0.03, 100.0)};
  m.simulation = settings(GetParam(), 0.05, 1e-3);
  const Trajectory tr = simulateDirect(m);
  ASSERT_EQ(tr.samples.size(), 51u);
  for (const auto& s : tr.samples) {
    EXPECT_NEAR(s.stations[0].x_m, 0.5 * 9.81 * s.time_s * s.time_s, 1e-14);
    EXPECT_EQ(s.stations[0].y_m, 0.0);
    EXPECT_EQ(s.stations[0].spin_rad_s, 100.0);
  }
  EXPECT_NEAR(tr.samples.back().time_s, 0.05, 1e-15);
  EXPECT_EQ(tr.statistics.engine, "direct");
  EXPECT_GT(tr.statistics.rhs_evaluations, 0);
  EXPECT_GT(tr.statistics.steps_taken, 0);
  if (GetParam() == IntegratorKind::RungeKutta4Fixed) {
    EXPECT_EQ(tr.statistics.steps_taken, 5000);  // 0.05 s / 1e-5 s
    // Four stages a step; the last step's end derivative is the next first
    // stage, so only the very first stage is extra.
    EXPECT_EQ(tr.statistics.rhs_evaluations, 4 * 5000 + 1);
  }
}

// An end time off the output grid is sampled too, after the last grid point.
TEST_P(DirectBothIntegrators, EndTimeOffTheOutputGridIsSampled) {
  ModelDescription m;
  m.stations = {station("S", 2.0, 0.1)};
  m.simulation = settings(GetParam(), 0.0505, 1e-3);
  const Trajectory tr = simulateDirect(m);
  ASSERT_EQ(tr.samples.size(), 52u);
  EXPECT_NEAR(tr.samples[50].time_s, 0.05, 1e-15);
  EXPECT_EQ(tr.samples[51].time_s, 0.0505);
  EXPECT_NEAR(tr.samples[51].stations[0].x_m, 0.5 * 9.81 * 0.0505 * 0.0505, 1e-14);
}

// Undamped mass on a spring dropped from x = 0 under gravity:
// x = x_s (1 - cos(w t)), x_s = m g / K, w = sqrt(K / m).
TEST_P(DirectBothIntegrators, SpringMassPeriodAndSag) {
  const double mass = 10, k = 1e6, w = std::sqrt(k / mass), period = 2 * kPi / w;
  const double sag = mass * 9.81 / k;
  ModelDescription m;
  m.stations = {station("S", mass, 0.1)};
  m.magnetic_bearings = {magnet("amb", "S", k, 0)};
  m.simulation = settings(GetParam(), period, period / 100, 1e-10);
  const Trajectory tr = simulateDirect(m);
  ASSERT_EQ(tr.samples.size(), 101u);
  for (const auto& s : tr.samples)
    EXPECT_NEAR(s.stations[0].x_m, sag * (1 - std::cos(w * s.time_s)), 1e-7 * sag) << s.time_s;
  EXPECT_NEAR(tr.samples[50].stations[0].x_m, 2 * sag, 1e-7 * sag);  // half period: lowest point
  EXPECT_NEAR(tr.samples[100].stations[0].x_m, 0.0, 1e-7 * sag);     // one period: back at the top

  // With damping the station settles at the static sag.
  m.magnetic_bearings[0].damping_N_s_m = 2 * 0.5 * std::sqrt(k * mass);  // damping ratio 0.5
  m.simulation = settings(GetParam(), 0.25, 0.01, 1e-10);  // transient e^-40
  EXPECT_NEAR(simulateDirect(m).samples.back().stations[0].x_m, sag, 1e-9 * sag);
}

// A failure between steps is applied exactly at its time: spring motion until
// t_f, free fall afterwards from the analytic state at t_f. A shift at t_p
// (perturbation) adds its displacement and nothing else.
TEST_P(DirectBothIntegrators, FailureAndPerturbationLandExactly) {
  const double mass = 10, k = 1e6, w = std::sqrt(k / mass), sag = mass * 9.81 / k;
  const double t_fail = 0.0123457, t_shift = 0.0171, end = 0.02, dx = 3e-9, dy = -2e-9;
  ModelDescription m;
  m.stations = {station("S", mass, 0.1)};
  m.magnetic_bearings = {magnet("amb", "S", k, 0)};
  FailureEvent f;
  f.time_s = t_fail;
  f.elements = {"amb"};
  m.failures = {f};
  StatePerturbation p;
  p.time_s = t_shift;
  p.body = "S";
  p.dx_m = dx;
  p.dy_m = dy;
  m.perturbations = {p};
  m.simulation = settings(GetParam(), end, 1e-3, 1e-10);
  const Trajectory tr = simulateDirect(m);
  const double x_f = sag * (1 - std::cos(w * t_fail)), v_f = sag * w * std::sin(w * t_fail);
  const double tau = end - t_fail;
  EXPECT_NEAR(tr.samples.back().stations[0].x_m, x_f + v_f * tau + 0.5 * 9.81 * tau * tau + dx, 1e-12);
  EXPECT_NEAR(tr.samples.back().stations[0].y_m, dy, 1e-18);
}

// 50000 * 2e-6 is not 0.1 in floating point: an output grid that meets a
// failure time only up to rounding must neither leave a 1e-17 s step (which
// made the adaptive integrator report a step-size underflow) nor sample the
// state after the failure at the failure time.
TEST_P(DirectBothIntegrators, OutputGridMeetingAFailureTimeUpToRounding) {
  const double mass = 10, k = 1e6;
  ModelDescription m;
  m.stations = {station("S", mass, 0.1)};
  m.magnetic_bearings = {magnet("amb", "S", k, 2 * std::sqrt(k * mass))};  // critically damped: at rest by 0.1 s
  FailureEvent f;
  f.time_s = 0.1;
  f.elements = {"amb"};
  m.failures = {f};
  m.simulation = settings(GetParam(), 0.10002, 2e-6, 1e-8);
  Trajectory tr;
  ASSERT_NO_THROW(tr = simulateDirect(m));
  ASSERT_EQ(tr.samples.size(), 50011u);
  // Just after the failure the station falls freely: x'' = g. Before it, the
  // spring held it near its sag, so x'' was small. Check the second
  // difference on both sides of the sample at 0.1 s.
  const auto x = [&](std::size_t i) { return tr.samples[i].stations[0].x_m; };
  const double h = 2e-6;
  EXPECT_NEAR((x(50010) - 2 * x(50009) + x(50008)) / (h * h), 9.81, 1e-3);
  EXPECT_LT(std::abs((x(49999) - 2 * x(49998) + x(49997)) / (h * h)), 0.1);
}

// Jeffcott rotor: geometric-centre whirl amplitude of an unbalanced disc at
// constant spin w on an isotropic spring-damper, e w^2 / |w_n^2 - w^2 + i c w / m|.
// The huge polar inertia keeps the spin constant; no gravity.
TEST(DirectFormulation, UnbalanceResponseMatchesJeffcott) {
  const double mass = 10, k = 1e6, c = 2000, spin = 500, e = 1e-5;
  ModelDescription m;
  m.gravity_m_s2[0] = 0;
  m.stations = {station("S", mass, 1e6, 0.03, spin, e)};
  m.magnetic_bearings = {magnet("amb", "S", k, c)};
  m.simulation = settings(IntegratorKind::RungeKutta4Fixed, 0.2, 1e-4);
  const Trajectory tr = simulateDirect(m);
  const double wn2 = k / mass;
  const double expected = e * spin * spin / std::hypot(wn2 - spin * spin, c * spin / mass);
  double smallest = 1e9, largest = 0;
  for (const auto& s : tr.samples)
    if (s.time_s > 0.15) {
      const double r = std::hypot(s.stations[0].x_m, s.stations[0].y_m);
      smallest = std::min(smallest, r);
      largest = std::max(largest, r);
    }
  EXPECT_NEAR(largest, expected, 1e-4 * expected);
  EXPECT_NEAR(smallest, expected, 1e-4 * expected);  // circular orbit
}

// Largest |E(t) - E(0)| of a run, E evaluated on the engine's full state.
double largestEnergyDrift(const ModelDescription& m, int* contact_samples = nullptr) {
  double e0 = 0, drift = 0;
  bool first = true;
  if (contact_samples) *contact_samples = 0;
  direct::simulateDirectObserved(m, [&](double, const Eigen::VectorXd& y, const direct::DirectFormulation& f) {
    const double e = f.energy(y).total();
    if (first) e0 = e, first = false;
    drift = std::max(drift, std::abs(e - e0));
    if (contact_samples)
      for (int j = 0; j < f.contactCount(); ++j) *contact_samples += f.evaluateContact(j, y).normal_force_N > 0;
  });
  return drift;
}

// An unbalanced rotor on undamped springs (no contact) conserves T + V: the
// check of the corrected theta equation. The printed eq. (4), with its extra
// m e theta' (x' cos + y' sin) terms, makes this energy drift
// (docs/direct-formulation.md).
TEST(DirectFormulation, UnbalancedRotorConservesEnergy) {
  const double e = 1e-4, spin = 300, mass = 10;
  ModelDescription m;
  m.stations = {station("S", mass, 0.02, 0.03, spin, e)};
  m.magnetic_bearings = {magnet("amb", "S", 1e6, 0)};
  m.simulation = settings(IntegratorKind::DormandPrinceAdaptive, 0.05, 1e-4, 1e-11);
  double largest_spin_change = 0;
  const Trajectory tr = simulateDirect(m);
  for (const auto& s : tr.samples)
    largest_spin_change = std::max(largest_spin_change, std::abs(s.stations[0].spin_rad_s - spin));
  // The whirl exchanges energy with the spin (that exchange is what is
  // checked): the spin must change, and the total must not.
  EXPECT_GT(largest_spin_change, 1e-4);
  const double unbalance_energy_scale = mass * e * e * spin * spin;
  EXPECT_LT(largestEnergyDrift(m), 1e-6 * unbalance_energy_scale);
}

// With damping, friction and unbalance off, a spinning rotor bouncing in a
// race on an elastic support conserves energy to 1e-6 of g c sum(m), for the
// linear and the Hertz law and both integrators.
TEST(DirectFormulation, BouncingConservesEnergy) {
  const double clearance = 1e-4;
  ModelDescription m;
  m.stations = {station("S", 15, 0.08, 0.03, 2000)};
  m.races = {race("R", 2, 0.01)};
  m.race_supports = {support("sup", "R", 1e7, 0)};
  auto linear = contact("c", "S", "R", clearance, 5e8, 0, FrictionLaw::None);
  auto hertz = linear;
  hertz.normal_law = NormalForceLaw::HertzViscous;
  hertz.hertz_exponent = 1.5;
  hertz.contact_stiffness = 5e8 / std::sqrt(1e-6);  // same force as the linear law at 1 um
  const double scale = 9.81 * clearance * (15 + 2);
  for (const auto& law : {linear, hertz})
    for (IntegratorKind kind : kBoth) {
      m.ring_contacts = {law};
      // RK4's error at the force kink where a contact opens or closes is
      // O(h^2) per crossing, hence the small fixed step here; the adaptive
      // integrator shrinks its steps there by itself.
      m.simulation = settings(kind, 0.05, 1e-4, 1e-11, 1e-7);
      int contact_samples = 0;
      EXPECT_LT(largestEnergyDrift(m, &contact_samples), 1e-6 * scale)
          << "law " << static_cast<int>(law.normal_law) << " integrator " << static_cast<int>(kind);
      EXPECT_GT(contact_samples, 20);  // it did bounce
    }
}

// Race support drag: a race spinning in its critically damped support under
// gravity. The support force never changes sign, so the integral of |F_s| is
// m g T - m x'(T) = m g T once the race is at rest, and the drag
// mu |F_s| R sgn(w) lowers the spin by mu m g R T / J, with R defaulting to
// the ring radius (shaft radius + clearance of the contact the race forms).
// The viscous part alone decays the spin as exp(-C_bt t / J).
TEST(DirectFormulation, RaceSupportDragAndViscousTorque) {
  const double race_mass = 2, race_inertia = 0.01, spin = 100, k = 1e7;
  const double shaft_radius = 0.0635, clearance = 0.05;  // far from any contact
  ModelDescription m;
  m.stations = {station("S", 10, 0.1, shaft_radius)};
  m.magnetic_bearings = {magnet("hold", "S", 1e9, 1e5)};  // keeps the station centred
  m.races = {race("R", race_mass, race_inertia)};
  m.races[0].initial_spin_rad_s = spin;
  auto sup = support("sup", "R", k, 2 * std::sqrt(k * race_mass));  // critical damping
  sup.drag_coefficient = 0.01;
  sup.drag_radius_m = shaft_radius + clearance;  // the ring radius
  m.race_supports = {sup};
  m.ring_contacts = {contact("c", "S", "R", clearance, 5e8, 200, FrictionLaw::ElasticStickSlip)};
  m.simulation = settings(IntegratorKind::DormandPrinceAdaptive, 0.5, 0.01, 1e-10);
  const Trajectory drag = simulateDirect(m);
  const double expected_loss = 0.01 * race_mass * 9.81 * (shaft_radius + clearance) * 0.5 / race_inertia;
  EXPECT_NEAR(spin - drag.samples.back().races[0].spin_rad_s, expected_loss, 1e-6 * expected_loss);
  for (const auto& s : drag.samples) EXPECT_LT(s.contacts[0].penetration_m, -0.9 * clearance);

  m.race_supports[0].drag_coefficient = 0;
  m.race_supports[0].torsional_damping_N_m_s_rad = 1e-3;
  const Trajectory viscous = simulateDirect(m);
  for (const auto& s : viscous.samples)
    EXPECT_NEAR(s.races[0].spin_rad_s, spin * std::exp(-1e-3 * s.time_s / race_inertia), 1e-8 * spin);
}

// A fast shaft resting in a race slides on it: the race spins up at
// mu_d N a_r / J_race with N the shaft's weight (full slip, sigma = 1). The
// shaft is held laterally in y by a stiff film so the contact stays at the
// bottom; everything is damped so the bouncing is over after 30 ms.
TEST(DirectFormulation, RaceSpinsUpUnderFullSlip) {
  const double mass = 10, radius = 0.05, clearance = 1e-4, race_inertia = 0.01;
  ModelDescription m;
  m.stations = {station("S", mass, 1000, radius, 500)};
  m.races = {race("R", 1, race_inertia)};
  FluidFilmBearingDescription film;
  film.name = "hold_y";
  film.station = "S";
  film.kyy_N_m = 1e9;
  film.cyy_N_s_m = 1e5;
  m.fluid_film_bearings = {film};
  m.race_supports = {support("sup", "R", 1e9, 1e4)};
  m.ring_contacts = {contact("c", "S", "R", clearance, 1e8, 5e4, FrictionLaw::ElasticStickSlip)};
  for (IntegratorKind kind : kBoth) {
    m.simulation = settings(kind, 0.05, 1e-3, 1e-9);
    const Trajectory tr = simulateDirect(m);
    const auto& a = tr.samples[30];  // 30 ms
    const auto& b = tr.samples[50];  // 50 ms
    ASSERT_NEAR(a.time_s, 0.03, 1e-12);
    const double weight = mass * 9.81;
    EXPECT_NEAR(a.contacts[0].normal_force_N, weight, 1e-3 * weight);
    EXPECT_GT(a.contacts[0].slip_velocity_m_s, 20);  // sliding, shaft faster
    EXPECT_NEAR(a.contacts[0].friction_force_N, -0.2 * weight, 1e-3 * weight);
    const double expected_rate = 0.2 * weight * (radius + clearance) / race_inertia;
    EXPECT_NEAR((b.races[0].spin_rad_s - a.races[0].spin_rad_s) / 0.02, expected_rate, 1e-3 * expected_rate);
  }
}

}  // namespace
}  // namespace rotordrop
