// [[task]] under gjm-rmrc on the trial arms: the end effector reaches the target in Simbody runs,
// the controller's end effector is the plant's, rns leaves the base still, and bad tasks are
// located errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "control/GjmRmrcController.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::scenario {
namespace {

const std::string kArms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";

ControllerRun reach(const Scenario& sc) {
  ControllerRun run = runController(sc, control::ControllerKind::GjmRmrc);
  EXPECT_TRUE(run.result.ok) << run.result.failure;
  return run;
}

// The largest |ee_m - ee| over the full-rate rows: the GJM's end effector at the measured base
// pose and q against Simbody's station on the last body.
double modelAgainstPlant(const sim::Trace& tr) {
  double worst = 0;
  for (const char* axis : {"_x", "_y", "_z"}) {
    const auto& m = tr.column(std::string("ee_m") + axis);
    const auto& p = tr.column(std::string("ee") + axis);
    for (std::size_t i = 0; i < m.size(); ++i) worst = std::max(worst, std::abs(m[i] - p[i]));
  }
  return worst;
}

double largestJointTravel(const sim::Trace& tr, int n) {
  double travel = 0;
  for (int k = 0; k < n; ++k) {
    const auto& q = tr.column("q" + std::to_string(k + 2));
    const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
    travel = std::max(travel, *hi - *lo);
  }
  return travel;
}

// The UR5-like arm: 0.3 m in 4 s, then 2.5 s at rest. Measured: 3e-11 m at the end.
TEST(EndEffectorTask, Ur5ReachesItsTargetWithinAMicrometre) {
  const ControllerRun run = reach(loadScenarioFile(kArms + "ur5-reach.toml"));
  ASSERT_TRUE(run.metrics && run.metrics->task);
  EXPECT_LT(run.metrics->task->ee_error_final, 1e-6);
  EXPECT_LT(run.metrics->task->ee_error_max, 1e-6);
  const auto& tr = run.result.full_rate;
  EXPECT_NEAR(tr.column("ee_x").back(), 0.45, 1e-6);
  EXPECT_NEAR(tr.column("ee_y").back(), 0.30, 1e-6);
  EXPECT_NEAR(tr.column("ee_z").back(), 0.75, 1e-6);
  EXPECT_LT(modelAgainstPlant(tr), 1e-9);
  // Not reactionless: the base turns under the arm (0.03 rad here).
  EXPECT_GT(run.metrics->base_rotation_max, 1e-2);
}

// A 6-D task on the UR5-like arm: the position and an orientation (roll, pitch, yaw) together.
// Measured: 1.9e-6 m and 1.7e-6 rad at the end (the damping acts on the way: 4.5 mm at most).
TEST(EndEffectorTask, Ur5ReachesAnOrientationToo) {
  Scenario sc = loadScenarioFile(kArms + "ur5-reach.toml");
  ASSERT_TRUE(sc.task);
  sc.task->orientation_rpy = Eigen::Vector3d(0.3, 1.2, -0.2);
  ControllerRun run = runController(sc, control::ControllerKind::GjmRmrc);
  ASSERT_TRUE(run.result.ok) << run.result.failure;
  const sim::Trace& tr = run.result.full_rate;
  const double position =
      std::hypot(tr.column("ee_x").back() - 0.45, tr.column("ee_y").back() - 0.30,
                 tr.column("ee_z").back() - 0.75);
  EXPECT_LT(position, 1e-5);
  EXPECT_LT(tr.column("ee_rot_err").back(), 1e-5);
  // The turn asked for, from the end effector's start orientation, is over a radian.
  const Eigen::Matrix3d R0 =
      control::poseAtRest(sc.system, sc.initial.q, sc.initial.base_attitude).R;
  EXPECT_GT(control::orientationError(control::rotationOfRpy(*sc.task->orientation_rpy), R0).norm(),
            1.0);
}

// The 7-joint 17 m arm, 0.6 m in 8 s from its bent pose, then 4 s at rest.
TEST(EndEffectorTask, SsrmsLikeArmReachesItsTargetWithinAMicrometre) {
  const Scenario sc = parseScenario(R"(
duration = 12.0
output_interval = 0.05
controllers = ["gjm-rmrc"]
[system]
urdf = "ssrms-like.urdf"
[integrator]
method = "cpodes"
accuracy = 1e-10
[initial]
q = [0.0, 0.0, 0.3, -0.6, 0.3, 0.0, 0.0]
[[task]]
target = [0.3, 0.4, 15.8]
duration = 8.0
)",
                                    kArms + "ssrms-short-reach.toml");
  const ControllerRun run = reach(sc);
  ASSERT_TRUE(run.metrics && run.metrics->task);
  EXPECT_LT(run.metrics->task->ee_error_final, 1e-6);
  EXPECT_LT(modelAgainstPlant(run.result.full_rate), 1e-9);
}

