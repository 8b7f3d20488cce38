// A sampled controller as it acts: the full-rate record holds every zero-order-hold step (which
// a trace coarser than the control period aliases), and the warning says when that happens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "RunHelpers.h"
#include "sim/ControlledDrive.h"

namespace spacearm::sim {
namespace {

TEST(SampledTrace, TheWarningIsForRowsFurtherApartThanAControlPeriod) {
  const auto w = sampledOutputWarning(0.02, 100);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("the output interval 0.02 s is longer than the control period 0.01 s (100 Hz)"),
            std::string::npos)
      << *w;
  EXPECT_FALSE(sampledOutputWarning(0.01, 100).has_value());  // one row per period
  EXPECT_FALSE(sampledOutputWarning(0.005, 100).has_value());
  EXPECT_TRUE(sampledOutputWarning(0.0011, 1000).has_value());
}

// The paper's step case, fsmpid held at 100 Hz, a 0.02 s trace: in the settled phase the torque
// alternates from one sample to the next, which every second sample cannot show.
TEST(SampledTrace, TheFullRateRecordHoldsEveryStepThatTheTraceAliases) {
  scenario::Scenario sc = testing::scenarioFile("paper-step");
  sc.run.duration = 5.0;
  sc.sample_rate = 100.0;
  const scenario::ControllerRun r = scenario::runController(sc, control::ControllerKind::Fsmpid);
  ASSERT_TRUE(r.result.ok) << r.result.failure;
  const Trace& full = r.result.full_rate;
  const auto &t = full.column("t"), &u = full.column("u2");

  // Every sample instant k / 100 has two rows (the held torque before and after), and between
  // two instants the torque is the one held from the first.
  std::map<long, double> held;  // sample -> the torque held from it
  for (std::size_t i = 0; i < t.size(); ++i) {
    const long k = static_cast<long>(std::floor(t[i] * 100 + 1e-9));
    if (i + 1 < t.size() && t[i + 1] == t[i]) continue;  // the left limit of a step
    if (!held.count(k)) {
      held[k] = u[i];
    } else {
      EXPECT_EQ(u[i], held[k]) << "t = " << t[i];
    }
  }
  EXPECT_EQ(held.size(), 501u);  // samples 0 .. 499 and the row at 5 s
  for (long k = 1; k < 500; ++k) {
    const double tk = static_cast<double>(k) / 100;
    EXPECT_EQ(std::count(t.begin(), t.end(), tk), 2) << "t = " << tk;
  }

  // From 4 s to 5 s: the held torque changes sign at most samples; the 0.02 s rows keep one.
  int sign_changes = 0;
  for (long k = 401; k < 500; ++k) sign_changes += (held[k] > 0) != (held[k - 1] > 0);
  EXPECT_GT(sign_changes, 80);
  const auto &tt = r.result.trace.column("t"), &tu = r.result.trace.column("u2");
  int positive = 0, rows = 0;
  for (std::size_t i = 0; i < tt.size(); ++i)
    if (tt[i] >= 4 && tt[i] < 5) ++rows, positive += tu[i] > 0;
  EXPECT_EQ(rows, 50);
  EXPECT_TRUE(positive == 0 || positive == rows) << positive << " of " << rows;
}

}  // namespace
}  // namespace spacearm::sim
