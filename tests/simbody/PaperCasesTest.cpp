// The paper's cases as authored in models/: what the seed paper states for
// them and what follows from first principles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

std::string casePath(const std::string& file) {
  return std::string(ROTORDROP_MODELS_DIR) + "/cases/" + file;
}

double peakForce(const Trajectory& trajectory, std::size_t contact) {
  double peak = 0;
  for (const auto& s : trajectory.samples) peak = std::max(peak, s.contacts[contact].normal_force_N);
  return peak;
}

// Paper, first case: "The journal bearing was able to provide a central
// support to the rotor and prevent impact."
TEST(PaperCases, CaseAJournalBearingActiveNoAuxiliaryContactIn300ms) {
  const ModelDescription model = readModelFile(casePath("A_journal_active.xml"));
  ASSERT_DOUBLE_EQ(model.simulation.end_time_s, 0.3);
  const Trajectory trajectory = simulateWithSimbody(model);
  ASSERT_NEAR(trajectory.samples.back().time_s, 0.3, 1e-12);
  for (std::size_t c = 0; c < trajectory.contact_names.size(); ++c) {
    SCOPED_TRACE(trajectory.contact_names[c]);
    EXPECT_EQ(peakForce(trajectory, c), 0.0);
    double smallest_gap_m = 1;
    for (const auto& s : trajectory.samples)
      smallest_gap_m = std::min(smallest_gap_m, -s.contacts[c].penetration_m);
    EXPECT_GT(smallest_gap_m, 0.0);
  }
}

// Case C loses the journal bearing too: the rotor must land on both
// auxiliary bearings, never on the journal bore first (its clearance is
// larger), and the friction must spin the races up in the spin direction.
TEST(PaperCases, CaseCRotorLandsOnBothAuxiliaryBearingsAndSpinsTheRacesUp) {
  ModelDescription model = readModelFile(casePath("C_journal_lost_Kb1e7_Cb1000.xml"),
                                         {{"simulation.end_time", "0.15"}});
  const Trajectory trajectory = simulateWithSimbody(model);
  for (const char* name : {"contact1", "contact3"}) {
    SCOPED_TRACE(name);
    const auto c = static_cast<std::size_t>(
        std::find(trajectory.contact_names.begin(), trajectory.contact_names.end(), name) -
        trajectory.contact_names.begin());
    ASSERT_LT(c, trajectory.contact_names.size());
    // Impact of about 45 kg falling 0.25 mm on a 1e7 N/m race support through
    // a 5e8 N/m contact: far above the static weight share (~220 N).
    EXPECT_GT(peakForce(trajectory, c), 1000.0);
  }
  for (std::size_t r = 0; r < trajectory.race_names.size(); ++r)
    EXPECT_GT(trajectory.samples.back().races[r].spin_rad_s, 1.0) << trajectory.race_names[r];
}

}  // namespace
}  // namespace rotordrop