// rns: the base's angular velocity is zero along the motion up to the integration's accuracy,
// while a joint turns by more than 1 rad. Measured: |w_0| <= 6e-11 rad/s, joint 6 turns by 1.005
// rad.
TEST(EndEffectorTask, RnsLeavesTheBaseStillWhileTheArmMoves) {
  const ControllerRun run = reach(loadScenarioFile(kArms + "ssrms-reach-rns.toml"));
  ASSERT_TRUE(run.metrics && run.metrics->task);
  EXPECT_LT(run.metrics->task->base_rate_max, 1e-6);
  EXPECT_LT(run.metrics->base_rotation_max, 1e-6);
  EXPECT_GT(largestJointTravel(run.result.full_rate, 7), 1.0);
  EXPECT_LT(run.metrics->task->ee_error_final, 1e-6);
}

// The 17 m arm's reach and 20 s hold under CPodes at 1e-10 (the default for closed loops): its
// joint law's feedforward carries no rounding noise that the implicit integrator cannot converge
// on. Measured: 424 steps (59,000 when ddq_d differenced the whole command over +-1e-6 s, 2,500
// steps a second through the hold), the end effector 5.2e-9 m from its target.
TEST(EndEffectorTask, TheLongArmHoldsItsTargetInFewSteps) {
  const ControllerRun run = reach(loadScenarioFile(kArms + "ssrms-reach.toml"));
  ASSERT_TRUE(run.metrics && run.metrics->task);
  EXPECT_GT(run.result.steps, 0);
  EXPECT_LT(run.result.steps, 1500);
  EXPECT_LT(run.metrics->task->ee_error_final, 1e-7);
}

std::string errorOf(const std::string& task, const std::string& urdf = "ur5-on-bus.urdf",
                    const std::string& controllers = "[\"gjm-rmrc\"]") {
  const std::string text = "controllers = " + controllers + "\n[system]\nurdf = \"" + urdf +
                           "\"\n[initial]\nq = [0.0, -1.2, 1.0, -1.2, -1.57, 0.0" +
                           std::string(urdf == "ur5-on-bus.urdf" ? "" : ", 0.0") + "]\n[[task]]\n" +
                           task;
  try {
    parseScenario(text, kArms + "bad.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(EndEffectorTask, BadTasksAreLocatedErrors) {
  const std::string far = errorOf("target = [3.0, 0.0, 0.5]\nduration = 4.0\n");
  EXPECT_NE(far.find("bad.toml:7:10: task[0].target: the point (3, 0, 0.5) m is"),
            std::string::npos)
      << far;
  EXPECT_NE(far.find("beyond the arm's reach of"), std::string::npos) << far;
  const std::string rns = errorOf(
      "target = [0.5, 0.1, 0.8]\nduration = 4.0\norientation = [0, 0, 0]\nmode = \"rns\"\n");
  EXPECT_NE(rns.find("task[0].mode: rns keeps the joint rates where the base does not turn"),
            std::string::npos)
      << rns;
  EXPECT_NE(rns.find("a 6-D task needs at least 9 joints; the arm has 6"), std::string::npos)
      << rns;
  EXPECT_NE(errorOf("target = [0.5, 0.1, 0.8]\nduration = 4.0\n", "ur5-on-bus.urdf", "[\"ctc\"]")
                .find("bad.toml:6:1: task[0]: only gjm-rmrc follows a task"),
            std::string::npos);
  EXPECT_NE(errorOf("path = \"circular\"\ncenter = [0.5, 0.1, 0.8]\nangle = 1.0\nduration = 4.0\n")
                .find("task[0].axis: a circular path needs center, axis and angle"),
            std::string::npos);
  EXPECT_NE(errorOf("target = [0.5, 0.1, 0.8]\n").find("task[0].duration: needs `duration`"),
            std::string::npos);
  EXPECT_NE(errorOf("target = [0.5, 0.1, 0.8]\nduration = 4.0\n[[task]]\ntarget = [0.5, 0.1, "
                    "0.8]\nduration = 4.0\n")
                .find("task[1]: only one [[task]] is read"),
            std::string::npos);
  EXPECT_NE(errorOf("target = [0.5, 0.1, 0.8]\nduration = 4.0\nspeed = 1\n").find("task[0].speed"),
            std::string::npos);
}

// The SSRMS-like arm's joints turn at 0.07 rad/s at most: 2 m in 0.5 s (7.9 m/s at the peak) is
// beyond the 4.9 m/s they allow (a warning).
TEST(EndEffectorTask, APathFasterThanTheJointsIsAWarning) {
  const Scenario sc = parseScenario(R"(
controllers = ["gjm-rmrc"]
[system]
urdf = "ssrms-like.urdf"
[initial]
q = [0.0, 0.0, 0.3, -0.6, 0.3, 0.0, 0.0]
[[task]]
target = [2.0, 0.0, 15.5]
duration = 0.5
)",
                                    kArms + "fast.toml");
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("fast.toml:9:12: task[0].duration: the path's peak speed"),
            std::string::npos)
      << sc.warnings[0];
  EXPECT_NE(sc.warnings[0].find("the joints' velocity limits allow at most"), std::string::npos);
}

}  // namespace
}  // namespace spacearm::scenario
