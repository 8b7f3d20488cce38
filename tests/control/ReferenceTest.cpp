// Reference shapes: values, derivatives (against finite differences) and edge lists.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/Reference.h"

namespace spacearm::control {
namespace {

TEST(Reference, StepIsRightContinuous) {
  const Reference r(StepReference{1.5, 2.0, -0.5});
  EXPECT_EQ(r.at(1.999).qd, -0.5);
  EXPECT_EQ(r.at(2.0).qd, 1.5);
  EXPECT_EQ(r.at(30).qd, 1.5);
  EXPECT_EQ(r.at(30).dqd, 0.0);
  EXPECT_EQ(r.at(30).ddqd, 0.0);
  ASSERT_EQ(r.edges().size(), 1u);
  EXPECT_EQ(r.edges()[0].time, 2.0);
  EXPECT_EQ(r.edges()[0].from, -0.5);
  EXPECT_EQ(r.edges()[0].to, 1.5);
  EXPECT_EQ(r.edges()[0].size(), 2.0);
  EXPECT_TRUE(Reference(StepReference{0.0, 1.0, 0.0}).edges().empty());
}

TEST(Reference, PulseIsOnOverAHalfOpenInterval) {
  const Reference r(PulseReference{});  // the paper's pulse: 0.5 rad on [5, 25)
  EXPECT_EQ(r.at(4.99).qd, 0.0);
  EXPECT_EQ(r.at(5.0).qd, 0.5);
  EXPECT_EQ(r.at(24.99).qd, 0.5);
  EXPECT_EQ(r.at(25.0).qd, 0.0);
  const auto edges = r.edges();
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].time, 5.0);
  EXPECT_EQ(edges[0].size(), 0.5);
  EXPECT_EQ(edges[1].time, 25.0);
  EXPECT_EQ(edges[1].size(), -0.5);
  EXPECT_THROW(Reference(PulseReference{3, 2, 1}), std::invalid_argument);
}

TEST(Reference, SinusoidDerivativesMatchFiniteDifferences) {
  const Reference r(SinusoidReference{0.4, 2.3, 0.7, -0.1});
  const double h = 1e-5;
  for (double t : {0.0, 0.3, 1.7, 12.0}) {
    const ReferenceSample s = r.at(t);
    EXPECT_NEAR(s.qd, -0.1 + 0.4 * std::sin(2.3 * t + 0.7), 1e-15);
    EXPECT_NEAR(s.dqd, (r.at(t + h).qd - r.at(t - h).qd) / (2 * h), 1e-8);
    EXPECT_NEAR(s.ddqd, (r.at(t + h).dqd - r.at(t - h).dqd) / (2 * h), 1e-8);
  }
  EXPECT_TRUE(r.edges().empty());
}

TEST(Reference, PiecewiseConstantHoldsEachValueUntilTheNext) {
  const Reference r(
      PiecewiseConstantReference{{{1, 0.2}, {3, 0.2}, {4, -0.3}, {4, 0.6}, {7, 0}}, 0.1});
  EXPECT_EQ(r.at(0.5).qd, 0.1);
  EXPECT_EQ(r.at(1.0).qd, 0.2);
  EXPECT_EQ(r.at(3.5).qd, 0.2);
  EXPECT_EQ(r.at(4.0).qd, 0.6);  // of two holds at one instant the last counts
  EXPECT_EQ(r.at(6.9).qd, 0.6);
  EXPECT_EQ(r.at(8.0).qd, 0.0);
  EXPECT_EQ(r.at(8.0).dqd, 0.0);
  const auto edges = r.edges();
  ASSERT_EQ(edges.size(), 3u);  // 0.1 -> 0.2 at 1, 0.2 -> 0.6 at 4, 0.6 -> 0 at 7
  EXPECT_EQ(edges[0].time, 1.0);
  EXPECT_EQ(edges[0].from, 0.1);
  EXPECT_EQ(edges[0].to, 0.2);
  EXPECT_EQ(edges[1].time, 4.0);
  EXPECT_EQ(edges[1].from, 0.2);
  EXPECT_EQ(edges[1].to, 0.6);
  EXPECT_EQ(edges[2].time, 7.0);
  EXPECT_EQ(edges[2].to, 0.0);
  EXPECT_THROW(Reference(PiecewiseConstantReference{{{2, 1}, {1, 0}}, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::control
