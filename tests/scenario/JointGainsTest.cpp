// Gains per joint in [control] (a number, an array, a table by joint), their located mistakes,
// and gain_scale = "inertia" against a hand computation and on the SSRMS-like arm.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/ScenarioError.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

const std::string kArms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";
const std::string kFile = kArms + "case.toml";  // urdf = "..." is relative to it

// The UR5 on its bus (6 named joints) under pid and ctc; `control` is the [control] table's body.
std::string ur5(const std::string& control) {
  return "controllers = [\"pid\", \"smpid\", \"ctc\"]\nduration = 1.0\n"
         "[system]\nurdf = \"ur5-on-bus.urdf\"\n"
         "[initial]\nq = [0.0, -1.2, 1.0, -1.2, -1.57, 0.0]\n" +
         control;  // line 7 on
}

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, kFile);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(JointGains, ANumberIsForEveryJoint) {
  const Scenario sc = parseScenario(ur5("[control.pid]\nKPN = 0.6\n"), kFile);
  EXPECT_EQ(sc.control.pid.gains.normalized.KPN, 0.6);
  EXPECT_TRUE(sc.control.pid.gains.joint_normalized.empty());
}

TEST(JointGains, AnArrayIsOnePerJointInOrder) {
  const Scenario sc =
      parseScenario(ur5("[control.pid]\nKPN = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\nalpha = 2.5\n"
                        "[control.ctc]\nomega = [1, 2, 3, 4, 5, 6]\n"),
                    kFile);
  const auto& g = sc.control.pid.gains;
  ASSERT_EQ(g.joint_normalized.size(), 6u);
  EXPECT_EQ(g.joint_normalized[3].KPN, 0.4);
  EXPECT_EQ(g.joint_normalized[3].KDN, 0.5);    // pid's default, for every joint
  EXPECT_EQ(g.joint_normalized[5].alpha, 2.5);  // the number given for all
  EXPECT_EQ(sc.control.ctc.joint_omega, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(JointGains, ATableNamesJointsByNameOrNumberTheOthersKeepTheValueForAll) {
  const Scenario sc =
      parseScenario(ur5("[control]\nk1 = { elbow_joint = 3.0, \"7\" = 0.5 }\n"
                        "[control.gain_ranges]\nKP_max = { shoulder_lift_joint = 40 }\n"),
                    kFile);
  EXPECT_EQ(sc.control.sliding_mode.joint_k1, (std::vector<double>{1, 1, 3, 1, 1, 0.5}));
  const auto& r = sc.control.fuzzy.joint_ranges;
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r[1].KP_max, 40.0);
  EXPECT_EQ(r[0].KP_max, 12.0);
  EXPECT_EQ(r[1].KD_min, 2.0);
  EXPECT_EQ(sc.control.pid.gains.joint_ranges[1].KP_max, 40.0);  // gain_ranges is shared
}

TEST(JointGains, AWrongLengthIsLocatedAndNamesTheJoints) {
  const std::string m = errorOf(ur5("[control.pid]\nKDN = [0.1, 0.2]\n"));
  EXPECT_NE(m.find(kFile + ":8:7:"), std::string::npos) << m;
  EXPECT_NE(m.find("control.pid.KDN"), std::string::npos) << m;
  EXPECT_NE(m.find("one number per active joint, 6"), std::string::npos) << m;
  EXPECT_NE(m.find("shoulder_pan_joint (2)"), std::string::npos) << m;
}

TEST(JointGains, AWrongTypeAnOutOfRangeEntryAndAnUnknownJointAreLocated) {
  std::string m = errorOf(ur5("[control.pid]\nKPN = \"high\"\n"));
  EXPECT_NE(m.find(kFile + ":8:"), std::string::npos) << m;
  EXPECT_NE(m.find("control.pid.KPN"), std::string::npos) << m;
  m = errorOf(ur5("[control.pid]\nKPN = [0.1, 0.2, 1.5, 0.4, 0.5, 0.6]\n"));
  EXPECT_NE(m.find(kFile + ":8:"), std::string::npos) << m;
  EXPECT_NE(m.find("control.pid.KPN[2]"), std::string::npos) << m;
  m = errorOf(ur5("[control.ctc]\nomega = { elbow = 2.0 }\n"));
  EXPECT_NE(m.find(kFile + ":8:11:"), std::string::npos) << m;
  EXPECT_NE(m.find("control.ctc.omega.elbow"), std::string::npos) << m;
  EXPECT_NE(m.find("is not an active joint"), std::string::npos) << m;
  m = errorOf(ur5("[control.gain_ranges]\nKP_min = [1, 1, 1, 20, 1, 1]\n"));
  EXPECT_NE(m.find("must not be below KP_min"), std::string::npos) << m;
}

TEST(JointGains, ShowWritesPerJointValuesThatReadBackTheSame) {
  const Scenario sc =
      parseScenario(ur5("[control]\ndelta = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\n"
                        "[control.pid]\nKPN = { wrist_1_joint = 0.9 }\nscale = 2.0\n"),
                    kFile);
  const std::string toml = resolvedScenarioToml(sc);
  EXPECT_NE(toml.find("delta = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"), std::string::npos) << toml;
  EXPECT_NE(toml.find("KPN = [0.75, 0.75, 0.75, 0.9, 0.75, 0.75]"), std::string::npos) << toml;
  EXPECT_NE(toml.find("scale = [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]"), std::string::npos) << toml;
  EXPECT_EQ(resolvedScenarioToml(parseScenario(toml, kFile)), toml);
}

// A planar 2-link arm (axes z) on a base so heavy that M* is the fixed-base inertia matrix:
// m1 = 2, I1 = 0.2, l1 = 1, lc1 = 0.5; m2 = 1, I2 = 0.1, lc2 = 0.4; q = (0, 0.5).
//   M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2) = 1.96 + 0.8 cos 0.5
//   M22 = I2 + m2 lc2^2 = 0.26
// The paper's arm (Table 4) at q = 0: max M*_jj = M*_22 = 0.255 kg m^2 (docs/readings.md).
TEST(JointGains, InertiaScaleIsTheRatioOfEachJointsInertiaToThePapersArm) {
  const std::string text =
      "controllers = [\"pid\", \"fsmpid\"]\n"
      "[[system.body]]\nmass = 1e9\ninertia = 1e9\nR = [0.5, 0, 0]\n"
      "[[system.body]]\nmass = 2.0\ninertia = 0.2\nL = [0.5, 0, 0]\nR = [0.5, 0, 0]\n"
      "axis = [0, 0, 1]\n"
      "[[system.body]]\nmass = 1.0\ninertia = 0.1\nL = [0.4, 0, 0]\nR = [0.4, 0, 0]\n"
      "axis = [0, 0, 1]\n"
      "[initial]\nq = [0.0, 0.5]\n"
      "[control]\nk2 = 0.2\ngain_scale = \"inertia\"\n";
  const Scenario sc = parseScenario(text, kFile);
  ASSERT_TRUE(sc.gain_scale);
  const GainScale& s = *sc.gain_scale;
  const double M11 = 1.96 + 0.8 * std::cos(0.5), M22 = 0.26;
  EXPECT_NEAR(s.inertia[0], M11, 1e-6 * M11);
  EXPECT_NEAR(s.inertia[1], M22, 1e-6 * M22);
  EXPECT_NEAR(s.paper_inertia, 0.255, 5e-4);
  EXPECT_NEAR(s.factor[0], M11 / s.paper_inertia, 1e-6 * s.factor[0]);
  EXPECT_NEAR(s.factor[1], M22 / s.paper_inertia, 1e-6 * s.factor[1]);
  // Applied to what acts as a torque: pid's gains and k1, k2; the ranges are kept.
  EXPECT_EQ(sc.control.pid.gains.joint_scale, s.factor);
  EXPECT_DOUBLE_EQ(sc.control.sliding_mode.joint_k1[1], 1.0 * s.factor[1]);
  EXPECT_DOUBLE_EQ(sc.control.sliding_mode.joint_k2[0], 0.2 * s.factor[0]);
  EXPECT_EQ(sc.control.fuzzy.ranges.KP_max, 12.0);
  EXPECT_TRUE(sc.control.fuzzy.joint_ranges.empty());
  const control::JointGains g = sc.control.pid.gains.gains(0);
  EXPECT_NEAR(g.KP, 10 * s.factor[0], 1e-9 * g.KP);  // pid's default K_P = 10 on the paper's arm
  // Written out as the numbers chosen (a comment says where they came from), read back the same.
  const std::string toml = resolvedScenarioToml(sc);
  EXPECT_NE(toml.find("# gain_scale = \"inertia\""), std::string::npos) << toml;
  EXPECT_EQ(toml.find("\ngain_scale"), std::string::npos) << toml;
  std::string without_comment = toml;
  const std::size_t from = toml.find("# gain_scale"), to = toml.find("\n\n", from);
  without_comment.erase(from, to + 1 - from);
  EXPECT_EQ(resolvedScenarioToml(parseScenario(toml, kFile)), without_comment);
  const std::string m = errorOf("controllers = [\"pid\"]\n[control]\ngain_scale = \"mass\"\n");
  EXPECT_NE(m.find(kFile + ":3:14:"), std::string::npos) << m;
  EXPECT_NE(m.find("\"none\" or \"inertia\""), std::string::npos) << m;
}

// The 7-joint 17 m arm on its 6 t bus: pid with its default gains diverges there (tests/arms);
// with gain_scale = "inertia" and its 1.5 kN m efforts enforced with anti_windup = "clamp",
// every law settles with no gain tuned by hand, each clipped on the way (without the clamp,
// fsmpid and ctc wind up and diverge: docs/metrics.md).
TEST(JointGains, TheSsrmsLikeStepSettlesUnderEveryLawWithTheInertiaScaleAndClamping) {
  const Scenario sc = loadScenarioFile(kArms + "ssrms-step-scaled.toml");
  ASSERT_TRUE(sc.saturate && sc.anti_windup);
  for (const auto kind : {control::ControllerKind::Fsmpid, control::ControllerKind::Pid,
                          control::ControllerKind::Smpid, control::ControllerKind::Ctc}) {
    const ControllerRun run = runController(sc, kind);
    ASSERT_TRUE(run.result.ok) << run.result.failure;
    EXPECT_EQ(run.verdict.verdict, sim::Verdict::Settled) << control::nameOf(kind);
    ASSERT_TRUE(run.verdict.settling_time_s);
    EXPECT_LT(*run.verdict.settling_time_s, 10.0) << control::nameOf(kind);
    EXPECT_EQ(run.verdict.torque_saturated, std::optional<bool>(true)) << control::nameOf(kind);
  }
}

}  // namespace
}  // namespace spacearm::scenario
