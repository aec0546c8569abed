// The two formulations against each other: the Simbody plugin and the direct
// formulation share only the ModelDescription, so agreement here checks both.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <utility>

#include <gtest/gtest.h>

#include "common/CrossEngineChecks.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"

namespace rotordrop {
namespace {

std::vector<std::string> paperCases() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ROTORDROP_MODELS_DIR) + "/cases"))
    if (entry.path().extension() == ".xml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Smallest clearance of the contacts at each station (NaN without contact).
std::vector<double> stationClearances(const ModelDescription& m) {
  std::vector<double> c(m.stations.size(), std::nan(""));
  for (const auto& contact : m.ring_contacts) {
    double& value = c[m.stationIndex(contact.station)];
    if (std::isnan(value) || contact.radial_clearance_m < value) value = contact.radial_clearance_m;
  }
  return c;
}

// For all five paper cases: before the first impact the stations agree to
// 1e-6 of the clearance, the first contact times to 1 us and the first
// impacts' peak forces to 0.5 %. Both engines run at accuracy 1e-8 and are
// sampled every 10 us (a 0.1 ms grid cannot place a contact to 1 us); the
// run ends at 0.12 s, 13 ms after the first impacts, which is all these
// quantities need.
TEST(CrossEngine, PaperCasesAgreeUpToAndAtTheFirstImpact) {
  const std::vector<std::string> cases = paperCases();
  ASSERT_EQ(cases.size(), 5u) << "expected the five paper cases A-E in models/cases";
  int cases_with_impact = 0;
  for (const auto& file : cases) {
    SCOPED_TRACE(file);
    ModelDescription m = readModelFile(file, {{"simulation.accuracy", "1e-8"},
                                              {"simulation.output_interval", "1e-5"},
                                              {"simulation.end_time", "0.12"}});
    const Trajectory simbody = simulateWithSimbody(m);
    m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
    const Trajectory direct_run = simulateDirect(m);
    ASSERT_EQ(simbody.samples.size(), direct_run.samples.size());

    double first_impact = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m.ring_contacts.size(); ++j) {
      SCOPED_TRACE(m.ring_contacts[j].name);
      const double ts = firstContactTime(simbody, j), td = firstContactTime(direct_run, j);
      EXPECT_EQ(std::isnan(ts), std::isnan(td));
      if (std::isnan(ts) || std::isnan(td)) continue;
      EXPECT_NEAR(ts, td, 1e-6);
      first_impact = std::min({first_impact, ts, td});
      const auto ps = firstImpactPeak(simbody, j, 1.0), pd = firstImpactPeak(direct_run, j, 1.0);
      EXPECT_GT(pd.peak_force_N, 100.0);  // a real impact, not a graze
      EXPECT_NEAR(ps.peak_force_N, pd.peak_force_N, 0.005 * pd.peak_force_N);
    }
    if (std::isfinite(first_impact)) ++cases_with_impact;
    const std::vector<double> clearance = stationClearances(m);
    const std::vector<double> separation = largestStationSeparation(simbody, direct_run, first_impact);
    for (std::size_t i = 0; i < separation.size(); ++i) {
      if (std::isnan(clearance[i])) continue;
      EXPECT_LT(separation[i], 1e-6 * clearance[i]) << m.stations[i].name;
    }
    // The elements' own outputs. A bearing's force k x + c v (a support's on
    // its race) is linear in its body's motion, which the two engines must
    // agree on to 1e-6 of the clearance (above): so the force must agree to
    // k times that, with as much again allowed for the damping part (1 mN
    // floor for forces that stay near zero).
    ASSERT_EQ(simbody.channels, direct_run.channels);
    double smallest_clearance = std::numeric_limits<double>::infinity();
    for (const auto& contact : m.ring_contacts) smallest_clearance = std::min(smallest_clearance, contact.radial_clearance_m);
    auto elementStiffness = [&](const std::string& owner) {
      for (const auto& b : m.magnetic_bearings)
        if (b.name == owner) return b.stiffness_N_m;
      for (const auto& b : m.fluid_film_bearings)
        if (b.name == owner)
          return std::max({std::abs(b.kxx_N_m), std::abs(b.kxy_N_m), std::abs(b.kyx_N_m), std::abs(b.kyy_N_m)});
      for (const auto& s : m.race_supports)
        if (s.name == owner) return s.stiffness_N_m;
      return 0.0;
    };
    const auto channel_differences = largestChannelDifferences(simbody, direct_run, first_impact);
    ASSERT_EQ(channel_differences.size(), simbody.channels.size());
    for (const auto& d : channel_differences) {
      const double stiffness = elementStiffness(d.column.substr(0, d.column.find('.')));
      EXPECT_LE(d.largest_difference, 2 * stiffness * 1e-6 * smallest_clearance + 1e-3)
          << d.column << " [" << d.unit << "]: largest " << d.largest_magnitude << ", k " << stiffness;
    }
  }
  EXPECT_EQ(cases_with_impact, 4) << "cases B-E drop onto the races, case A does not";
}

