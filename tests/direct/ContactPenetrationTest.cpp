// The step history locates contact onsets and releases with a contact's
// penetration alone (DirectFormulation::contactPenetration): it must be the
// full evaluation's penetration to the bit, for rings on races, rings fixed
// in the ground and rings fixed in a moving housing.
#include <gtest/gtest.h>

#include <random>

#include "common/ShippedModels.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop::direct {
namespace {

TEST(ContactPenetration, IsTheEvaluationsPenetrationToTheBitInEveryShippedModel) {
  std::mt19937 random(20261224);
  int contacts_checked = 0, touching = 0;
  for (const auto& path : test::shippedModels()) {
    SCOPED_TRACE(path.string());
    const DirectFormulation formulation(readModelFile(path.string()));
    const Eigen::VectorXd start = formulation.initialState();
    for (int trial = 0; trial < 20; ++trial) {
      // Positions and rates scattered about the start by up to a few
      // clearances (the rotor near, in and beyond its rings).
      Eigen::VectorXd y = start;
      std::uniform_real_distribution<double> offset(-3 * formulation.smallestClearance(),
                                                    3 * formulation.smallestClearance());
      for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += offset(random);
      for (int j = 0; j < formulation.contactCount(); ++j) {
        const double evaluated_m = formulation.evaluateContact(j, y).penetration_m;
        ASSERT_EQ(formulation.contactPenetration(j, y), evaluated_m) << "contact " << j;
        ++contacts_checked;
        if (evaluated_m > 0) ++touching;
      }
    }
  }
  EXPECT_GT(contacts_checked, 100);
  EXPECT_GT(touching, 10) << "the scatter must reach into the rings";
}

}  // namespace
}  // namespace rotordrop::direct
