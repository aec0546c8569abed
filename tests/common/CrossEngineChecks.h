#pragma once
// The check every cross-engine drop test makes up to the first impact: the
// two engines, which share only the model description, see each contact at
// the same time with the same first peak, and the stations agree until then.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rotordrop/analysis/TrajectoryComparison.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/trajectory/Trajectory.h"

namespace rotordrop {

/// Expects every ring contact of the model to be touched in both runs, at
/// times within 1 us and with first-impact peaks within 0.5 % (and above
/// 100 N, so that a missed impact cannot pass), and every station to stay
/// within 1e-6 of the clearance until the first impact. Returns that time.
inline double expectEnginesAgreeUpToTheFirstImpact(const ModelDescription& model,
                                                   const Trajectory& simbody,
                                                   const Trajectory& direct_run,
                                                   double clearance_m) {
  double first_impact = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < model.ring_contacts.size(); ++j) {
    SCOPED_TRACE(model.ring_contacts[j].name);
    const double ts = firstContactTime(simbody, j), td = firstContactTime(direct_run, j);
    EXPECT_FALSE(std::isnan(ts) || std::isnan(td)) << "the rotor must reach the ring";
    if (std::isnan(ts) || std::isnan(td)) continue;
    EXPECT_NEAR(ts, td, 1e-6);
    first_impact = std::min({first_impact, ts, td});
    const auto ps = firstImpactPeak(simbody, j, 1.0), pd = firstImpactPeak(direct_run, j, 1.0);
    EXPECT_GT(pd.peak_force_N, 100.0);
    EXPECT_NEAR(ps.peak_force_N, pd.peak_force_N, 0.005 * pd.peak_force_N);
  }
  const std::vector<double> separation = largestStationSeparation(simbody, direct_run, first_impact);
  for (std::size_t i = 0; i < separation.size(); ++i)
    EXPECT_LT(separation[i], 1e-6 * clearance_m) << model.stations[i].name;
  return first_impact;
}

/// For runs that need not reach a ring (a levitated machine under a fault):
/// the earliest first contact of any ring in either run (past the end if
/// none is touched), with every station within tolerance_over_clearance of
/// the first contact's clearance until then. Returns that time.
inline double expectStationsAgreeBeforeAnyContact(const ModelDescription& model,
                                                  const Trajectory& simbody,
                                                  const Trajectory& direct_run,
                                                  double tolerance_over_clearance) {
  double until = model.simulation.end_time_s + 1;
  for (std::size_t j = 0; j < model.ring_contacts.size(); ++j)
    for (const Trajectory* t : {&simbody, &direct_run}) {
      const double touch = firstContactTime(*t, j);
      if (!std::isnan(touch)) until = std::min(until, touch);
    }
  const double clearance = model.ring_contacts.at(0).radial_clearance_m;
  const std::vector<double> separation = largestStationSeparation(simbody, direct_run, until);
  for (std::size_t i = 0; i < separation.size(); ++i)
    EXPECT_LT(separation[i], tolerance_over_clearance * clearance) << model.stations[i].name;
  return until;
}

}  // namespace rotordrop
