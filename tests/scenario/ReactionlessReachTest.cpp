// The default report's reach on the 7-joint servicing arm (arm7-reach, arm7-reach-rns): what its
// claim states holds on the runs, and a reach that meets J* P's singularity is judged singular.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/RunVerdict.h"

namespace spacearm::scenario {
namespace {

ControllerRun reach(const Scenario& sc) {
  ControllerRun run = runController(sc, control::ControllerKind::GjmRmrc);
  EXPECT_TRUE(run.result.ok) << run.result.failure;
  return run;
}

// max |q_j(t) - q_j(0)| over the joints and the rows.
double largestJointTravel(const sim::Trace& tr, int n) {
  double travel = 0;
  for (int k = 0; k < n; ++k) {
    const auto& q = tr.column("q" + std::to_string(k + 2));
    for (double x : q) travel = std::max(travel, std::abs(x - q.front()));
  }
  return travel;
}

// rns: the base's rate stays at the integration's accuracy (measured 9.6e-13 rad/s) while the
// wrist pitch turns by 1.06 rad, and the end effector ends on its target (3e-12 m); J* P's
// smallest singular value stays above the damping threshold (0.090 at least), so the verdict
// names no singularity.
TEST(ReactionlessReach, RnsKeepsTheBusStillWhileAJointTurnsARadian) {
  const ControllerRun run = reach(embeddedScenario("arm7-reach-rns"));
  ASSERT_TRUE(run.metrics && run.metrics->task);
  const sim::TaskMetrics& t = *run.metrics->task;
  EXPECT_LT(t.base_rate_max, 1e-6);
  EXPECT_LT(run.metrics->base_rotation_max, 1e-6);
  EXPECT_LT(t.ee_error_final, 1e-6);
  EXPECT_GT(largestJointTravel(run.result.full_rate, 7), 1.0);
  EXPECT_GT(t.sigma_min, 0.05);
  EXPECT_FALSE(run.verdict.singular_time_s);
  EXPECT_EQ(sim::verdictSummary(run.verdict).find("singular"), std::string::npos);
}

// Plain rmrc on the same reach: the bus turns (measured 0.094 rad), the end effector still ends
// on its target.
TEST(ReactionlessReach, RmrcTurnsTheBus) {
  const ControllerRun run = reach(embeddedScenario("arm7-reach"));
  ASSERT_TRUE(run.metrics && run.metrics->task);
  EXPECT_GT(run.metrics->base_rotation_max, 0.05);
  EXPECT_GT(run.metrics->task->base_rate_max, 1e-2);
  EXPECT_LT(run.metrics->task->ee_error_final, 1e-6);
  EXPECT_FALSE(run.verdict.singular_time_s);
}

// The same rns reach from the shoulder pitched 0.2 rad less: J* P loses rank on the way
// (measured: below 0.05 from t = 1.65 s, down to 1.65e-4; 0.076 m off at the end), the damped
// inverse leaves the path and the verdict says where. The trace's gjm_sigma_min is the threshold
// test's input: its first row below 0.05 is the verdict's time.
TEST(ReactionlessReach, AReachThroughJStarPsSingularityIsJudgedSingular) {
  Scenario sc = embeddedScenario("arm7-reach-rns");
  sc.initial.q(1) = -0.4;
  const ControllerRun run = reach(sc);
  ASSERT_TRUE(run.metrics && run.metrics->task);
  ASSERT_TRUE(run.verdict.singular_time_s);
  const sim::Trace& tr = run.result.full_rate;
  const auto& t = tr.column("t");
  const auto& sigma = tr.column("gjm_sigma_min");
  std::size_t first = 0;
  while (first < sigma.size() && !(sigma[first] < 0.05)) ++first;
  ASSERT_LT(first, sigma.size());
  EXPECT_DOUBLE_EQ(*run.verdict.singular_time_s, t[first]);
  EXPECT_LT(*run.verdict.singular_sigma_min, 0.01);
  EXPECT_DOUBLE_EQ(*run.verdict.singular_sigma_min, run.metrics->task->sigma_min);
  EXPECT_GT(run.metrics->task->ee_error_final, 1e-3);
  EXPECT_NE(sim::verdictSummary(run.verdict).find("singular at t = "), std::string::npos);
}

// show on a gjm-rmrc case: its joints have no [[reference]], and the comment says they move as the
// task resolves them rather than that they hold their angle; the text reads back the same.
TEST(ReactionlessReach, ShowSaysTheJointsFollowTheTask) {
  const Scenario sc = embeddedScenario("arm7-reach");
  const std::string shown = resolvedScenarioToml(sc, /*say_origins=*/true);
  EXPECT_EQ(shown.find("holds its angle"), std::string::npos) << shown;
  EXPECT_NE(shown.find("gjm-rmrc follows none: the joint moves as J*'s inverse resolves the "
                       "[[task]]"),
            std::string::npos)
      << shown;
  EXPECT_EQ(resolvedScenarioToml(parseScenario(shown, "shown.toml")), resolvedScenarioToml(sc));
}

}  // namespace
}  // namespace spacearm::scenario
