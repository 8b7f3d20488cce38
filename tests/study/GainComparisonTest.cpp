// fsmpid against fixed gains: the metrics' values (summed, worst joint, never settling) and the
// verdicts with the accuracy margins, on hand-made metrics.
#include "study/GainComparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spacearm::study {
namespace {

sim::RunMetrics metrics(double iae2, double iae3, double os2, double os3, double chattering) {
  sim::RunMetrics m;
  sim::JointMetrics a, b;
  a.iae = iae2;
  b.iae = iae3;
  a.overshoot_pct = os2;
  b.overshoot_pct = os3;
  a.settling_time_s = 3.0;
  b.settling_time_s = 3.5;
  a.peak_torque = 19.4;
  b.peak_torque = 9.6;
  m.joints = {a, b};
  m.chattering = chattering;
  m.effort = 5.0;
  return m;
}

const ComparedMetric& metric(const std::string& key) {
  for (const auto& m : comparedMetrics())
    if (m.key == key) return m;
  throw std::runtime_error(key);
}

TEST(GainComparison, ValuesAreSummedOrTakenAtTheWorstJoint) {
  const sim::RunMetrics m = metrics(0.775, 0.376, 17.9, 18.7, 31);
  EXPECT_DOUBLE_EQ(*comparedValue(m, metric("iae")), 0.775 + 0.376);
  EXPECT_DOUBLE_EQ(*comparedValue(m, metric("overshoot_pct")), 18.7);
  EXPECT_DOUBLE_EQ(*comparedValue(m, metric("settling_time_s")), 3.5);
  EXPECT_DOUBLE_EQ(*comparedValue(m, metric("peak_torque")), 19.4);
  EXPECT_DOUBLE_EQ(*comparedValue(m, metric("chattering")), 31);
  EXPECT_FALSE(comparedValue(m, metric("recovery_time_s")));  // no disturbance
  // A joint with an edge that never settles: never.
  sim::RunMetrics never = m;
  never.joints[1].settling_time_s.reset();
  EXPECT_TRUE(std::isinf(*comparedValue(never, metric("settling_time_s"))));
  // A joint without an edge (no overshoot) is left out of the worst.
  sim::RunMetrics still = m;
  still.joints[1].overshoot_pct.reset();
  still.joints[1].settling_time_s.reset();
  EXPECT_DOUBLE_EQ(*comparedValue(still, metric("settling_time_s")), 3.0);
}

TEST(GainComparison, BeatingMeansLowerByMoreThanTheMetricsAccuracy) {
  const ComparedMetric& iae = metric("iae");
  EXPECT_TRUE(beatsBy(0.998, 1.0, iae));
  EXPECT_FALSE(beatsBy(0.9995, 1.0, iae));  // 0.05 %: within 1e-3
  EXPECT_FALSE(beatsBy(1.0, 1.0, iae));
  const ComparedMetric& ch = metric("chattering");
  EXPECT_FALSE(beatsBy(29.5, 30, ch));  // 1.7 %: within 2e-2
  EXPECT_TRUE(beatsBy(29, 30, ch));
  const ComparedMetric& settling = metric("settling_time_s");
  EXPECT_TRUE(beatsBy(3.5, INFINITY, settling));
  EXPECT_FALSE(beatsBy(INFINITY, INFINITY, settling));
}

TEST(GainComparison, EachMetricGetsItsVerdict) {
  const sim::RunMetrics fsmpid = metrics(0.775, 0.376, 17.9, 18.7, 31);
  const sim::RunMetrics centre = metrics(0.8, 0.37, 24.0, 24.4, 15.4);
  const sim::RunMetrics tuned = metrics(0.45, 0.26, 30.0, 31.5, 29.9);
  const auto c = compareGains("paper-step", fsmpid, centre, tuned);
  // Recovery time is not defined without a disturbance: left out.
  ASSERT_EQ(c.size(), comparedMetrics().size() - 1);
  auto verdict = [&](const std::string& key) {
    for (const auto& m : c)
      if (m.metric.key == key) return m.beats;
    throw std::runtime_error(key);
  };
  EXPECT_EQ(verdict("iae"), Beats::CentreOnly);  // 1.151 < 1.17, > 0.71
  EXPECT_EQ(verdict("overshoot_pct"), Beats::Both);
  EXPECT_EQ(verdict("chattering"), Beats::Neither);  // 31 vs 15.4 and 29.9
  EXPECT_EQ(verdict("effort"), Beats::Neither);      // equal
  EXPECT_EQ(c.front().case_name, "paper-step");
  EXPECT_DOUBLE_EQ(c.front().fsmpid, 0.775 + 0.376);
  EXPECT_EQ(toString(Beats::CentreOnly), "the centre gains only");
}

}  // namespace
}  // namespace spacearm::study
