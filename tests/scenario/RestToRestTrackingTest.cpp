// A rest-to-rest reference tracked by computed torque on a user's arm (the UR5-like arm on its
// bus): the error along a quintic against the same move as a step.
#include <gtest/gtest.h>

#include <string>

#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::scenario {
namespace {

const std::string kArms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";

// Shoulder lift from -1.2 to -0.9 rad, the other joints held, 4 s under ctc.
Scenario shoulderLift(const std::string& reference) {
  return parseScenario(
      "controllers = [\"ctc\"]\nduration = 4.0\nplant = \"free-floating\"\n"
      // RK-Merson at 1e-12 (an accuracy given keeps it): the integration error is what is left.
      "[integrator]\naccuracy = 1e-12\n"
      "[system]\nurdf = \"ur5-on-bus.urdf\"\n"
      "[initial]\nq = [0.0, -1.2, 1.0, -1.2, -1.57, 0.0]\n"
      "[[reference]]\njoint = 3\n" +
          reference,
      kArms + "case.toml");
}

TEST(RestToRestTracking, ComputedTorqueFollowsAQuinticFarCloserThanAStep) {
  const ControllerRun step =
      runController(shoulderLift("kind = \"step\"\nvalue = -0.9\n"), control::ControllerKind::Ctc);
  const ControllerRun quintic =
      runController(shoulderLift("kind = \"quintic\"\nvalue = -0.9\nstart = 0.5\nend = 3.0\n"),
                    control::ControllerKind::Ctc);
  ASSERT_TRUE(step.result.ok) << step.result.failure;
  ASSERT_TRUE(quintic.result.ok) << quintic.result.failure;
  ASSERT_TRUE(step.metrics && quintic.metrics);
  const sim::JointMetrics &s = step.metrics->joints[1], &q = quintic.metrics->joints[1];
  // The step's error starts at its whole size, 0.3 rad. Computed torque with the exact model
  // and no start error makes the error dynamics e'' + 2w e' + w^2 e = 0 from e = 0: along the
  // quintic only the integration error is left (measured 1.1e-13 rad max, IAE 7.3e-14 rad s
  // against the step's 0.112 rad s).
  EXPECT_FALSE(s.tracking_error_max.has_value());
  ASSERT_TRUE(q.tracking_error_max && q.tracking_error_rms);
  EXPECT_LT(*q.tracking_error_max, 1e-9);
  EXPECT_LE(*q.tracking_error_rms, *q.tracking_error_max);
  EXPECT_LT(q.iae, 1e-9 * s.iae);
  // Settled 2 % of 0.3 rad at once after the motion's end, with no overshoot to speak of.
  ASSERT_TRUE(q.settling_time_s.has_value());
  EXPECT_LT(*q.settling_time_s, 0.05);
  EXPECT_LT(*q.overshoot_pct, 0.5);
  EXPECT_TRUE(quintic.metrics->has_motions);
  EXPECT_FALSE(step.metrics->has_motions);
}

}  // namespace
}  // namespace spacearm::scenario