// `rotordrop run --engine simbody|direct` writes the same columns: both
// trajectories name the same bodies and contacts, in model order, and their
// CSV headers are identical.
TEST(CrossEngine, TrajectoriesHaveTheSameColumns) {
  const ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/cases/B_journal_lost_Kb1e7_Cb200.xml",
                                           {{"simulation.end_time", "0.002"}});
  const Trajectory a = simulateWithSimbody(m), b = simulateDirect(m);
  EXPECT_EQ(a.station_names, b.station_names);
  EXPECT_EQ(a.race_names, b.race_names);
  EXPECT_EQ(a.contact_names, b.contact_names);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.samples.front().contacts.size(), b.samples.front().contacts.size());
  std::ostringstream csv_a, csv_b;
  writeTrajectoryCsv(a, csv_a);
  writeTrajectoryCsv(b, csv_b);
  const std::string header_a = csv_a.str().substr(0, csv_a.str().find('\n'));
  const std::string header_b = csv_b.str().substr(0, csv_b.str().find('\n'));
  EXPECT_EQ(header_a, header_b);
  EXPECT_NE(header_a.find("contact1.slip_velocity"), std::string::npos) << header_a;
}

// The beams' bending moments (simulation beam_moments="on") on the
// compressor rotor's drop (models/compressor/drop_both_ambs.xml, both AMBs
// lost at 50 ms), up to its first impact. A moment is linear in its
// element's node coordinates, on which the two engines agree to 1e-6 of the
// clearance (the stations; the check of every flexible drop), so, as a
// bearing's force above, it must agree to 2 k times that (1 mN m floor),
// with k the end moment per unit lateral displacement of one end,
// 6 E I / ((1 + Phi) L^2) from the element's section (docs/theory.md), and
// twice that again for the other end and the slopes. (They agree to
// 3e-5 N m of 240 N m.)
TEST(CrossEngine, FlexibleDropBeamMomentsAgreeUpToTheFirstImpact) {
  ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/compressor/drop_both_ambs.xml",
                                     {{"simulation.beam_moments", "on"},
                                      {"simulation.accuracy", "1e-8"},
                                      {"simulation.output_interval", "1e-5"},
                                      {"simulation.end_time", "0.062"}});
  const Trajectory simbody = simulateWithSimbody(m);
  m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
  const Trajectory direct_run = simulateDirect(m);
  ASSERT_EQ(simbody.channels, direct_run.channels);
  const double clearance = m.ring_contacts.at(0).radial_clearance_m;
  const double first_impact = expectEnginesAgreeUpToTheFirstImpact(m, simbody, direct_run, clearance);
  ASSERT_TRUE(std::isfinite(first_impact));

  const RotorMesh& mesh = m.rotor_meshes.at(0);
  int moments = 0;
  double largest = 0;
  for (const auto& d : largestChannelDifferences(simbody, direct_run, first_impact)) {
    if (d.column.find(".bending_moment_") == std::string::npos) continue;
    // "rotor_e07.bending_moment_a": element 7.
    const std::string owner = d.column.substr(0, d.column.find('.'));
    const BeamElementMesh& element = mesh.elements.at(std::stoul(owner.substr(owner.rfind("_e") + 2)));
    const auto& p = element.properties;
    const double L = element.length_m, EI = p.youngs_modulus_Pa * p.second_moment_m4;
    const double phi = 12 * EI / (p.shear_coefficient * p.shear_modulus_Pa * p.area_m2 * L * L);
    const double stiffness = 6 * EI / ((1 + phi) * L * L);
    EXPECT_LE(d.largest_difference, 2 * 2 * stiffness * 1e-6 * clearance + 1e-3)
        << d.column << ": largest " << d.largest_magnitude << ", k " << stiffness;
    largest = std::max(largest, d.largest_magnitude);
    ++moments;
  }
  EXPECT_EQ(moments, 2 * static_cast<int>(mesh.elements.size()));
  // The shaft does bend: its weight on the AMBs, then the fall.
  EXPECT_GT(largest, 100.0);
}

