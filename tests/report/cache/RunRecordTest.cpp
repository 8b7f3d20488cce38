// A controller run through the cache's bytes and back: every double by its bits, every field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "report/cache/RunRecord.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::report {
namespace {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectSameTrace(const sim::Trace& a, const sim::Trace& b) {
  ASSERT_EQ(a.columns(), b.columns());
  ASSERT_EQ(a.rowCount(), b.rowCount());
  for (const auto& c : a.columns()) {
    for (std::size_t i = 0; i < a.rowCount(); ++i) {
      ASSERT_TRUE(sameBits(a.column(c)[i], b.column(c)[i])) << c << " row " << i;
    }
  }
}

void expectSameOptional(const std::optional<double>& a, const std::optional<double>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_TRUE(sameBits(*a, *b));
  }
}

void expectSameMetrics(const sim::RunMetrics& a, const sim::RunMetrics& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t k = 0; k < a.joints.size(); ++k) {
    const auto &x = a.joints[k], &y = b.joints[k];
    EXPECT_TRUE(sameBits(x.iae, y.iae) && sameBits(x.ise, y.ise) && sameBits(x.itae, y.itae) &&
                sameBits(x.peak_torque, y.peak_torque));
    expectSameOptional(x.overshoot_pct, y.overshoot_pct);
    expectSameOptional(x.settling_time_s, y.settling_time_s);
    expectSameOptional(x.steady_state_error_tail, y.steady_state_error_tail);
    expectSameOptional(x.tracking_error_max, y.tracking_error_max);
    expectSameOptional(x.tracking_error_rms, y.tracking_error_rms);
    expectSameOptional(x.saturated_share, y.saturated_share);
    expectSameOptional(x.lower_excess, y.lower_excess);
    expectSameOptional(x.upper_excess, y.upper_excess);
    expectSameOptional(x.velocity_excess, y.velocity_excess);
  }
  EXPECT_TRUE(sameBits(a.effort, b.effort) && sameBits(a.chattering, b.chattering) &&
              sameBits(a.base_rotation_max, b.base_rotation_max) &&
              sameBits(a.base_rotation_final, b.base_rotation_final) &&
              sameBits(a.time_outside_boundary_s, b.time_outside_boundary_s) &&
              sameBits(a.rise_threshold_V, b.rise_threshold_V) &&
              sameBits(a.rise_threshold_VM, b.rise_threshold_VM));
  expectSameOptional(a.disturbance_peak, b.disturbance_peak);
  expectSameOptional(a.recovery_time_s, b.recovery_time_s);
  expectSameOptional(a.dV_rising_share, b.dV_rising_share);
  expectSameOptional(a.dVM_rising_share, b.dVM_rising_share);
  EXPECT_EQ(a.has_limits, b.has_limits);
  EXPECT_EQ(a.has_motions, b.has_motions);
  ASSERT_EQ(a.task.has_value(), b.task.has_value());
  if (!a.task) return;
  EXPECT_TRUE(sameBits(a.task->ee_error_final, b.task->ee_error_final) &&
              sameBits(a.task->ee_error_max, b.task->ee_error_max) &&
              sameBits(a.task->ee_error_rms, b.task->ee_error_rms) &&
              sameBits(a.task->base_rate_max, b.task->base_rate_max));
  expectSameOptional(a.task->ee_rotation_error_final, b.task->ee_rotation_error_final);
  expectSameOptional(a.task->ee_rotation_error_max, b.task->ee_rotation_error_max);
}

void expectSameRun(const scenario::ControllerRun& a, const scenario::ControllerRun& b) {
  EXPECT_EQ(a.controller, b.controller);
  expectSameTrace(a.result.trace, b.result.trace);
  expectSameTrace(a.result.full_rate, b.result.full_rate);
  EXPECT_EQ(a.result.ok, b.result.ok);
  EXPECT_EQ(a.result.failure, b.result.failure);
  EXPECT_EQ(a.result.steps, b.result.steps);
  ASSERT_EQ(a.metrics.has_value(), b.metrics.has_value());
  if (a.metrics) {
    expectSameMetrics(*a.metrics, *b.metrics);
  }
  EXPECT_EQ(a.verdict.verdict, b.verdict.verdict);
  expectSameOptional(a.verdict.settling_time_s, b.verdict.settling_time_s);
  EXPECT_EQ(a.verdict.reasons, b.verdict.reasons);
  EXPECT_EQ(a.verdict.torque_saturated, b.verdict.torque_saturated);
  EXPECT_EQ(a.verdict.limit_exceeded, b.verdict.limit_exceeded);
}

// A run of a 1 s step (fsmpid, with its full-rate record): what the report keeps.
scenario::ControllerRun shortRun() {
  const scenario::Scenario sc = scenario::parseScenario(
      "name = \"cache-run\"\nduration = 1.0\noutput_interval = 0.05\ncontrollers = "
      "[\"fsmpid\"]\n[integrator]\naccuracy = 1e-8\n[[reference]]\njoint = 2\nkind = "
      "\"step\"\nvalue = 0.5\n",
      "cache-run.toml");
  return scenario::runController(sc, control::ControllerKind::Fsmpid);
}

