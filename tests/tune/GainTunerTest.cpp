// The gain tuner on plain functions whose optimum is known: in the box, on a constraint, held.
#include <gtest/gtest.h>

#include <cmath>

#include "tune/GainTuner.h"

namespace spacearm::tune {
namespace {

// (x - 0.3)^2 + 1 on [0, 1]: the minimum 1 at x = 0.3.
TuneProblem parabola() {
  TuneProblem p;
  p.lower = {0};
  p.upper = {1};
  p.evaluations = 120;
  p.evaluate = [](const std::vector<double>& x) {
    return Evaluation{true, (x[0] - 0.3) * (x[0] - 0.3) + 1, {}};
  };
  return p;
}

TEST(GainTuner, FindsTheMinimumOfAParabola) {
  const TuneResult r = tune(parabola());
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 0.3, 1e-5);
  EXPECT_NEAR(r.best.objective, 1.0, 1e-10);
  EXPECT_LE(r.evaluations, 120);
  EXPECT_EQ(r.evaluations, r.global_evaluations + r.polish_evaluations);
  EXPECT_EQ(r.global_algorithm.find("ISRES") != std::string::npos, true) << r.global_algorithm;
  EXPECT_EQ(r.polish_algorithm.find("COBYLA") != std::string::npos, true) << r.polish_algorithm;
}

// Minimise (x - 0.8)^2 + (y - 0.7)^2 on [0, 1]^2 under x + y <= 1: the optimum is on the line,
// the projection of (0.8, 0.7) onto it, (0.55, 0.45), where the objective is 2 * 0.25^2.
TEST(GainTuner, LandsOnABindingConstraint) {
  TuneProblem p;
  p.lower = {0, 0};
  p.upper = {1, 1};
  p.constraint_count = 1;
  p.evaluations = 300;
  p.evaluate = [](const std::vector<double>& x) {
    const double f = (x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.7) * (x[1] - 0.7);
    return Evaluation{true, f, {x[0] + x[1] - 1}};
  };
  const TuneResult r = tune(p);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 0.55, 1e-4);
  EXPECT_NEAR(r.x[1], 0.45, 1e-4);
  EXPECT_LE(r.x[0] + r.x[1], 1.0);
  EXPECT_NEAR(r.best.objective, 0.125, 1e-6);
}

// The same problem and seed give the same points and the same evaluations, bit for bit; another
// seed takes another path through the global stage.
TEST(GainTuner, IsDeterministicBySeed) {
  std::vector<std::vector<double>> seen[3];
  auto run = [&](std::uint64_t seed, int slot) {
    TuneProblem p;
    p.lower = {0, 0, 1};
    p.upper = {1, 1, 3};
    p.constraint_count = 1;
    p.evaluations = 150;
    p.seed = seed;
    p.evaluate = [&, slot](const std::vector<double>& x) {
      seen[slot].push_back(x);
      const double f = std::sin(5 * x[0]) + std::cos(3 * x[1]) * x[2];
      return Evaluation{true, f, {x[0] - 0.9}};
    };
    return tune(p);
  };
  const TuneResult a = run(7, 0), b = run(7, 1), c = run(8, 2);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.best.objective, b.best.objective);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_NE(seen[0], seen[2]);
}

// A variable whose bounds meet is held at them and costs the search nothing; with none free the
// one point is evaluated once.
TEST(GainTuner, HoldsAVariableWhoseBoundsMeet) {
  TuneProblem p = parabola();
  p.lower = {0, 0.25};
  p.upper = {1, 0.25};
  p.evaluate = [](const std::vector<double>& x) {
    EXPECT_EQ(x[1], 0.25);
    return Evaluation{true, (x[0] - 0.3) * (x[0] - 0.3) + x[1], {}};
  };
  const TuneResult r = tune(p);
  EXPECT_NEAR(r.x[0], 0.3, 1e-5);
  EXPECT_EQ(r.x[1], 0.25);
  p.lower = p.upper = {0.5, 0.25};
  const TuneResult one = tune(p);
  EXPECT_EQ(one.evaluations, 1);
  EXPECT_EQ(one.x, (std::vector<double>{0.5, 0.25}));
}

// Failed evaluations are infeasible points, not the end: the search goes round them.
TEST(GainTuner, TakesFailedEvaluationsAsInfeasible) {
  TuneProblem p = parabola();
  p.evaluate = [](const std::vector<double>& x) {
    if (x[0] > 0.6) return Evaluation{};  // "diverged"
    return Evaluation{true, (x[0] - 0.3) * (x[0] - 0.3) + 1, {}};
  };
  const TuneResult r = tune(p);
  ASSERT_TRUE(r.feasible);
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_NEAR(r.x[0], 0.3, 1e-4);
}

// The start is the first point evaluated (clamped into the box): the result is never worse.
TEST(GainTuner, StartsFromTheGivenPoint) {
  TuneProblem p = parabola();
  std::vector<double> first;
  p.start = {0.9};
  p.evaluations = 10;
  p.evaluate = [&](const std::vector<double>& x) {
    if (first.empty()) first = x;
    return Evaluation{true, (x[0] - 0.3) * (x[0] - 0.3) + 1, {}};
  };
  const TuneResult r = tune(p);
  EXPECT_EQ(first, (std::vector<double>{0.9}));
  EXPECT_LE(r.best.objective, 1.36);
  first.clear();
  p.start = {7};
  tune(p);
  EXPECT_EQ(first, (std::vector<double>{1.0}));
}

TEST(GainTuner, OrdersFeasibleBeforeInfeasible) {
  const Evaluation feasible{true, 5, {-1}}, low_but_infeasible{true, 1, {0.5}},
      less_infeasible{true, 9, {0.1}}, failed{};
  EXPECT_TRUE(better(feasible, low_but_infeasible));
  EXPECT_FALSE(better(low_but_infeasible, feasible));
  EXPECT_TRUE(better(less_infeasible, low_but_infeasible));
  EXPECT_TRUE(better(low_but_infeasible, failed));
  EXPECT_EQ(violation(failed), INFINITY);
  EXPECT_EQ(violation(low_but_infeasible), 0.5);
}

TEST(GainTuner, RefusesABadProblem) {
  TuneProblem p = parabola();
  p.lower = {2};
  EXPECT_THROW(tune(p), std::invalid_argument);
  p = parabola();
  p.evaluations = 1;
  EXPECT_THROW(tune(p), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::tune