// The other contact options, which the paper cases do not use: Hertz and
// Hunt-Crossley normal laws, Stribeck and no friction. Case B with every
// contact switched, up to 15 ms after the drop: the first impacts agree as for
// the paper's law, and so does the race spin the friction law produces.
TEST(CrossEngine, OtherContactLawsAgreeAtTheFirstImpact) {
  struct Option {
    NormalForceLaw law;
    FrictionLaw friction;
    const char* name;
  };
  const Option options[] = {{NormalForceLaw::HertzViscous, FrictionLaw::Stribeck, "hertz + stribeck"},
                            {NormalForceLaw::HertzHuntCrossley, FrictionLaw::ElasticStickSlip, "hunt-crossley + stick-slip"},
                            {NormalForceLaw::LinearSpringDamper, FrictionLaw::None, "linear + none"}};
  for (const Option& option : options) {
    SCOPED_TRACE(option.name);
    ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/cases/B_journal_lost_Kb1e7_Cb200.xml",
                                       {{"simulation.accuracy", "1e-8"},
                                        {"simulation.output_interval", "1e-5"},
                                        {"simulation.end_time", "0.115"}});
    for (auto& c : m.ring_contacts) {
      c.normal_law = option.law;
      c.friction_law = option.friction;
      if (option.law != NormalForceLaw::LinearSpringDamper) {
        c.hertz_exponent = 1.5;
        c.contact_stiffness = 5e8 / std::sqrt(5e-6);  // the linear law's force at 5 um
      }
      // Each law with its own damping only (the other is refused).
      if (option.law == NormalForceLaw::HertzHuntCrossley) {
        c.contact_damping_N_s_m = 0;
        c.hunt_crossley_damping_s_m = 0.2;
      }
    }
    const Trajectory simbody = simulateWithSimbody(m);
    m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
    const Trajectory direct_run = simulateDirect(m);
    ASSERT_EQ(simbody.samples.size(), direct_run.samples.size());
    for (std::size_t j = 0; j < m.ring_contacts.size(); ++j) {
      SCOPED_TRACE(m.ring_contacts[j].name);
      const double ts = firstContactTime(simbody, j), td = firstContactTime(direct_run, j);
      ASSERT_FALSE(std::isnan(ts) || std::isnan(td));
      EXPECT_NEAR(ts, td, 1e-6);
      const double ps = firstImpactPeak(simbody, j, 1.0).peak_force_N;
      const double pd = firstImpactPeak(direct_run, j, 1.0).peak_force_N;
      EXPECT_GT(pd, 100.0);
      EXPECT_NEAR(ps, pd, 0.005 * pd);
    }
    for (std::size_t k = 0; k < m.races.size(); ++k) {
      const double ws = simbody.samples.back().races[k].spin_rad_s, wd = direct_run.samples.back().races[k].spin_rad_s;
      if (option.friction == FrictionLaw::None) {
        EXPECT_NEAR(wd, 0.0, 1e-6);  // nothing spins a race without friction (drag only brakes)
        EXPECT_NEAR(ws, 0.0, 1e-6);
      } else {
        EXPECT_GT(wd, 1.0);  // the friction did spin the race up
        EXPECT_NEAR(ws, wd, 0.005 * wd);
      }
    }
  }
}

