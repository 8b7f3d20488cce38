// Trace comparison: rows matched by t (repeated t in order), the largest difference per column
// against its tolerance, grids and columns on one side.
#include "compare/TraceDifference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "compare/CompareError.h"

namespace spacearm::compare {
namespace {

const char* kBaseline =
    "t,q2,tau2\n"
    "0,0,1\n"
    "0.1,0.5,2\n"
    "0.1,0.5,3\n"  // both sides of an input jump
    "0.2,1,4\n";

TEST(TraceDifference, TheLargestDifferenceOfAColumnOnTheCommonRows) {
  // q2 moves by 0.25 at t = 0.2; tau2 by 1e-5 on the second row at t = 0.1 only, beyond
  // 1e-9 + 1e-6 * max |tau2| = 4.001e-6.
  const TraceTable a = parseTrace(kBaseline, "a.csv");
  const TraceTable b =
      parseTrace("t,q2,tau2\n0,0,1\n0.1,0.5,2\n0.1,0.5,3.00001\n0.2,1.25,4\n", "b.csv");
  ToleranceSettings s;
  s.numbers = {1e-6, 1e-9};
  Comparison out;
  EXPECT_EQ(compareTraces("case/pid", a, b, s, out), 2u);
  ASSERT_EQ(out.columns.size(), 2u);
  EXPECT_EQ(out.columns[0].column, "q2");
  EXPECT_DOUBLE_EQ(out.columns[0].max_abs_difference, 0.25);
  EXPECT_DOUBLE_EQ(out.columns[0].at_t, 0.2);
  EXPECT_DOUBLE_EQ(out.columns[0].scale, 1.0);
  EXPECT_EQ(out.columns[1].column, "tau2");
  EXPECT_NEAR(out.columns[1].max_abs_difference, 1e-5, 1e-15);
  EXPECT_DOUBLE_EQ(out.columns[1].at_t, 0.1);
  EXPECT_TRUE(out.grids.empty());

  // With rtol 1e-5 for tau: tau2 within 1e-9 + 1e-5 * 4, q2 still beyond.
  Comparison loose;
  s.trace["tau"] = {1e-5, 1e-9};
  compareTraces("case/pid", a, b, s, loose);
  ASSERT_EQ(loose.columns.size(), 1u);
  EXPECT_EQ(loose.columns[0].column, "q2");
}

TEST(TraceDifference, OnlyTheRowsWhoseTMatchAreComparedAndTheGridChangeIsListed) {
  const TraceTable a = parseTrace(kBaseline, "a.csv");
  // A shorter run on the same grid, and a column the baseline lacks.
  const TraceTable b = parseTrace("t,q2,tau2,e2\n0,0,1,0\n0.1,0.5,2,0\n", "b.csv");
  ToleranceSettings s;
  Comparison out;
  EXPECT_EQ(compareTraces("r", a, b, s, out), 2u);
  EXPECT_TRUE(out.columns.empty());
  ASSERT_EQ(out.grids.size(), 1u);
  EXPECT_EQ(out.grids[0].baseline_rows, 4u);
  EXPECT_EQ(out.grids[0].changed_rows, 2u);
  EXPECT_EQ(out.grids[0].common_rows, 2u);
  ASSERT_EQ(out.one_sided.size(), 1u);
  EXPECT_EQ(out.one_sided[0].name, "r: e2");
  EXPECT_FALSE(out.one_sided[0].in_baseline);
}

TEST(TraceDifference, NanAgainstANumberMoves) {
  const TraceTable a = parseTrace("t,q2\n0,nan\n1,inf\n", "a.csv");
  Comparison same, moved;
  compareTraces("r", a, parseTrace("t,q2\n0,nan\n1,inf\n", "b.csv"), ToleranceSettings{}, same);
  EXPECT_TRUE(same.columns.empty());
  compareTraces("r", a, parseTrace("t,q2\n0,0\n1,inf\n", "b.csv"), ToleranceSettings{}, moved);
  ASSERT_EQ(moved.columns.size(), 1u);
  EXPECT_TRUE(std::isinf(moved.columns[0].max_abs_difference));
}

TEST(TraceDifference, BadRowsAreLocated) {
  try {
    parseTrace("t,q2\n0,1\n0.1\n", "x/trace.csv");
    FAIL();
  } catch (const CompareError& e) {
    EXPECT_STREQ(e.what(), "x/trace.csv:3: 1 cells, the header has 2");
  }
  try {
    parseTrace("t,q2\n0,abc\n", "x/trace.csv");
    FAIL();
  } catch (const CompareError& e) {
    EXPECT_STREQ(e.what(), "x/trace.csv:2: q2: 'abc' is not a number");
  }
}

}  // namespace
}  // namespace spacearm::compare