TEST(RunRecord, AClosedLoopRunComesBackBitForBit) {
  const scenario::ControllerRun run = shortRun();
  ASSERT_TRUE(run.result.ok) << run.result.failure;
  ASSERT_TRUE(run.metrics);
  ASSERT_GT(run.result.full_rate.rowCount(), run.result.trace.rowCount());
  const auto back = decodeRun(encodeRun(run));
  ASSERT_TRUE(back);
  expectSameRun(run, *back);
  EXPECT_EQ(encodeRun(*back), encodeRun(run));
}

// The values a decimal text would lose or change: NaN's payload, -0, infinities, a subnormal,
// the neighbours of 0.1; optionals both set and not; text with newlines and UTF-8.
TEST(RunRecord, EdgeValuesAndEveryOptionalComeBack) {
  scenario::ControllerRun run;
  run.controller = control::ControllerKind::Ctc;
  run.result.trace = sim::Trace({"t", "q2", "é\nx"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  run.result.trace.appendRow({-0.0, nan, std::numeric_limits<double>::denorm_min()});
  run.result.trace.appendRow({std::nextafter(0.1, 1.0), -std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::max()});
  run.result.ok = true;
  run.result.failure = "none\n\"quoted\"";
  run.result.steps = 123456;
  sim::RunMetrics m;
  m.joints.resize(2);
  m.joints[0].iae = 0.1;
  m.joints[0].overshoot_pct = -0.0;
  m.joints[1].velocity_excess = 3e-300;
  m.joints[1].saturated_share = 1.0 / 3;
  m.effort = 1e300;
  m.recovery_time_s = 2.5;
  m.has_motions = true;
  m.task = sim::TaskMetrics{};
  m.task->ee_error_final = 3e-11;
  m.task->ee_error_max = -0.0;
  m.task->base_rate_max = nan;
  m.task->ee_rotation_error_max = 1.7e-6;
  run.metrics = m;
  run.verdict.verdict = sim::Verdict::NotSettled;
  run.verdict.settling_time_s = 7.25;
  run.verdict.reasons = {"one", "", "three"};
  run.verdict.torque_saturated = false;
  run.verdict.limit_exceeded = true;
  const auto back = decodeRun(encodeRun(run));
  ASSERT_TRUE(back);
  expectSameRun(run, *back);
}

TEST(RunRecord, BytesThatAreNotARunAreRefused) {
  const std::string bytes = encodeRun(shortRun());
  EXPECT_FALSE(decodeRun(""));
  EXPECT_FALSE(decodeRun(bytes.substr(0, bytes.size() - 1)));  // short
  EXPECT_FALSE(decodeRun(bytes + "x"));                        // long
  for (std::size_t cut : {1u, 8u, 15u, 40u, 200u}) {
    EXPECT_FALSE(decodeRun(bytes.substr(0, cut))) << cut;
  }
  // A controller name of 2^64 - 1 bytes: refused before anything is allocated for it.
  EXPECT_FALSE(decodeRun(std::string(8, '\xff') + bytes.substr(8)));
  // A column count far past the bytes left.
  std::string huge = bytes;
  const std::size_t columns_at = 8 + std::string("fsmpid").size();
  for (std::size_t i = 0; i < 8; ++i) huge[columns_at + i] = '\x7f';
  EXPECT_FALSE(decodeRun(huge));
}

TEST(RunRecord, ASweepRowComesBackBitForBit) {
  sweep::RunRow row;
  row.run = 17;
  row.controller = "smpid";
  row.seed = 0xfedcba9876543210u;
  row.draws = {0.8, 1.2000000000000002, -0.0};
  row.metrics = {std::nullopt, 1.0 / 3, std::numeric_limits<double>::quiet_NaN(), std::nullopt};
  row.ok = true;
  row.steps = 4242;
  const auto back = decodeSweepRow(encodeSweepRow(row));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->run, row.run);
  EXPECT_EQ(back->controller, row.controller);
  EXPECT_EQ(back->seed, row.seed);
  ASSERT_EQ(back->draws.size(), row.draws.size());
  for (std::size_t i = 0; i < row.draws.size(); ++i) {
    EXPECT_TRUE(sameBits(back->draws[i], row.draws[i])) << i;
  }
  ASSERT_EQ(back->metrics.size(), row.metrics.size());
  for (std::size_t i = 0; i < row.metrics.size(); ++i) {
    expectSameOptional(back->metrics[i], row.metrics[i]);
  }
  EXPECT_EQ(back->ok, row.ok);
  EXPECT_EQ(back->reason, row.reason);
  EXPECT_EQ(back->steps, row.steps);
  const std::string bytes = encodeSweepRow(row);
  EXPECT_FALSE(decodeSweepRow(bytes.substr(0, bytes.size() - 1)));
  EXPECT_FALSE(decodeSweepRow(bytes + '\0'));
}

}  // namespace
}  // namespace spacearm::report
