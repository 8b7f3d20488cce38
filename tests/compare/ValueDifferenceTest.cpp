// Metrics and claims: numbers by tolerance, other values exactly, keys on one side.
#include "compare/ValueDifference.h"

#include <gtest/gtest.h>

namespace spacearm::compare {
namespace {

nlohmann::json metrics(double iae2, const nlohmann::json& overshoot, bool ok) {
  return {{"format_version", 1},
          {"program", {{"version", "x"}, {"commit", "y"}}},
          {"case", "c"},
          {"controller", "pid"},
          {"ok", ok},
          {"joints", {{"2", {{"iae", iae2}, {"overshoot_pct", overshoot}}}}},
          {"chattering", 100.0}};
}

TEST(ValueDifference, FlattensToPathsWithoutWhoWroteIt) {
  const auto flat = flattenMetrics(metrics(1, nullptr, true));
  EXPECT_EQ(flat.size(), 6u);
  EXPECT_TRUE(flat.count("joints.2.iae"));
  EXPECT_TRUE(flat.count("joints.2.overshoot_pct"));
  EXPECT_FALSE(flat.count("format_version"));
  EXPECT_FALSE(flat.count("program.commit"));
}

TEST(ValueDifference, NumbersByToleranceOthersExactly) {
  ToleranceSettings s;
  s.numbers = {1e-6, 1e-9};
  const nlohmann::json a = metrics(2.0, 10.0, true);
  Comparison within;
  nlohmann::json b = metrics(2.0 + 1e-6, 10.0, true);  // under 1e-9 + 2e-6
  b["program"]["commit"] = "another";
  b["chattering"] = 100.09;  // the table's 1e-3 relative
  EXPECT_EQ(compareMetrics("c/pid", a, b, s, within), 6u);
  EXPECT_TRUE(within.metrics.empty());
  EXPECT_TRUE(within.one_sided.empty());

  Comparison moved;
  nlohmann::json m = metrics(2.1, nullptr, false);
  m["failure"] = "diverged";
  m["chattering"] = 100.2;
  compareMetrics("c/pid", a, m, s, moved);
  ASSERT_EQ(moved.metrics.size(), 4u);  // chattering, iae, overshoot (null), ok
  EXPECT_EQ(moved.metrics[0].metric, "chattering");
  EXPECT_EQ(moved.metrics[1].metric, "joints.2.iae");
  EXPECT_EQ(moved.metrics[1].baseline, 2.0);
  EXPECT_EQ(moved.metrics[1].changed, 2.1);
  EXPECT_EQ(moved.metrics[2].metric, "joints.2.overshoot_pct");
  EXPECT_TRUE(moved.metrics[2].changed.is_null());
  EXPECT_EQ(moved.metrics[3].metric, "ok");
  ASSERT_EQ(moved.one_sided.size(), 1u);
  EXPECT_EQ(moved.one_sided[0].name, "c/pid: failure");
}

TEST(ValueDifference, ClaimsByTextVerdictsExactly) {
  const nlohmann::json a = {{"claims",
                             {{{"claim", "A"}, {"verdict", "holds"}, {"evidence", "1"}},
                              {{"claim", "B"}, {"verdict", "holds"}, {"evidence", "2"}},
                              {{"claim", "C"}, {"verdict", "caveat"}, {"evidence", "3"}}}}};
  const nlohmann::json b = {
      {"claims",
       {{{"claim", "A"}, {"verdict", "holds"}, {"evidence", "1.5"}},  // evidence alone: not moved
        {{"claim", "B"}, {"verdict", "fails"}, {"evidence", "2"}},
        {{"claim", "D"}, {"verdict", "holds"}, {"evidence", "4"}}}}};
  Comparison out;
  EXPECT_EQ(compareClaims(a, b, out), 2u);
  ASSERT_EQ(out.claims.size(), 1u);
  EXPECT_EQ(out.claims[0].claim, "B");
  EXPECT_EQ(out.claims[0].baseline_verdict, "holds");
  EXPECT_EQ(out.claims[0].changed_verdict, "fails");
  ASSERT_EQ(out.one_sided.size(), 2u);
  EXPECT_EQ(out.one_sided[0].name, "C");
  EXPECT_TRUE(out.one_sided[0].in_baseline);
  EXPECT_EQ(out.one_sided[1].name, "D");
  EXPECT_FALSE(out.one_sided[1].in_baseline);
}

}  // namespace
}  // namespace spacearm::compare
