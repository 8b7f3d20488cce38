// Joint limits through a scenario: the torque clipped to the effort (exactly what the plant gets),
// the share of time saturated, the angle and rate excesses and the verdict's flags, each against
// the run's own full-rate record; and the located mistakes of the limit keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario/ScenarioError.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::scenario {
namespace {

// One arm link on the Table 4 base, stepped from 0 to 1 rad by ctc (omega = 2 rad/s asks
// I omega^2 ~ 1 N m at the start), `extra` added to [control] and `body` to the link.
std::string oneJoint(const std::string& control, const std::string& body) {
  return R"(
duration = 6.0
output_interval = 0.01
controllers = ["ctc"]
[[system.body]]
mass = 4.0
inertia = 0.4
R = [0.5, 0, 0]
[[system.body]]
mass = 1.0
inertia = 0.1
L = [0.5, 0, 0]
R = [0.5, 0, 0]
)" + body +
         R"(
[[reference]]
joint = 2
kind = "step"
value = 1.0
[control]
)" + control;
}

ControllerRun ctcRun(const std::string& toml) {
  return runController(parseScenario(toml, "limits.toml"), control::ControllerKind::Ctc);
}

double peakAbs(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

TEST(JointLimits, TheTorqueIsClippedToTheEffortAndThePlantGetsTheClippedOne) {
  const double effort = 0.05;
  const ControllerRun r = ctcRun(oneJoint("", "effort = 0.05\n"));
  ASSERT_TRUE(r.result.ok) << r.result.failure;
  const sim::Trace& tr = r.result.full_rate;
  const auto &t = tr.column("t"), &u = tr.column("u2"), &uc = tr.column("uc2"),
             &tau = tr.column("tau2"), &dist = tr.column("dist2");
  EXPECT_GT(peakAbs(uc), 10 * effort);  // the law asks far more than the actuator gives
  EXPECT_EQ(peakAbs(u), effort);
  double saturated = 0;  // the time with |uc| > effort, by the left rectangle rule
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(u[i], std::clamp(uc[i], -effort, effort)) << "t = " << t[i];
    EXPECT_EQ(tau[i], u[i] + dist[i]) << "t = " << t[i];  // the plant's torque is the clipped one
    if (i + 1 < t.size() && std::abs(uc[i]) > effort) saturated += t[i + 1] - t[i];
  }
  const double share = saturated / (t.back() - t.front());
  ASSERT_TRUE(r.metrics && r.metrics->joints[0].saturated_share);
  EXPECT_GT(share, 0.2);
  EXPECT_NEAR(*r.metrics->joints[0].saturated_share, share, 2e-3);
  EXPECT_EQ(r.metrics->joints[0].peak_torque, effort);  // the torque metrics read the applied u
  EXPECT_EQ(r.verdict.torque_saturated, std::optional<bool>(true));
  EXPECT_FALSE(r.verdict.limit_exceeded.has_value());  // no angle or rate limit
  // The torques are internal: from rest, the angular momentum stays zero under clipped torques.
  for (const char* c : {"L_x", "L_y", "L_z"}) EXPECT_LT(peakAbs(tr.column(c)), 1e-9) << c;
}

TEST(JointLimits, SampledControlHoldsTheClippedTorque) {
  const double effort = 0.05;
  const ControllerRun r = ctcRun(oneJoint("mode = \"sampled\"\nrate = 50.0\n", "effort = 0.05\n"));
  ASSERT_TRUE(r.result.ok) << r.result.failure;
  const sim::Trace& tr = r.result.full_rate;
  const auto &t = tr.column("t"), &u = tr.column("u2"), &uc = tr.column("uc2");
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_EQ(u[i], std::clamp(uc[i], -effort, effort)) << "t = " << t[i];
  // Inside a sample period (0.02 s) the applied torque does not change.
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double a = std::floor(t[i] * 50 + 1e-9), b = std::floor(t[i + 1] * 50 - 1e-9);
    if (a == b) {
      EXPECT_EQ(u[i], u[i + 1]) << "t = " << t[i];
    }
  }
  EXPECT_EQ(r.verdict.torque_saturated, std::optional<bool>(true));
}

// z_S = S - K_D de - K_P e (the law's integral term, Eq. 14), row by row.
std::vector<double> integralTerm(const sim::Trace& tr) {
  const auto &S = tr.column("S2"), &e = tr.column("e2"), &de = tr.column("de2"),
             &kp = tr.column("Kp2"), &kd = tr.column("Kd2");
  std::vector<double> z(S.size());
  for (std::size_t i = 0; i < S.size(); ++i) z[i] = S[i] - kd[i] * de[i] - kp[i] * e[i];
  return z;
}

