// The assembled run metrics on a synthetic closed-loop trace whose metrics are known by hand.
#include "sim/RunMetrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/ClosedLoopTrace.h"
#include "sim/Simulation.h"

namespace spacearm::sim {
namespace {

// One joint following a first-order step response q = 1 - exp(-t/T), e = exp(-t/T); S = 0.2 e;
// dV = -S^2 (never positive); dVM > 0 for t < 1 only; torque tau = 2 e; base yaw = -0.1 t.
Trace firstOrderTrace(double T, double duration, double dt) {
  std::vector<std::string> c = traceColumns(1);
  for (const std::string& x : closedLoopColumns(1)) c.push_back(x);
  Trace tr(c);
  for (double t = 0; t <= duration + 1e-12; t += dt) {
    const double e = std::exp(-t / T), S = 0.2 * e, yaw = -0.1 * t;
    std::vector<double> row(c.size(), 0.0);
    auto set = [&](const char* name, double v) { row[tr.indexOf(name)] = v; };
    set("t", t);
    set("q2", 1 - e);
    set("tau2", 2 * e);
    set("u2", 2 * e);
    set("base_yaw", yaw);
    set("base_qw", std::cos(yaw / 2));
    set("base_qz", std::sin(yaw / 2));
    set("qd2", 1);
    set("e2", e);
    set("S2", S);
    set("dV", -S * S);
    set("dVM", t < 1 ? 1 : -1);
    tr.appendRow(row);
  }
  return tr;
}

TEST(RunMetrics, FirstOrderResponseByHand) {
  const double T = 0.5, dt = 1e-4;
  const Trace tr = firstOrderTrace(T, 20, dt);
  MetricsContext cx;
  cx.references = {control::StepReference{1.0, 0.0, 0.0}};
  cx.delta = 0.05;
  const RunMetrics m = computeRunMetrics(tr, cx);
  ASSERT_EQ(m.joints.size(), 1u);
  const JointMetrics& j = m.joints[0];
  EXPECT_NEAR(j.iae, T, 1e-6);       // int exp(-t/T) = T
  EXPECT_NEAR(j.ise, T / 2, 1e-6);   // int exp(-2t/T) = T/2
  EXPECT_NEAR(j.itae, T * T, 1e-6);  // int t exp(-t/T) = T^2
  EXPECT_NEAR(*j.overshoot_pct, 0.0, 1e-12);
  EXPECT_NEAR(*j.settling_time_s, T * std::log(50.0), 1e-6);  // 2 % band
  EXPECT_LT(*j.steady_state_error_tail, 1e-12);
  EXPECT_DOUBLE_EQ(j.peak_torque, 2.0);
  EXPECT_NEAR(m.effort, 4 * T / 2, 1e-6);  // int (2e)^2
  // Monotone from 2 to ~0, less the first increment, which holds the reference jump at t = 0.
  EXPECT_NEAR(m.chattering, 2 * std::exp(-dt / T), 1e-9);
  EXPECT_NEAR(m.base_rotation_max, 2.0, 1e-9);
  EXPECT_NEAR(m.base_rotation_final, -2.0, 1e-9);  // planar: the signed yaw change
  EXPECT_FALSE(m.disturbance_peak.has_value());
  EXPECT_FALSE(m.recovery_time_s.has_value());
  EXPECT_NEAR(m.time_outside_boundary_s, T * std::log(4.0), 2 * dt);  // 0.2 e > 0.05
  EXPECT_EQ(*m.dV_rising_share, 0.0);
  EXPECT_NEAR(*m.dVM_rising_share, 1.0, 1e-3);  // t < 1 covers all of t < 0.69
}

// A piecewise reference 0 -> 1 at 2 s -> 0.4 at 10 s over 20 s, e decaying from each jump as
// jump * exp(-(t - edge)) plus a slow 0.3 exp(-(t - 10)/4) from the last: the last change is at
// 10 s, so the tail is [19, 20] s and its max |e| is at 19 s: 0.6 exp(-9) + 0.3 exp(-9/4).
TEST(RunMetrics, TailErrorIsAfterTheLastReferenceChange) {
  std::vector<std::string> c = traceColumns(1);
  for (const std::string& x : closedLoopColumns(1)) c.push_back(x);
  Trace tr(c);
  const double dt = 1e-3;
  const auto error = [](double t) {
    if (t < 2) return 0.0;
    if (t < 10) return std::exp(-(t - 2));
    return -0.6 * std::exp(-(t - 10)) - 0.3 * std::exp(-(t - 10) / 4);
  };
  for (long i = 0; i <= 20000; ++i) {
    const double t = static_cast<double>(i) * dt;
    std::vector<double> row(c.size(), 0.0);
    row[tr.indexOf("t")] = t;
    row[tr.indexOf("e2")] = error(t);
    row[tr.indexOf("base_qw")] = 1;
    tr.appendRow(row);
  }
  MetricsContext cx;
  cx.references = {control::PiecewiseConstantReference{{{2.0, 1.0}, {10.0, 0.4}}, 0.0}};
  const RunMetrics m = computeRunMetrics(tr, cx);
  const double expected = 0.6 * std::exp(-9.0) + 0.3 * std::exp(-9.0 / 4);  // 0.0316...
  EXPECT_NEAR(*m.joints[0].steady_state_error_tail, expected, 1e-12);
  // The max over the last 5 s would have been |e(15)|, 0.0891: 3 times more.
  EXPECT_GT(std::abs(error(15.0)), 2.5 * expected);
}

TEST(RunMetrics, DisturbancePeakAndRecovery) {
  const Trace tr = firstOrderTrace(0.5, 20, 1e-3);
  MetricsContext cx;
  cx.references = {control::StepReference{1.0, 0.0, 0.0}};
  cx.disturbance_onset = 1.0;
  const RunMetrics m = computeRunMetrics(tr, cx);
  EXPECT_NEAR(*m.disturbance_peak, std::exp(-2.0), 1e-12);           // e at the onset
  EXPECT_NEAR(*m.recovery_time_s, 0.5 * std::log(1e3) - 1.0, 1e-3);  // e < 1e-3 from there
}

// Integral action removes the steady-state error with the controller's model 20 % off too, and
// the uncertain model does change the torques; the metrics come from every integrator step.
TEST(RunMetrics, UncertainModelStillSettlesAndMetricsUseTheFullRate) {
  const auto exact = scenario::runController(scenario::embeddedScenario("paper-step"),
                                             control::ControllerKind::Fsmpid);
  const auto uncertain = scenario::runController(scenario::embeddedScenario("paper-step-uncertain"),
                                                 control::ControllerKind::Fsmpid);
  ASSERT_TRUE(exact.result.ok && uncertain.result.ok);
  ASSERT_TRUE(uncertain.metrics.has_value());
  for (const auto& j : uncertain.metrics->joints) EXPECT_LT(*j.steady_state_error_tail, 1e-4);
  EXPECT_GT(
      std::abs(exact.metrics->joints[0].peak_torque - uncertain.metrics->joints[0].peak_torque),
      0.1);
  // Every integrator step (as well as the output rows between them).
  EXPECT_GT(exact.result.steps, 1000);
  EXPECT_GT(exact.result.full_rate.rowCount(), exact.result.steps);
  EXPECT_GT(exact.result.full_rate.rowCount(), exact.result.trace.rowCount());
  EXPECT_EQ(exact.result.full_rate.columns(), exact.result.trace.columns());
  // A closed-loop run writes the plant's columns, then the closed-loop ones.
  std::vector<std::string> columns = traceColumns(2);
  for (const std::string& x : closedLoopColumns(2)) columns.push_back(x);
  EXPECT_EQ(exact.result.trace.columns(), columns);
}

}  // namespace
}  // namespace spacearm::sim