// The paper rig with every damping, friction and unbalance removed and the
// AMBs failed from the start bounces repeatedly; both engines conserve
// energy over 50 ms to 1e-6 of g c sum(m), and they agree with each other.
TEST(CrossEngine, ConservativeBouncingConservesEnergyInBothAndTheyAgree) {
  ModelDescription m = readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/paper_rig.xml");
  for (auto& s : m.stations) s.unbalance_eccentricity_m = 0;
  m.fluid_film_bearings.clear();
  for (auto& shaft : m.shaft_couplings) shaft.bending_damping_N_s_m = shaft.torsional_damping_N_m_s_rad = 0;
  for (auto& s : m.race_supports) s.damping_N_s_m = s.torsional_damping_N_m_s_rad = s.drag_coefficient = 0;
  for (auto& c : m.ring_contacts) {
    c.contact_damping_N_s_m = 0;
    c.friction_law = FrictionLaw::None;
  }
  m.failures.front().time_s = 0;
  m.simulation.end_time_s = 0.05;
  m.simulation.output_interval_s = 1e-4;
  m.simulation.accuracy = 1e-9;
  double total_mass = 0, clearance = 1;
  for (const auto& s : m.stations) total_mass += s.mass_kg;
  for (const auto& r : m.races) total_mass += r.mass_kg;
  for (const auto& c : m.ring_contacts) clearance = std::min(clearance, c.radial_clearance_m);
  const double energy_scale = 9.81 * clearance * total_mass;

  // Simbody: the plugin's own energy (Simbody's kinetic + every force's potential).
  SimbodyRotorModel rotor(m);
  SimTK::RungeKuttaMersonIntegrator integrator(rotor.system());
  integrator.setAccuracy(m.simulation.accuracy);
  SimTK::TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());
  stepper.stepTo(0.0);
  const double simbody_e0 = rotor.system().calcEnergy(stepper.getState());
  double simbody_drift = 0;
  std::vector<TrajectorySample> simbody_samples{rotor.sample(stepper.getState())};
  for (int k = 1; k <= 500; ++k) {
    stepper.stepTo(k * 1e-4);
    simbody_drift = std::max(simbody_drift, std::abs(rotor.system().calcEnergy(stepper.getState()) - simbody_e0));
    simbody_samples.push_back(rotor.sample(stepper.getState()));
  }

  // Direct formulation, both integrators.
  for (IntegratorKind kind : {IntegratorKind::DormandPrinceAdaptive, IntegratorKind::RungeKutta4Fixed}) {
    SCOPED_TRACE(static_cast<int>(kind));
    m.simulation.integrator = kind;
    m.simulation.fixed_step_s = 1e-7;  // RK4: small enough for the contact kinks (see DirectFormulationTest)
    double direct_e0 = 0, direct_drift = 0;
    bool first = true;
    int impacts = 0;
    bool touching = false;
    const Trajectory tr = direct::simulateDirectObserved(
        m, [&](double, const Eigen::VectorXd& y, const direct::DirectFormulation& f) {
          const double e = f.energy(y).total();
          if (first) direct_e0 = e, first = false;
          direct_drift = std::max(direct_drift, std::abs(e - direct_e0));
          const bool now = f.evaluateContact(0, y).normal_force_N > 0;
          impacts += now && !touching;
          touching = now;
        });
    EXPECT_GE(impacts, 3) << "the run must cover repeated bouncing";
    EXPECT_LT(direct_drift, 1e-6 * energy_scale);
    // Same energy definition: spin kinetic energy plus zero potential at t = 0.
    EXPECT_NEAR(direct_e0, simbody_e0, 1e-12 * std::abs(simbody_e0));
    // The same bounces: positions agree to 1e-3 of the clearance over 50 ms
    // (a different bounce sequence would separate them by the clearance).
    ASSERT_EQ(tr.samples.size(), simbody_samples.size());
    double largest = 0;
    for (std::size_t k = 0; k < tr.samples.size(); ++k)
      for (std::size_t i = 0; i < m.stations.size(); ++i)
        largest = std::max(largest, std::hypot(tr.samples[k].stations[i].x_m - simbody_samples[k].stations[i].x_m,
                                               tr.samples[k].stations[i].y_m - simbody_samples[k].stations[i].y_m));
    EXPECT_LT(largest, 1e-3 * clearance);  // measured: 5.6e-5 c, dominated by Simbody at 1e-9
    std::printf("direct kind %d: %d impacts, drift %.3g J (scale %.3g J), largest separation from simbody %.3g c\n",
                static_cast<int>(kind), impacts, direct_drift, energy_scale, largest / clearance);
  }
  std::printf("simbody drift %.3g J\n", simbody_drift);
  EXPECT_LT(simbody_drift, 1e-6 * energy_scale);
}

}  // namespace
}  // namespace rotordrop