// Clamping: while the commanded torque is 5 % or more past the effort, the integral term does
// not move (the hold fades in over those 5 %);
// without it, it winds up over the same interval, and the overshoot after shows the difference.
TEST(JointLimits, AntiWindupClampHoldsTheIntegralWhileSaturated) {
  // At RK-Merson 1e-12 (an accuracy given keeps it), so that a held z moves by rounding only.
  const std::string accurate = "[integrator]\naccuracy = 1e-12\n";
  const ControllerRun free = ctcRun(oneJoint(accurate, "effort = 0.05\n"));
  const ControllerRun clamped =
      ctcRun(oneJoint("anti_windup = \"clamp\"\n" + accurate, "effort = 0.05\n"));
  ASSERT_TRUE(free.result.ok && clamped.result.ok) << clamped.result.failure;
  double moved_free = 0, moved_clamped = 0;
  int saturated_steps = 0;
  for (const ControllerRun* r : {&free, &clamped}) {
    const sim::Trace& tr = r->result.full_rate;
    const auto& uc = tr.column("uc2");
    const std::vector<double> z = integralTerm(tr);
    for (std::size_t i = 0; i + 1 < z.size(); ++i)
      if (std::abs(uc[i]) > 1.05 * 0.05 && std::abs(uc[i + 1]) > 1.05 * 0.05) {
        (r == &free ? moved_free : moved_clamped) += std::abs(z[i + 1] - z[i]);
        if (r == &clamped) ++saturated_steps;
      }
  }
  ASSERT_GT(saturated_steps, 10);
  EXPECT_LT(moved_clamped, 1e-9);
  EXPECT_GT(moved_free, 1e-2);
  EXPECT_LT(clamped.metrics->joints[0].overshoot_pct, free.metrics->joints[0].overshoot_pct);
  const Scenario sc =
      parseScenario(oneJoint("anti_windup = \"clamp\"\n", "effort = 0.05\n"), "clamp.toml");
  EXPECT_TRUE(sc.anti_windup);
  const std::string text = resolvedScenarioToml(sc);
  EXPECT_NE(text.find("anti_windup = \"clamp\""), std::string::npos) << text;
  EXPECT_TRUE(parseScenario(text, "back.toml").anti_windup);
}

TEST(JointLimits, SaturateOffOnlyChecksTheLimit) {
  const ControllerRun r = ctcRun(oneJoint("saturate = false\ntorque_limit = 0.05\n", ""));
  ASSERT_TRUE(r.result.ok) << r.result.failure;
  const sim::Trace& tr = r.result.full_rate;
  EXPECT_LT(tr.indexOf("uc2"), 0);  // nothing clipped: u is the commanded torque
  EXPECT_GT(peakAbs(tr.column("u2")), 0.5);
  EXPECT_EQ(r.verdict.torque_saturated, std::optional<bool>(true));
  ASSERT_TRUE(r.metrics->joints[0].saturated_share);
  EXPECT_GT(*r.metrics->joints[0].saturated_share, 0.0);
}

TEST(JointLimits, WithoutLimitsNothingChanges) {
  const ControllerRun r = ctcRun(oneJoint("", ""));
  ASSERT_TRUE(r.result.ok);
  EXPECT_LT(r.result.full_rate.indexOf("uc2"), 0);
  EXPECT_FALSE(r.metrics->has_limits);
  EXPECT_FALSE(r.metrics->joints[0].saturated_share.has_value());
  EXPECT_FALSE(r.verdict.torque_saturated.has_value());
  EXPECT_FALSE(r.verdict.limit_exceeded.has_value());
}

TEST(JointLimits, AngleAndRateExcessesAreTheTracesLargest) {
  // The step from 0 to 1 rad starts 0.5 rad below `lower`, passes `upper` and the rate limit.
  const ControllerRun r = ctcRun(oneJoint("", "lower = 0.5\nupper = 0.8\nvelocity = 0.2\n"));
  ASSERT_TRUE(r.result.ok);
  const sim::Trace& tr = r.result.full_rate;
  const auto &q = tr.column("q2"), &dq = tr.column("dq2");
  const sim::JointMetrics& jm = r.metrics->joints[0];
  ASSERT_TRUE(jm.lower_excess && jm.upper_excess && jm.velocity_excess);
  EXPECT_EQ(*jm.lower_excess, 0.5 - *std::min_element(q.begin(), q.end()));
  EXPECT_DOUBLE_EQ(*jm.lower_excess, 0.5);  // it starts at 0
  EXPECT_EQ(*jm.upper_excess, *std::max_element(q.begin(), q.end()) - 0.8);
  EXPECT_GT(*jm.upper_excess, 0.15);  // ctc settles at 1 rad
  EXPECT_EQ(*jm.velocity_excess, peakAbs(dq) - 0.2);
  EXPECT_FALSE(jm.saturated_share.has_value());  // no effort limit
  EXPECT_EQ(r.verdict.limit_exceeded, std::optional<bool>(true));
  EXPECT_FALSE(r.verdict.torque_saturated.has_value());
  EXPECT_NE(sim::verdictSummary(r.verdict).find("limits exceeded"), std::string::npos);
  // Checked, not enforced: the joint goes past its upper limit to its reference.
  EXPECT_NEAR(q.back(), 1.0, 0.02);
}

