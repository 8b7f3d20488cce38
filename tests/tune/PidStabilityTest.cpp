// pid's stability condition: the Routh-Hurwitz bound against the roots of the cubic, and the
// servicing arm's numbers against the hand computation in its scenario's comment.
#include "tune/PidStability.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "scenario/EmbeddedScenarios.h"

namespace spacearm::tune {
namespace {

// The largest real part of the roots of J s^3 + K_D s^2 + K_P s + K_I (companion matrix).
double largestRealPart(double J, double KD, double KP, double KI) {
  Eigen::Matrix3d c;
  c << -KD / J, -KP / J, -KI / J, 1, 0, 0, 0, 1, 0;
  return c.eigenvalues().real().maxCoeff();
}

// The servicing arm from its straight pose, with pid's default gains (K_P = 10, K_D = 4,
// alpha = 3, K_I = 25/3): its comment says M* reaches 57 kg m^2 at the shoulder, so alpha must
// exceed 57 x 10 / 4^2 = 36 (35.6), or every gain grow by 36 / 3 = 11.9.
TEST(PidStability, TheServicingArmsDefaultsBreakTheCondition) {
  scenario::Scenario sc = scenario::embeddedScenario("spatial-arm-step");
  sc.control.pid = control::PidParameters{};
  const PidStability s = pidStability(sc);
  EXPECT_NEAR(s.inertia, 57, 0.5);
  EXPECT_DOUBLE_EQ(s.KP, 10);
  EXPECT_DOUBLE_EQ(s.KD, 4);
  EXPECT_DOUBLE_EQ(s.KI, 25.0 / 3);
  EXPECT_NEAR(s.alpha_needed, s.inertia * 10 / 16, 1e-12);
  EXPECT_NEAR(s.alpha_needed, 35.6, 0.4);
  EXPECT_NEAR(s.scale_needed, s.inertia * (25.0 / 3) / 40, 1e-12);
  EXPECT_NEAR(s.scale_needed, s.alpha_needed / 3, 1e-12);
  EXPECT_FALSE(s.stable());
  EXPECT_GT(largestRealPart(s.inertia, s.KD, s.KP, s.KI), 0);
  const auto warning = pidStabilityWarning(sc);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("alpha above 35."), std::string::npos) << *warning;
  // The scenario's own gains (K_D = 6, alpha = 100) meet it: no warning.
  EXPECT_FALSE(pidStabilityWarning(scenario::embeddedScenario("spatial-arm-step")));
}

// Just past either bound the roots cross into the left half plane: the bounds are the boundary.
TEST(PidStability, TheBoundsAreWhereTheRootsCross) {
  scenario::Scenario sc = scenario::embeddedScenario("spatial-arm-step");
  sc.control.pid = control::PidParameters{};
  const PidStability s = pidStability(sc);
  for (const double f : {0.99, 1.01}) {
    const double alpha = f * s.alpha_needed;
    const double KI = s.KP * s.KP / (alpha * s.KD);  // Eq. (38)
    EXPECT_EQ(largestRealPart(s.inertia, s.KD, s.KP, KI) < 0, f > 1) << f;
    const double c = f * s.scale_needed;
    EXPECT_EQ(largestRealPart(s.inertia, c * s.KD, c * s.KP, c * s.KI) < 0, f > 1) << f;
  }
  sc.control.pid.gains.normalized.alpha = 1.01 * s.alpha_needed;
  EXPECT_TRUE(pidStability(sc).stable());
  EXPECT_FALSE(pidStabilityWarning(sc));
}

}  // namespace
}  // namespace spacearm::tune
