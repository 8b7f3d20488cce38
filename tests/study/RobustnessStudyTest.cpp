// Which cases the study tunes, over which horizon and under which limit, on the embedded cases
// (their events by hand: the pulse's edges at 5 and 25 s, the disturbance at 20 s).
#include "study/RobustnessStudy.h"

#include <gtest/gtest.h>

#include "scenario/EmbeddedScenarios.h"

namespace spacearm::study {
namespace {

TEST(RobustnessStudy, EachCaseIsJudgedUpToTenSecondsAfterItsLastEvent) {
  EXPECT_EQ(judgedDuration(scenario::embeddedScenario("paper-step"), 10), 10.0);
  EXPECT_EQ(judgedDuration(scenario::embeddedScenario("paper-pulse"), 10), 35.0);
  EXPECT_EQ(judgedDuration(scenario::embeddedScenario("paper-disturbance"), 10), 30.0);
  EXPECT_EQ(judgedDuration(scenario::embeddedScenario("paper-disturbance"), 30), 40.0);
  EXPECT_EQ(judgedDuration(scenario::embeddedScenario("paper-pulse"), 2), 27.0);
}

TEST(RobustnessStudy, TunedAreTheCasesWithFsmpidBesideSmpidOnTheExactModel) {
  EXPECT_TRUE(tunedCase(scenario::embeddedScenario("paper-step")));
  EXPECT_TRUE(tunedCase(scenario::embeddedScenario("paper-pulse")));
  EXPECT_FALSE(tunedCase(scenario::embeddedScenario("paper-step-uncertain")));  // an estimate
  EXPECT_FALSE(tunedCase(scenario::embeddedScenario("open-loop-step-dem")));
  scenario::Scenario no_smpid = scenario::embeddedScenario("paper-step");
  no_smpid.controllers = {control::ControllerKind::Fsmpid, control::ControllerKind::Pid};
  EXPECT_FALSE(tunedCase(no_smpid));
}

TEST(RobustnessStudy, TheTuningMinimisesIaeUnderFsmpidsPeakTorque) {
  RobustnessSettings s;
  s.tune_evaluations = 24;
  s.tune_seed = 7;
  const tune::FixedGainTuning t = caseTuning(scenario::embeddedScenario("paper-pulse"), s, 7.5);
  EXPECT_EQ(t.controller, control::ControllerKind::Smpid);
  EXPECT_EQ(t.objective, "iae");
  ASSERT_EQ(t.limits.size(), 1u);
  EXPECT_EQ(t.limits[0].text(), "peak_torque<=7.5");
  EXPECT_EQ(t.evaluations, 24);
  EXPECT_EQ(t.seed, 7u);
  EXPECT_EQ(t.duration, 35.0);
  EXPECT_EQ(t.accuracy, 1e-7);
}

TEST(RobustnessStudy, TheSweepFrameIsThatOfTheSweepCommand) {
  const scenario::Scenario sc = scenario::embeddedScenario("robustness-step");
  ASSERT_TRUE(sc.sweep);
  const sweep::SweepData d = sweepFrame(sc, *sc.sweep);
  EXPECT_EQ(sweep::metaValue(d.meta, "scenario_name", "test"), "robustness-step");
  EXPECT_EQ(sweep::metaValue(d.meta, "controllers", "test"), "fsmpid,smpid,ctc");
  EXPECT_EQ(sweep::metaValue(d.meta, "runs", "test"), std::to_string(sc.sweep->runs));
  EXPECT_EQ(sweep::metaValue(d.meta, "shard", "test"), "all");
  EXPECT_TRUE(d.rows.empty());
}

}  // namespace
}  // namespace spacearm::study
