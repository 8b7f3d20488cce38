// The variables tune searches for each law: names by joint, boxes, and a point written into a
// scenario, checked against the law's own gains computed from the scenario by hand.
#include "tune/TuneSpace.h"

#include <gtest/gtest.h>

#include "scenario/ScenarioLoader.h"

namespace spacearm::tune {
namespace {

using control::ControllerKind;

// Two named joints with ranges of their own for joint 3.
scenario::Scenario twoJoints() {
  return scenario::parseScenario(R"(
controllers = ["fsmpid", "pid", "ctc"]
[[system.body]]
mass = 4.0
inertia = 0.4
R = [0.5, 0, 0]
[[system.body]]
joint_name = "shoulder"
mass = 1.0
inertia = 0.1
L = [0.5, 0, 0]
R = [0.5, 0, 0]
[[system.body]]
mass = 1.0
inertia = 0.1
L = [0.5, 0, 0]
R = [0.5, 0, 0]
[control.gain_ranges]
KP_min = [4.0, 8.0]
KP_max = [12.0, 16.0]
KD_min = 2.0
KD_max = 6.0
[control.pid]
KPN = [0.25, 0.75]
[control.ctc]
omega = [3.0, 6.0]
)",
                                 "two.toml");
}

std::vector<std::string> names(const std::vector<TuneVariable>& v) {
  std::vector<std::string> n;
  for (const auto& x : v) n.push_back(x.name);
  return n;
}

TEST(TuneSpace, PerJointVariablesAreNamedByTheJointsNameOrNumber) {
  const scenario::Scenario sc = twoJoints();
  TuneSpaceSettings s;
  s.controller = ControllerKind::Pid;
  s.per_joint = true;
  EXPECT_EQ(names(tuneVariables(sc, s)),
            (std::vector<std::string>{"KPN[shoulder]", "KDN[shoulder]", "alpha[shoulder]", "KPN[3]",
                                      "KDN[3]", "alpha[3]"}));
  EXPECT_EQ(ownPoint(sc, s),
            (std::vector<double>{0.25, 0.5, 3.0, 0.75, 0.5, 3.0}));  // pid's alpha 3
  s.per_joint = false;
  EXPECT_EQ(names(tuneVariables(sc, s)), (std::vector<std::string>{"KPN", "KDN", "alpha"}));
}

TEST(TuneSpace, CtcsOmegaIsLogarithmicAroundTheScenariosOwn) {
  const scenario::Scenario sc = twoJoints();
  TuneSpaceSettings s;
  s.controller = ControllerKind::Ctc;
  s.per_joint = true;
  const std::vector<TuneVariable> v = tuneVariables(sc, s);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v[0].logarithmic);
  EXPECT_DOUBLE_EQ(v[0].lower, 0.3);
  EXPECT_DOUBLE_EQ(v[1].upper, 60.0);
  scenario::Scenario tuned = sc;
  applyPoint(tuned, s, {2.0, 7.0});
  EXPECT_EQ(tuned.control.ctc.joint_omega, (std::vector<double>{2.0, 7.0}));
  s.per_joint = false;
  applyPoint(tuned, s, {5.0});
  EXPECT_TRUE(tuned.control.ctc.joint_omega.empty());
  EXPECT_EQ(tuned.control.ctc.omega, 5.0);
}

// K_P of joint k = (KP_min,k + (KP_max,k - KP_min,k) K'_p) times the factor: with K'_p from the
// scheduler unchanged, scaling both ends scales K_P by the factor.
TEST(TuneSpace, FsmpidsFactorsScaleEachJointsOwnRanges) {
  const scenario::Scenario sc = twoJoints();
  TuneSpaceSettings s;
  s.controller = ControllerKind::Fsmpid;
  EXPECT_EQ(names(tuneVariables(sc, s)), (std::vector<std::string>{"KP_scale", "KD_scale"}));
  EXPECT_EQ(ownPoint(sc, s), (std::vector<double>{1.0, 1.0}));
  scenario::Scenario tuned = sc;
  applyPoint(tuned, s, {2.0, 0.5});
  const auto& r = tuned.control.fuzzy.joint_ranges;
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].KP_min, 8.0);
  EXPECT_EQ(r[0].KP_max, 24.0);
  EXPECT_EQ(r[1].KP_min, 16.0);
  EXPECT_EQ(r[1].KP_max, 32.0);
  EXPECT_EQ(r[1].KD_min, 1.0);
  EXPECT_EQ(r[1].KD_max, 3.0);
}

// The scenario's own point written back gives every joint the gains it had, except where one
// value for all replaces the per-joint ones the scenario gave (pid's K'_p, ctc's w here: the
// shared values, 0.75 and 4.5, are those the scenario did not give).
TEST(TuneSpace, TheOwnPointWrittenBackChangesNoGain) {
  const scenario::Scenario sc = twoJoints();
  const auto w = [](const scenario::Scenario& x, int j) {
    return x.control.ctc.joint_omega.empty() ? x.control.ctc.omega : x.control.ctc.joint_omega[j];
  };
  for (ControllerKind k :
       {ControllerKind::Pid, ControllerKind::Smpid, ControllerKind::Ctc, ControllerKind::Fsmpid})
    for (bool per_joint : {false, true}) {
      TuneSpaceSettings s;
      s.controller = k;
      s.per_joint = per_joint;
      scenario::Scenario back = sc;
      applyPoint(back, s, ownPoint(sc, s));
      const bool replaced = !per_joint && (k == ControllerKind::Pid || k == ControllerKind::Ctc);
      for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(sc.control.pid.gains.gains(j).KP == back.control.pid.gains.gains(j).KP,
                  !(replaced && k == ControllerKind::Pid && j == 0))
            << control::nameOf(k) << " " << per_joint << " " << j;
        EXPECT_EQ(sc.control.smpid.gains(j).KI, back.control.smpid.gains(j).KI);
        EXPECT_EQ(sc.control.fuzzy.ofJoint(j).ranges.KP_max,
                  back.control.fuzzy.ofJoint(j).ranges.KP_max);
        EXPECT_EQ(w(sc, j) == w(back, j), !(replaced && k == ControllerKind::Ctc))
            << control::nameOf(k) << " " << per_joint << " " << j;
      }
    }
}

TEST(TuneSpace, OpenLoopHasNothingToSearch) {
  TuneSpaceSettings s;
  s.controller = ControllerKind::OpenLoop;
  EXPECT_THROW(tuneVariables(twoJoints(), s), std::invalid_argument);
  EXPECT_EQ(tunableList(), "fsmpid, smpid, pid, ctc or fsmpid-literal");
}

}  // namespace
}  // namespace spacearm::tune
