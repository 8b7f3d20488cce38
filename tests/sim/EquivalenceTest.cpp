// The paper's premise: same torques, same initial state -> same joint trajectories for the
// free-floating system and its DEM, here to 1e-8 rad and 1e-8 m over 20 s.
#include <gtest/gtest.h>

#include "sim/RunHelpers.h"

namespace spacearm::sim {
namespace {

using testing::maxAbsDifference;

void expectEquivalent(const scenario::Scenario& ff_case, const scenario::Scenario& dem_case) {
  ASSERT_EQ(ff_case.plant, plant::PlantKind::FreeFloating);
  ASSERT_EQ(dem_case.plant, plant::PlantKind::Dem);
  const RunResult a = scenario::runScenario(ff_case);
  const RunResult b = scenario::runScenario(dem_case);
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  ASSERT_EQ(a.trace.rowCount(), b.trace.rowCount());
  EXPECT_DOUBLE_EQ(a.trace.column("t").back(), 20.0);
  const int n = ff_case.system.armLinkCount();
  double motion = 0;  // the comparison means something only if the arm moved
  for (int k = 0; k < n; ++k) {
    const std::string j = std::to_string(k + 2);
    EXPECT_LT(maxAbsDifference(a.trace, b.trace, "q" + j), 1e-8) << "q" << j;
    EXPECT_LT(maxAbsDifference(a.trace, b.trace, "tau" + j), 1e-12) << "tau" << j;
    motion = std::max(motion, testing::maxAbs(a.trace, "q" + j));
  }
  EXPECT_GT(motion, 0.3);
  for (const char* c : {"ee_x", "ee_y", "ee_z"})
    EXPECT_LT(maxAbsDifference(a.trace, b.trace, c), 1e-8) << c;
  for (const char* c : {"L_x", "L_y", "L_z"})
    EXPECT_LT(maxAbsDifference(a.trace, b.trace, c), 1e-9) << c;
}

class VerificationCase : public ::testing::TestWithParam<const char*> {};

TEST_P(VerificationCase, FreeFloatingAndDemAgree) {
  const std::string name = GetParam();
  expectEquivalent(testing::scenarioFile("open-loop-" + name + "-free-floating"),
                   testing::scenarioFile("open-loop-" + name + "-dem"));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, VerificationCase,
                         ::testing::Values("sinusoid", "step", "coast", "tumble"));

// Beyond Table 4: a 3-link planar arm, and a 2-link arm whose joint axes are not parallel.
scenario::Scenario withSystem(scenario::Scenario sc, const model::ManipulatorParameters& p) {
  sc.system = p;
  const int n = p.armLinkCount();
  sc.torques.resize(n);
  sc.initial.q = Eigen::VectorXd::LinSpaced(n, 0.4, -0.6);
  sc.initial.dq = Eigen::VectorXd::LinSpaced(n, 0.2, -0.3);
  for (int k = 0; k < n; ++k) sc.torques[k].sinusoids = {{0.3 / (k + 1), 1.1 + 0.4 * k, 0.3 * k}};
  return sc;
}

TEST(Equivalence, ThreeLinkPlanarArm) {
  const auto p = model::planarChain(3);
  expectEquivalent(withSystem(testing::scenarioFile("open-loop-sinusoid-free-floating"), p),
                   withSystem(testing::scenarioFile("open-loop-sinusoid-dem"), p));
}

TEST(Equivalence, NonParallelJointAxes) {
  auto p = model::table4();
  p.joint_axes[1] = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
  p.bodies[2].L = Eigen::Vector3d(0.5, 0.1, 0);
  expectEquivalent(withSystem(testing::scenarioFile("open-loop-tumble-free-floating"), p),
                   withSystem(testing::scenarioFile("open-loop-tumble-dem"), p));
}

}  // namespace
}  // namespace spacearm::sim
