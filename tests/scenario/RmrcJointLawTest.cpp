// gjm-rmrc over a joint law other than ctc ([control.gjm-rmrc] joint_law): the reach of the 7-joint
// servicing arm and of the UR5-like arm under fsmpid, pid and smpid, and how the key is read.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "control/FuzzyGainScheduler.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

using control::ControllerKind;

struct Reach {
  ControllerRun run;
  sim::TaskMetrics task;
};

Reach reach(Scenario sc, ControllerKind joint_law) {
  sc.control.rmrc_joint_law = joint_law;
  Reach r{runController(sc, ControllerKind::GjmRmrc), {}};
  EXPECT_TRUE(r.run.result.ok) << r.run.result.failure;
  if (r.run.metrics && r.run.metrics->task) r.task = *r.run.metrics->task;
  std::cout << sc.name << " over " << control::nameOf(joint_law)
            << ": ee_error_final = " << r.task.ee_error_final
            << " m, ee_error_max = " << r.task.ee_error_max
            << " m, base_rate_max = " << r.task.base_rate_max << " rad/s\n";
  return r;
}

Scenario ur5Reach() {
  return loadScenarioFile(std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/ur5-reach.toml");
}

// rns over fsmpid on the 7-joint arm (exact model, no disturbance): fsmpid's S starts at 0 and
// its model-based torque keeps it there to the integration's accuracy, so the bus stays still:
// measured 8.5e-12 rad/s (ctc: 9.6e-13), against 0.059 rad/s for plain rmrc on the same reach.
// The bound 1e-10 rad/s is ten times the measured rate and four orders below a turn a star
// tracker would see (1e-6 rad/s); the end effector ends 1.3e-11 m from its target (bound 1e-9 m,
// the integrator's 1e-10 accuracy on a 2 m arm).
TEST(RmrcJointLaw, RnsOverFsmpidKeepsTheBusStillAndReaches) {
  const Reach rns = reach(embeddedScenario("arm7-reach-rns"), ControllerKind::Fsmpid);
  const Reach rmrc = reach(embeddedScenario("arm7-reach"), ControllerKind::Fsmpid);
  EXPECT_LT(rns.task.base_rate_max, 1e-10);
  EXPECT_LT(rns.task.base_rate_max, 1e-8 * rmrc.task.base_rate_max);
  EXPECT_LT(rns.task.ee_error_final, 1e-9);
  EXPECT_LT(rns.task.ee_error_max, 1e-9);
  EXPECT_FALSE(rns.run.verdict.singular_time_s);
}

// rmrc over fsmpid: the end effector ends 2.4e-10 m from its target (bound 1e-8 m), and the bus
// turns as under ctc (0.0585 rad/s both): how the base turns is fixed by the resolved joint
// rates, whichever law tracks them.
TEST(RmrcJointLaw, RmrcOverFsmpidReachesAndTurnsTheBusAsUnderCtc) {
  const Reach fsmpid = reach(embeddedScenario("arm7-reach"), ControllerKind::Fsmpid);
  const Reach ctc = reach(embeddedScenario("arm7-reach"), ControllerKind::Ctc);
  EXPECT_LT(fsmpid.task.ee_error_final, 1e-8);
  EXPECT_GT(fsmpid.task.base_rate_max, 1e-2);
  EXPECT_NEAR(fsmpid.task.base_rate_max, ctc.task.base_rate_max, 1e-6);
}

// The UR5-like arm's 0.3 m reach over fsmpid: 1.8e-11 m from the target at the end (bound 1e-8 m).
// The trace's gains are fsmpid's fuzzy map at the row's (e, de), not ctc's constant 2w.
TEST(RmrcJointLaw, Ur5ReachOverFsmpidWritesFsmpidsGains) {
  const Scenario sc = ur5Reach();
  const Reach r = reach(sc, ControllerKind::Fsmpid);
  EXPECT_LT(r.task.ee_error_final, 1e-8);
  const sim::Trace& tr = r.run.result.trace;
  for (int k = 0; k < 6; ++k) {
    const std::string j = std::to_string(k + 2);
    const control::FuzzyGainScheduler fuzzy(sc.control.fuzzy.ofJoint(k));
    const auto &e = tr.column("e" + j), &de = tr.column("de" + j), &KP = tr.column("Kp" + j);
    for (std::size_t i = 0; i < KP.size(); i += 7)
      ASSERT_NEAR(KP[i], fuzzy.evaluate(e[i], de[i]).KP, 1e-9) << "joint " << j << " row " << i;
  }
  const Reach ctc = reach(sc, ControllerKind::Ctc);
  EXPECT_DOUBLE_EQ(ctc.run.result.trace.column("Kp2").back(), 2 * sc.control.ctc.omega);
}

// smpid (fixed gains) under rns keeps the bus as still: measured 3.5e-12 rad/s.
TEST(RmrcJointLaw, RnsOverSmpidKeepsTheBusStill) {
  const Reach r = reach(embeddedScenario("arm7-reach-rns"), ControllerKind::Smpid);
  EXPECT_LT(r.task.base_rate_max, 1e-10);
  EXPECT_LT(r.task.ee_error_final, 1e-9);
}

const char* kFsmpidReach = R"(name = "r"
controllers = ["gjm-rmrc"]
[initial]
q = [0.3, -0.4]
[control.gjm-rmrc]
joint_law = "fsmpid"
[control.ctc]
omega = 3.0
)";

// The key is read, a [control.ctc] it makes unread is a located warning, and show writes the
// joint law and fsmpid's tables (not ctc's) and reads back the same.
TEST(RmrcJointLaw, TheKeyIsReadWarnedAboutAndShown) {
  const Scenario sc = parseScenario(kFsmpidReach, "r.toml");
  EXPECT_EQ(sc.control.rmrc_joint_law, ControllerKind::Fsmpid);
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_EQ(sc.warnings[0],
            "r.toml:7:1: control.ctc: has no effect: only ctc (also as gjm-rmrc's joint_law) read "
            "it, and none is listed");
  const std::string shown = resolvedScenarioToml(sc);
  EXPECT_NE(shown.find("[control.gjm-rmrc]\njoint_law = \"fsmpid\"\n"), std::string::npos);
  EXPECT_NE(shown.find("[control.fuzzy]"), std::string::npos);
  EXPECT_NE(shown.find("[control.gain_ranges]"), std::string::npos);
  EXPECT_EQ(shown.find("[control.ctc]"), std::string::npos);
  const Scenario back = parseScenario(shown, "shown.toml");
  EXPECT_EQ(back.control.rmrc_joint_law, ControllerKind::Fsmpid);
  EXPECT_EQ(resolvedScenarioToml(back), shown);
}

// The default, ctc, is left unsaid in show (so the files of ctc runs keep their bytes), and its
// [control.ctc] is written as before.
TEST(RmrcJointLaw, TheDefaultCtcIsShownAsBefore) {
  std::string text = kFsmpidReach;
  text.replace(text.find("fsmpid"), 6, "ctc");
  const Scenario sc = parseScenario(text, "r.toml");
  EXPECT_EQ(sc.control.rmrc_joint_law, ControllerKind::Ctc);
  EXPECT_TRUE(sc.warnings.empty());
  const std::string shown = resolvedScenarioToml(sc);
  EXPECT_EQ(shown.find("[control.gjm-rmrc]"), std::string::npos);
  EXPECT_NE(shown.find("[control.ctc]\nomega = 3"), std::string::npos);
  EXPECT_EQ(shown.find("[control.fuzzy]"), std::string::npos);
}

}  // namespace
}  // namespace spacearm::scenario
