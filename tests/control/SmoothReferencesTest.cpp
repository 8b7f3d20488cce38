// The rest-to-rest references: hand-computed values, derivatives against central differences,
// the trapezoid's area and peak, the spline through its waypoints and smooth at its knots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/Reference.h"

namespace spacearm::control {
namespace {

// dq_d and ddq_d against central differences of q_d and dq_d at each t (a second method).
void expectDerivativesMatchDifferences(const Reference& r, std::initializer_list<double> times) {
  const double h = 1e-6;
  for (double t : times) {
    const ReferenceSample s = r.at(t);
    EXPECT_NEAR(s.dqd, (r.at(t + h).qd - r.at(t - h).qd) / (2 * h), 1e-7) << "t = " << t;
    EXPECT_NEAR(s.ddqd, (r.at(t + h).dqd - r.at(t - h).dqd) / (2 * h), 1e-6) << "t = " << t;
  }
}

TEST(QuinticReference, MatchesTheHandComputedPolynomial) {
  // From 0.2 to 1.0 over [1, 5]: D = 0.8, T = 4.
  const Reference r(QuinticReference{0.2, 1.0, 1.0, 5.0});
  // s = 0.5: 10/8 - 15/16 + 6/32 = 1/2; 30 s^2 (1 - s)^2 = 1.875; 60 s (1 - 3 s + 2 s^2) = 0.
  EXPECT_NEAR(r.at(3.0).qd, 0.6, 1e-15);
  EXPECT_NEAR(r.at(3.0).dqd, 0.8 / 4 * 1.875, 1e-15);
  EXPECT_NEAR(r.at(3.0).ddqd, 0.0, 1e-15);
  // s = 0.25: 10/64 - 15/256 + 6/1024 = 0.103515625; 30/16 (9/16) = 1.0546875;
  // 15 (1 - 0.75 + 0.125) = 5.625.
  EXPECT_NEAR(r.at(2.0).qd, 0.2 + 0.8 * 0.103515625, 1e-15);
  EXPECT_NEAR(r.at(2.0).dqd, 0.8 / 4 * 1.0546875, 1e-15);
  EXPECT_NEAR(r.at(2.0).ddqd, 0.8 / 16 * 5.625, 1e-15);
  // At rest before, at the ends and after.
  for (double t : {0.0, 1.0, 5.0, 9.0}) {
    EXPECT_EQ(r.at(t).dqd, 0.0) << t;
    EXPECT_EQ(r.at(t).ddqd, 0.0) << t;
  }
  EXPECT_EQ(r.at(0.5).qd, 0.2);
  EXPECT_EQ(r.at(5.0).qd, 1.0);
  expectDerivativesMatchDifferences(r, {1.1, 1.9, 3.0, 3.7, 4.95});
  EXPECT_TRUE(r.edges().empty());
  const auto motions = r.motions();
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_EQ(motions[0].time, 1.0);
  EXPECT_EQ(motions[0].end(), 5.0);
  EXPECT_EQ(motions[0].from, 0.2);
  EXPECT_EQ(motions[0].to, 1.0);
  EXPECT_TRUE(Reference(QuinticReference{0.3, 0.3, 0, 1}).motions().empty());
  EXPECT_THROW(Reference(QuinticReference{0, 1, 2, 2}), std::invalid_argument);
}

// The rate's integral over the motion (Simpson on a fine grid) and its largest sample.
void expectAreaAndPeak(const TrapezoidReference& p) {
  const Reference r(p);
  const double T = trapezoidTiming(p).duration();
  const int n = 20000;
  double area = 0, peak = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = p.start + T * i / n;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    area += w * r.at(t).dqd * T / n / 3;
    peak = std::max(peak, std::abs(r.at(t).dqd));
  }
  const double d = std::abs(p.value - p.initial);
  EXPECT_NEAR(area, p.value - p.initial, 1e-6 * d);
  EXPECT_NEAR(peak, std::min(p.max_rate, std::sqrt(p.max_acceleration * d)), 1e-3 * p.max_rate);
  EXPECT_NEAR(trapezoidTiming(p).peak_rate, std::min(p.max_rate, std::sqrt(p.max_acceleration * d)),
              1e-15);
  EXPECT_EQ(r.at(p.start + T).qd, p.value);
  EXPECT_EQ(r.at(p.start + T).dqd, 0.0);
  EXPECT_EQ(r.at(p.start).qd, p.initial);
}

TEST(TrapezoidReference, ItsAreaIsTheDistanceAndItsPeakTheSmallerLimit) {
  // d = 1, v = 0.5, a = 1: ramps of 0.5 s, cruise 1 / 0.5 - 0.5 = 1.5 s, 2.5 s in all.
  const TrapezoidReference cruise{0.1, 1.1, 2.0, 0.5, 1.0};
  EXPECT_NEAR(trapezoidTiming(cruise).ramp, 0.5, 1e-15);
  EXPECT_NEAR(trapezoidTiming(cruise).cruise, 1.5, 1e-15);
  expectAreaAndPeak(cruise);
  // d = 0.25 < v^2 / a = 1: a triangle, peak sqrt(a d) = 0.5 < max_rate 1, ramps of 0.5 s.
  const TrapezoidReference triangle{0.5, 0.25, 1.0, 1.0, 1.0};
  EXPECT_EQ(trapezoidTiming(triangle).cruise, 0.0);
  EXPECT_NEAR(trapezoidTiming(triangle).ramp, 0.5, 1e-15);
  expectAreaAndPeak(triangle);
  expectAreaAndPeak({-0.3, 2.0, 0.0, 0.8, 3.0});
  // Away from the phase changes (2, 2.5, 4, 4.5 s) the derivatives are smooth.
  expectDerivativesMatchDifferences(Reference(cruise), {2.2, 2.45, 3.0, 3.9, 4.2, 4.49});
  expectDerivativesMatchDifferences(Reference(triangle), {1.1, 1.4, 1.6, 1.9});
  // q_d and dq_d continuous across the phase changes.
  const Reference r(cruise);
  for (double t : {2.0, 2.5, 4.0, 4.5}) {
    EXPECT_NEAR(r.at(t - 1e-9).qd, r.at(t + 1e-9).qd, 1e-8) << t;
    EXPECT_NEAR(r.at(t - 1e-9).dqd, r.at(t + 1e-9).dqd, 1e-8) << t;
  }
  EXPECT_THROW(Reference(TrapezoidReference{0, 1, 0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(Reference(TrapezoidReference{0, 1, 0, 1, -1}), std::invalid_argument);
}

TEST(SplineReference, PassesThroughItsPointsWithContinuousRateAndAcceleration) {
  const SplineReference p{{{1.0, 0.0}, {2.0, 0.6}, {3.5, 0.2}, {4.0, 0.5}, {6.0, -0.1}}};
  const Reference r(p);
  for (const auto& w : p.points) EXPECT_NEAR(r.at(w.time).qd, w.value, 1e-14) << w.time;
  // Left and right limits at the inner knots: q, dq, ddq agree (C2).
  const double eps = 1e-9;
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {
    const double t = p.points[i].time;
    const ReferenceSample left = r.at(t - eps), right = r.at(t + eps);
    EXPECT_NEAR(left.qd, right.qd, 1e-8) << t;
    EXPECT_NEAR(left.dqd, right.dqd, 1e-7) << t;
    EXPECT_NEAR(left.ddqd, right.ddqd, 1e-6) << t;
  }
  // Clamped: at rest at both ends, constant outside.
  EXPECT_NEAR(r.at(1.0).dqd, 0.0, 1e-14);
  EXPECT_NEAR(r.at(6.0 - 1e-12).dqd, 0.0, 1e-10);
  EXPECT_EQ(r.at(0.0).qd, 0.0);
  EXPECT_EQ(r.at(7.0).qd, -0.1);
  EXPECT_EQ(r.at(7.0).dqd, 0.0);
  expectDerivativesMatchDifferences(r, {1.3, 1.99, 2.01, 3.0, 3.6, 4.5, 5.9});
  const auto motions = r.motions();
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_EQ(motions[0].time, 1.0);
  EXPECT_EQ(motions[0].duration, 5.0);
  EXPECT_EQ(motions[0].to, -0.1);
}

TEST(SplineReference, ReproducesACubicThatStartsAndEndsAtRest) {
  // q = 3 t^2 - 2 t^3 has q'(0) = q'(1) = 0: the clamped spline through any of its samples is q.
  const auto q = [](double t) { return 3 * t * t - 2 * t * t * t; };
  const Reference r(SplineReference{{{0, q(0)}, {0.3, q(0.3)}, {0.7, q(0.7)}, {1, q(1)}}});
  for (double t : {0.1, 0.45, 0.8, 0.99}) {
    EXPECT_NEAR(r.at(t).qd, q(t), 1e-14) << t;
    EXPECT_NEAR(r.at(t).dqd, 6 * t - 6 * t * t, 1e-13) << t;
    EXPECT_NEAR(r.at(t).ddqd, 6 - 12 * t, 1e-12) << t;
  }
}

TEST(SplineReference, RefusesFewerThanTwoPointsAndTimesThatDoNotIncrease) {
  EXPECT_THROW(Reference(SplineReference{{{1, 0}}}), std::invalid_argument);
  EXPECT_THROW(Reference(SplineReference{{{1, 0}, {1, 1}}}), std::invalid_argument);
  EXPECT_THROW(Reference(SplineReference{{{1, 0}, {2, 1}, {1.5, 0}}}), std::invalid_argument);
}

TEST(SmoothReferences, BreakpointsAreWhereTheAccelerationSteps) {
  // The trapezoid's four phase changes (start 2, ramps of 0.5 s, cruise 1.5 s), the spline's two
  // ends; a quintic's acceleration is continuous (0 at both ends), a step's jump is one.
  EXPECT_EQ(Reference(TrapezoidReference{0.1, 1.1, 2.0, 0.5, 1.0}).breakpoints(),
            (std::vector<double>{2.0, 2.5, 4.0, 4.5}));
  EXPECT_EQ(Reference(SplineReference{{{1, 0}, {2, 1}, {3, 0.5}}}).breakpoints(),
            (std::vector<double>{1.0, 3.0}));
  EXPECT_TRUE(Reference(QuinticReference{0, 1, 1, 2}).breakpoints().empty());
  EXPECT_EQ(Reference(StepReference{1, 2, 0}).breakpoints(), (std::vector<double>{2.0}));
  // The spline's acceleration at its ends is not 0 (a clamped cubic's is not), so it steps there.
  const Reference s(SplineReference{{{1, 0}, {2, 1}, {3, 0.5}}});
  EXPECT_GT(std::abs(s.at(1.0).ddqd), 1.0);
}

}  // namespace
}  // namespace spacearm::control
