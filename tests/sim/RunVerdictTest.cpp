// The run verdict against closed loops whose behaviour is known without the verdict's code: a
// PID on one joint of inertia J, stable or not by Routh-Hurwitz, with its step response in closed
// form; the paper's step case; an open-loop run.
#include "sim/RunVerdict.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/ClosedLoopTrace.h"
#include "sim/Simulation.h"

namespace spacearm::sim {
namespace {

// A closed-loop trace of joint 2 from its q, dq and the step reference 0 -> 1 at t = 0.
struct JointTrace {
  Trace trace;
  explicit JointTrace() {
    std::vector<std::string> c = traceColumns(1);
    for (const std::string& x : closedLoopColumns(1)) c.push_back(x);
    trace = Trace(c);
  }
  void add(double t, double q, double dq, double u) {
    std::vector<double> row(trace.columns().size(), 0.0);
    auto set = [&](const char* name, double v) { row[trace.indexOf(name)] = v; };
    set("t", t);
    set("q2", q);
    set("dq2", dq);
    set("qd2", 1.0);
    set("e2", 1.0 - q);
    set("de2", -dq);
    set("u2", u);
    set("base_qw", 1.0);
    trace.appendRow(row);
  }
};

MetricsContext stepContext() {
  MetricsContext cx;
  cx.references = {control::StepReference{1.0, 0.0, 0.0}};
  return cx;
}

RunVerdict judge(const Trace& tr) {
  const MetricsContext cx = stepContext();
  return judgeRun(true, "", tr, computeRunMetrics(tr, cx), cx);
}

// J q'' = -K_D dq + K_P e + K_I int e with e = 1 - q (the derivative acts on -q: a step is not
// differentiated), by RK4 at 1 ms.
Trace pidLoop(double J, double KD, double KP, double KI, double duration) {
  JointTrace out;
  double z = 0, q = 0, dq = 0;
  const double h = 1e-3;
  auto accel = [&](double zz, double qq, double dd) {
    return (-KD * dd + KP * (1 - qq) + KI * zz) / J;
  };
  const long n = std::lround(duration / h);
  for (long i = 0; i <= n; ++i) {
    out.add(i * h, q, dq, -KD * dq + KP * (1 - q) + KI * z);
    const double k1z = 1 - q, k1q = dq, k1d = accel(z, q, dq);
    const double k2z = 1 - (q + h / 2 * k1q), k2q = dq + h / 2 * k1d,
                 k2d = accel(z + h / 2 * k1z, q + h / 2 * k1q, dq + h / 2 * k1d);
    const double k3z = 1 - (q + h / 2 * k2q), k3q = dq + h / 2 * k2d,
                 k3d = accel(z + h / 2 * k2z, q + h / 2 * k2q, dq + h / 2 * k2d);
    const double k4z = 1 - (q + h * k3q), k4q = dq + h * k3d,
                 k4d = accel(z + h * k3z, q + h * k3q, dq + h * k3d);
    z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    dq += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
  }
  return out.trace;
}

// J = 1, K_D = K_P = 3, K_I = 1: the poles (s + 1)^3, and q/r = (3s + 1)/(s + 1)^3, whose step
// response is q = 1 - e^-t (1 + t - t^2) by partial fractions. Its error leaves the 2 % band
// last where e^-t (t^2 - t - 1) = 0.02 on its falling side (bisection on the closed form).
TEST(RunVerdict, AStableLoopIsSettledWhereItsClosedFormLastLeavesTheBand) {
  JointTrace exact;
  for (long i = 0; i <= 20000; ++i) {
    const double t = i * 1e-3, g = std::exp(-t);
    exact.add(t, 1 - g * (1 + t - t * t), g * (3 * t - t * t), 0);
  }
  double lo = 4, hi = 10;  // e^-t (t^2 - t - 1) falls through 0.02 once here
  for (int k = 0; k < 100; ++k) {
    const double mid = (lo + hi) / 2;
    (std::exp(-mid) * (mid * mid - mid - 1) > 0.02 ? lo : hi) = mid;
  }
  const RunVerdict v = judge(exact.trace);
  EXPECT_EQ(v.verdict, Verdict::Settled);
  ASSERT_TRUE(v.settling_time_s);
  // Linear interpolation between rows 1 ms apart: off by far less than a row.
  EXPECT_NEAR(*v.settling_time_s, lo, 1e-5);
  EXPECT_TRUE(v.reasons.empty());
  EXPECT_EQ(verdictText(v.verdict), "settled");
  EXPECT_EQ(verdictSummary(v), "settled at 7.89 s");  // 3 significant digits
  // The same loop integrated: the same verdict.
  const RunVerdict integrated = judge(pidLoop(1, 3, 3, 1, 20));
  EXPECT_EQ(integrated.verdict, Verdict::Settled);
  EXPECT_NEAR(*integrated.settling_time_s, lo, 1e-4);
  // Cut before the band is reached for good: bounded, but not settled.
  const RunVerdict cut = judge(pidLoop(1, 3, 3, 1, 3));
  EXPECT_EQ(cut.verdict, Verdict::NotSettled);
  EXPECT_FALSE(cut.settling_time_s);
  ASSERT_EQ(cut.reasons.size(), 1u);
  EXPECT_NE(cut.reasons[0].find("joint 2"), std::string::npos);
}

// J = 1, K_D = K_P = 1, K_I = 2: K_D K_P = 1 < J K_I = 2, so by Routh-Hurwitz s^3 + s^2 + s + 2
// has roots in the right half plane (a pair at 0.177 +- 1.2i): the error grows as e^(0.177 t).
TEST(RunVerdict, APidBelowTheRouthHurwitzConditionIsDiverging) {
  const Trace tr = pidLoop(1, 1, 1, 2, 60);
  const RunVerdict v = judge(tr);
  EXPECT_EQ(v.verdict, Verdict::Diverging);
  ASSERT_FALSE(v.reasons.empty());
  // The bound: 3 x the move of 1 rad, at least pi.
  EXPECT_NE(v.reasons[0].find("past 3.14 rad"), std::string::npos) << v.reasons[0];
  EXPECT_EQ(verdictKey(v.verdict), "diverging");
  // Just above the condition (K_I = 0.9 < 1): stable, so not diverging.
  EXPECT_NE(judge(pidLoop(1, 1, 1, 0.9, 60)).verdict, Verdict::Diverging);
}

TEST(RunVerdict, AFailedRunIsFailedAndLimitsAreFlaggedWhenKnown) {
  const Trace tr = pidLoop(1, 3, 3, 1, 20);
  const MetricsContext cx = stepContext();
  const RunVerdict failed = judgeRun(false, "the integrator gave up", tr, std::nullopt, cx);
  EXPECT_EQ(failed.verdict, Verdict::Failed);
  EXPECT_EQ(failed.reasons.front(), "the integrator gave up");
  // No limits: the flags are unknown, not false.
  const RunVerdict plain = judge(tr);
  EXPECT_FALSE(plain.torque_saturated.has_value());
  EXPECT_FALSE(plain.limit_exceeded.has_value());
  // The first torque is K_P e = 3 N m, and q overshoots 1 (q = 1 + e^-t (t^2 - t - 1) > 1 past
  // the golden ratio).
  JointLimits tight;
  tight.effort = 2.5;
  tight.upper = 1.0;
  const RunVerdict flagged = judgeRun(true, "", tr, computeRunMetrics(tr, cx), cx, {tight});
  EXPECT_EQ(flagged.verdict, Verdict::Settled);
  EXPECT_EQ(flagged.torque_saturated, std::optional<bool>(true));
  EXPECT_EQ(flagged.limit_exceeded, std::optional<bool>(true));
  JointLimits loose;
  loose.effort = 3.5;
  loose.lower = -1;
  loose.upper = 1.3;  // q peaks at 1 + 5 e^-3 = 1.249 (t = 3)
  const RunVerdict clear = judgeRun(true, "", tr, computeRunMetrics(tr, cx), cx, {loose});
  EXPECT_EQ(clear.torque_saturated, std::optional<bool>(false));
  EXPECT_EQ(clear.limit_exceeded, std::optional<bool>(false));
}

// Every joint held, a disturbance at t = 1: the error 0.1 e^-(t - 1) is back under 1e-3 rad at
// t - 1 = ln 100; held off at 0.1 rad, it never is.
TEST(RunVerdict, AHeldJointIsSettledWhenItRecoversFromTheDisturbance) {
  MetricsContext cx;
  cx.references = {control::StepReference{1.0, 0.0, 1.0}};  // value = initial: no edge
  cx.disturbance_onset = 1.0;
  JointTrace back, off;
  for (long i = 0; i <= 10000; ++i) {
    const double t = i * 1e-3, g = t < 1 ? 0 : 0.1 * std::exp(-(t - 1));
    back.add(t, 1 - g, t < 1 ? 0 : g, 0);
    off.add(t, t < 1 ? 1 : 0.9, 0, 0);
  }
  const RunVerdict v = judgeRun(true, "", back.trace, computeRunMetrics(back.trace, cx), cx);
  EXPECT_EQ(v.verdict, Verdict::Settled) << verdictSummary(v);
  ASSERT_TRUE(v.settling_time_s);
  EXPECT_NEAR(*v.settling_time_s, std::log(100.0), 1e-6);
  const RunVerdict held = judgeRun(true, "", off.trace, computeRunMetrics(off.trace, cx), cx);
  EXPECT_EQ(held.verdict, Verdict::NotSettled);
  // Without the disturbance there is nothing to settle on.
  cx.disturbance_onset.reset();
  JointTrace still;
  for (long i = 0; i <= 1000; ++i) still.add(i * 1e-3, 1, 0, 0);
  EXPECT_EQ(judgeRun(true, "", still.trace, computeRunMetrics(still.trace, cx), cx).verdict,
            Verdict::Bounded);
}

// The paper's step case under its law: settled, at the worst joint's settling time, and every
// row after it inside every joint's band (checked on the trace, not through the metrics).
TEST(RunVerdict, ThePapersStepCaseSettles) {
  const scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  const scenario::ControllerRun run = scenario::runController(sc, control::ControllerKind::Fsmpid);
  ASSERT_TRUE(run.result.ok);
  const RunVerdict& v = run.verdict;
  ASSERT_EQ(v.verdict, Verdict::Settled) << verdictSummary(v);
  const Trace& tr = run.result.full_rate;
  const auto& t = tr.column("t");
  for (std::size_t k = 0; k < sc.references.size(); ++k) {
    const auto edges = sc.references[k].edges();
    if (edges.empty()) continue;
    const auto& edge = edges.back();
    const auto& q = tr.column("q" + std::to_string(k + 2));
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] > edge.time + *v.settling_time_s + 1e-9) {
        ASSERT_LT(std::abs(q[i] - edge.to), 0.02 * std::abs(edge.size())) << "t = " << t[i];
      }
    }
  }
}

TEST(RunVerdict, AnOpenLoopRunIsOpenLoop) {
  const scenario::Scenario sc = scenario::embeddedScenario("open-loop-coast-free-floating");
  const scenario::ControllerRun run =
      scenario::runController(sc, control::ControllerKind::OpenLoop);
  ASSERT_TRUE(run.result.ok);
  EXPECT_EQ(run.verdict.verdict, Verdict::OpenLoop);
  EXPECT_EQ(verdictSummary(run.verdict), "open loop");
  EXPECT_EQ(verdictKey(run.verdict.verdict), "open-loop");
  EXPECT_EQ(openLoopVerdict(false, "stopped").verdict, Verdict::Failed);
}

}  // namespace
}  // namespace spacearm::sim
