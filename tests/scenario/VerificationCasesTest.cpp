// The verification runs made for a system: torques scaled to its inertias, and the premise they
// check (free-floating plant and DEM agree, momentum and energy kept) holding on a 3-link arm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario/ScenarioRun.h"
#include "scenario/VerificationCases.h"

namespace spacearm::scenario {
namespace {

// One link on a base, in the plane: with the centre of mass fixed and zero angular momentum,
// the base and link inertias about their centres a = I0 + mu R0^2, b = I1 + mu L1^2 and the
// coupling k = mu R0 L1 cos q (mu = m0 m1 / (m0 + m1)) give the kinetic energy
// (1/2)[w0 w1][a k; k b][w0 w1]^T; eliminating w0 by a w0 + k w1 + k w0 + b w1 = 0, w1 = w0 + dq:
// M* = (a b - k^2) / (a + 2 k + b).
TEST(VerificationCases, TorqueIsHalfTheReducedInertiaOfTheJoint) {
  const model::ManipulatorParameters p = model::planarChain(1);  // base 4 kg, 0.4; link 1 kg, 0.1
  const double q = 0.3, mu = 4.0 * 1.0 / 5.0, R0 = 0.5, L1 = 0.5;
  const double a = 0.4 + mu * R0 * R0, b = 0.1 + mu * L1 * L1, k = mu * R0 * L1 * std::cos(q);
  const std::vector<double> tau = verificationTorques(p, Eigen::VectorXd::Constant(1, q));
  ASSERT_EQ(tau.size(), 1u);
  EXPECT_NEAR(tau[0], 0.5 * (a * b - k * k) / (a + 2 * k + b), 1e-14);
}

TEST(VerificationCases, ThePaperSystemKeepsItsEmbeddedCases) {
  const VerificationCases v = verificationCases(model::table4(), "ignored");
  EXPECT_EQ(v.free_floating.name, "open-loop-sinusoid-free-floating");
  EXPECT_EQ(v.dem.name, "open-loop-sinusoid-dem");
  EXPECT_EQ(v.coast.name, "open-loop-coast-free-floating");
  EXPECT_EQ(v.equivalence_name, "open-loop-sinusoid");
  EXPECT_EQ(v.conservation_name, "open-loop-coast");
}

double maxAbsDifference(const sim::Trace& a, const sim::Trace& b, const std::string& column) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.rowCount(), b.rowCount()); ++i)
    d = std::max(d, std::abs(a.column(column)[i] - b.column(column)[i]));
  return d;
}

TEST(VerificationCases, ThreeLinkArmFreeFloatingAndDemAgreeAndTheCoastConserves) {
  const VerificationCases v = verificationCases(model::planarChain(3), "three", 2.0);
  EXPECT_EQ(v.free_floating.name, "three-sinusoid-free-floating");
  EXPECT_EQ(v.dem.plant, plant::PlantKind::Dem);
  EXPECT_EQ(v.equivalence_name, "three-sinusoid");
  const sim::RunResult ff = runScenario(v.free_floating), dem = runScenario(v.dem);
  ASSERT_TRUE(ff.ok && dem.ok) << ff.failure << dem.failure;
  ASSERT_EQ(ff.trace.rowCount(), dem.trace.rowCount());
  EXPECT_DOUBLE_EQ(ff.trace.column("t").back(), 2.0);
  for (int k = 2; k <= 4; ++k) {
    const std::string q = "q" + std::to_string(k);
    EXPECT_LT(maxAbsDifference(ff.trace, dem.trace, q), 1e-8) << q;
    // The torques move every joint: the agreement is not that of two arms at rest.
    const auto& x = ff.trace.column(q);
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    EXPECT_GT(*hi - *lo, 0.2) << q;
  }
  const sim::RunResult coast = runScenario(v.coast);
  ASSERT_TRUE(coast.ok) << coast.failure;
  const sim::Trace& c = coast.trace;
  const auto& ke = c.column("ke");
  ASSERT_GT(ke.front(), 0.01);  // it starts moving
  double dT = 0, dL = 0;
  for (std::size_t i = 0; i < c.rowCount(); ++i) {
    dT = std::max(dT, std::abs(ke[i] - ke.front()));
    dL = std::max(dL, std::abs(c.column("L_z")[i] - c.column("L_z")[0]));
  }
  EXPECT_LT(dT / ke.front(), 1e-9);
  EXPECT_LT(dL, 1e-10);
}

}  // namespace
}  // namespace spacearm::scenario