TEST(JointLimits, WithinItsLimitsAJointIsNotFlagged) {
  const ControllerRun r = ctcRun(oneJoint("torque_limit = 100.0\n", "lower = -1\nupper = 2\n"));
  ASSERT_TRUE(r.result.ok);
  EXPECT_EQ(r.verdict.torque_saturated, std::optional<bool>(false));
  EXPECT_EQ(r.verdict.limit_exceeded, std::optional<bool>(false));
  EXPECT_EQ(*r.metrics->joints[0].saturated_share, 0.0);
  EXPECT_EQ(*r.metrics->joints[0].upper_excess, 0.0);
  // A limit the torque never reaches leaves the run as it is without one.
  const ControllerRun plain = ctcRun(oneJoint("", ""));
  EXPECT_EQ(r.result.full_rate.column("q2"), plain.result.full_rate.column("q2"));
}

const char* kTwoJoints = R"(
controllers = ["pid"]
[[system.body]]
[[system.body]]
joint_name = "shoulder"
R = [0.5, 0, 0]
effort = 7.0
[[system.body]]
joint_name = "elbow"
R = [0.5, 0, 0]
[control]
)";

TEST(JointLimits, TorqueLimitIsOneNumberAListOrATableByJointAndOverridesTheEffort) {
  auto limits = [](const std::string& control) {
    return jointLimits(parseScenario(std::string(kTwoJoints) + control, "two.toml"));
  };
  std::vector<model::JointLimits> l = limits("");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].effort, std::optional<double>(7.0));
  EXPECT_FALSE(l[1].effort.has_value());
  l = limits("torque_limit = 3.0\n");
  EXPECT_EQ(l[0].effort, std::optional<double>(3.0));
  EXPECT_EQ(l[1].effort, std::optional<double>(3.0));
  l = limits("torque_limit = [1.0, 2.0]\n");
  EXPECT_EQ(l[1].effort, std::optional<double>(2.0));
  l = limits("torque_limit = { elbow = 4.0 }\n");
  EXPECT_EQ(l[0].effort, std::optional<double>(7.0));
  EXPECT_EQ(l[1].effort, std::optional<double>(4.0));
  l = limits("torque_limit = { 2 = 5.0 }\n");
  EXPECT_EQ(l[0].effort, std::optional<double>(5.0));
  EXPECT_FALSE(l[1].effort.has_value());
  EXPECT_TRUE(parseScenario(std::string(kTwoJoints) + "saturate = true\n", "s.toml").saturate);
}

// The resolved file (a case folder's scenario.toml, `show`) says the limits, and reads back.
TEST(JointLimits, TheResolvedFileReadsBackWithTheLimits) {
  const Scenario sc = parseScenario(
      std::string(kTwoJoints) + "saturate = false\ntorque_limit = { elbow = 4.0 }\n", "two.toml");
  const std::string text = resolvedScenarioToml(sc);
  EXPECT_NE(text.find("torque_limit = { 3 = 4.0 }"), std::string::npos) << text;
  const Scenario back = parseScenario(text, "back.toml");
  EXPECT_FALSE(back.saturate);
  EXPECT_EQ(resolvedScenarioToml(back), text);
  const std::vector<model::JointLimits> l = jointLimits(back);
  EXPECT_EQ(l[0].effort, std::optional<double>(7.0));
  EXPECT_EQ(l[1].effort, std::optional<double>(4.0));
}

void expectError(const std::string& toml, const std::string& what) {
  try {
    parseScenario(toml, "bad.toml");
    ADD_FAILURE() << "no error for " << toml;
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(JointLimits, MistakesAreLocated) {
  const std::string two = kTwoJoints;
  expectError(two + "torque_limit = -1.0\n", "bad.toml:12:16: control.torque_limit: must be in (0");
  expectError(two + "torque_limit = [1.0]\n", "control.torque_limit: must have 2 entries");
  expectError(two + "torque_limit = { wrist = 1.0 }\n",
              "control.torque_limit.wrist: is not a joint: give an active joint's number, 2 to 3, "
              "or a name: shoulder (2), elbow (3)");
  expectError(two + "torque_limit = { 4 = 1.0 }\n", "control.torque_limit.4: is not a joint");
  expectError(two + "torque_limit = { 3 = 1.0, elbow = 2.0 }\n",
              "control.torque_limit.elbow: gives joint 3's limit a second time");
  expectError("[[system.body]]\n[[system.body]]\nlower = 1.0\nupper = 0.5\n",
              "system.body[1].upper: must be at least `lower` (1 rad)");
  expectError("[[system.body]]\n[[system.body]]\nvelocity = 0\n",
              "system.body[1].velocity: must be in (0");
  expectError("[[system.body]]\neffort = 1.0\n[[system.body]]\n", "system.body[0]");
  expectError(two + "anti_windup = \"back-calculation\"\n",
              "control.anti_windup: must be \"none\" or \"clamp\"");
  expectError(two + "saturate = false\nanti_windup = \"clamp\"\n",
              "control.anti_windup: \"clamp\" holds an integral while its torque is clipped");
}

}  // namespace
}  // namespace spacearm::scenario
