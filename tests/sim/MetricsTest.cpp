// Metrics on signals whose values are known by hand: first-order and underdamped second-order
// step responses, a ramp, a square wave, an exponential recovery.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "sim/Metrics.h"

namespace spacearm::sim {
namespace {

const double kPi = std::acos(-1.0);

// t_i = t0 + i h for i = 0..n (h a power of 2 keeps every sample time exact).
Series grid(double t0, double h, int n) {
  Series t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = t0 + i * h;
  return t;
}

Series sample(const Series& t, const std::function<double(double)>& f) {
  Series x(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) x[i] = f(t[i]);
  return x;
}

// Unit step response of zeta, wn (0 < zeta < 1), starting at t0.
double underdamped(double t, double zeta, double wn) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * wn * t) *
                 (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

TEST(Metrics, FirstOrderStepResponse) {
  const double T = 0.5, h = 1.0 / 1024, H = 20;
  const Series t = grid(0, h, static_cast<int>(H / h));
  const Series q = sample(t, [&](double s) { return 1 - std::exp(-s / T); });
  const Series e = sample(t, [&](double s) { return std::exp(-s / T); });
  // Trapezoid rule = integral + h^2/12 (f'(H) - f'(0)) + O(h^4) (Euler-Maclaurin).
  EXPECT_NEAR(integralAbsoluteError(t, e), T * (1 - std::exp(-H / T)) + h * h / (12 * T), 1e-11);
  EXPECT_NEAR(integralAbsoluteError(t, e), T, 1e-6);  // IAE = T for a long horizon
  EXPECT_NEAR(integralSquaredError(t, e), T / 2 + h * h / (6 * T), 1e-11);

  const auto r = edgeResponse(t, q, {0.0, 0.0, 1.0}, H + 1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->overshoot_percent, 0.0);
  ASSERT_TRUE(r->settling_time.has_value());
  EXPECT_NEAR(*r->settling_time, T * std::log(50.0), 1e-6);
}

TEST(Metrics, RampItaeHasTheClosedForm) {
  // e = -a t on [0, T]: ITAE = a T^3 / 3; the trapezoid rule adds exactly h^2/12 (2 a T) for a
  // quadratic integrand.
  const double a = 0.7, T = 3, h = 1.0 / 256;
  const Series t = grid(0, h, static_cast<int>(T / h));
  const Series e = sample(t, [&](double s) { return -a * s; });
  EXPECT_NEAR(integralTimeAbsoluteError(t, e), a * T * T * T / 3 + h * h / 12 * 2 * a * T, 1e-12);
  EXPECT_NEAR(integralAbsoluteError(t, e), a * T * T / 2, 1e-12);  // linear: trapezoid exact
}

TEST(Metrics, UnderdampedOvershootAndSettling) {
  const double zeta = 0.3, wn = 2, h = 1.0 / 8192, H = 20;
  const Series t = grid(0, h, static_cast<int>(H / h));
  const Series q = sample(t, [&](double s) { return underdamped(s, zeta, wn); });
  const auto r = edgeResponse(t, q, {0.0, 0.0, 1.0}, H + 1);
  ASSERT_TRUE(r.has_value());
  const double expected = 100 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(r->overshoot_percent, expected, 1e-5);

  // Settling: at t_s the analytic response is on the 2 % band, and inside it from there on.
  ASSERT_TRUE(r->settling_time.has_value());
  const double ts = *r->settling_time;
  EXPECT_NEAR(std::abs(underdamped(ts, zeta, wn) - 1), 0.02, 1e-7);
  for (double s = ts + 1e-4; s < H; s += 1e-3)
    ASSERT_LT(std::abs(underdamped(s, zeta, wn) - 1), 0.02);
  // ... and the envelope bound exp(-zeta wn t) / sqrt(1 - zeta^2) = 0.02 is an upper bound.
  EXPECT_LT(ts, std::log(50 / std::sqrt(1 - zeta * zeta)) / (zeta * wn));
}

TEST(Metrics, FallingEdgeOvershootIsMeasuredDownwards) {
  // 0.5 -> 0 at t = 25 with the same underdamped shape: the undershoot below 0 is the overshoot.
  const double zeta = 0.5, wn = 3, h = 1.0 / 4096;
  const Series t = grid(25, h, static_cast<int>(15 / h));
  const Series q = sample(t, [&](double s) { return 0.5 - 0.5 * underdamped(s - 25, zeta, wn); });
  const auto r = edgeResponse(t, q, {25.0, 0.5, 0.0}, 41);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->overshoot_percent, 100 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)), 1e-5);
}

TEST(Metrics, WorstEdgeOfAPulse) {
  // First-order rise at 5 s (no overshoot), underdamped fall at 25 s (16.3 % overshoot).
  const double T = 0.5, zeta = 0.5, wn = 3, h = 1.0 / 1024;
  const Series t = grid(0, h, 40 * 1024);
  const Series q = sample(t, [&](double s) {
    if (s < 5) return 0.0;
    if (s < 25) return 0.5 * (1 - std::exp(-(s - 5) / T));
    const double at25 = 0.5 * (1 - std::exp(-20 / T));
    return at25 * (1 - underdamped(s - 25, zeta, wn));
  });
  const std::vector<control::ReferenceEdge> edges = {{5, 0, 0.5}, {25, 0.5, 0}};
  const auto w = worstEdgeResponse(t, q, edges, 40);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->overshoot_edge, 1u);
  EXPECT_NEAR(w->worst.overshoot_percent, 100 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)),
              1e-4);
  ASSERT_TRUE(w->worst.settling_time.has_value());
  // The underdamped fall settles later than T ln 50 = 1.96 s? Its envelope says ~2.7 s at most.
  const auto fall = edgeResponse(t, q, edges[1], 41);
  const auto rise = edgeResponse(t, q, edges[0], 25);
  ASSERT_TRUE(fall && rise && fall->settling_time && rise->settling_time);
  EXPECT_NEAR(*rise->settling_time, T * std::log(50.0), 1e-6);
  EXPECT_EQ(*w->worst.settling_time, std::max(*fall->settling_time, *rise->settling_time));
  EXPECT_EQ(w->settling_edge, *fall->settling_time > *rise->settling_time ? 1u : 0u);

  // Cutting the run at 26 s: the fall has not settled, so it is the worst.
  const auto cut = worstEdgeResponse(t, q, edges, 26);
  ASSERT_TRUE(cut.has_value());
  EXPECT_FALSE(cut->worst.settling_time.has_value());
  EXPECT_EQ(cut->settling_edge, 1u);
}

TEST(Metrics, EdgeResponseDoesNotApply) {
  const Series t = grid(0, 0.5, 10), q(t.size(), 0.0);
  EXPECT_FALSE(edgeResponse(t, q, {1, 0.3, 0.3}, 5).has_value());  // zero size
  EXPECT_FALSE(edgeResponse(t, q, {7, 0, 1}, 9).has_value());      // no samples
  EXPECT_FALSE(worstEdgeResponse(t, q, {}, 5).has_value());
  const auto r = edgeResponse(t, q, {1, 0, 1}, 6);  // never reaches the band
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->settling_time.has_value());
  EXPECT_EQ(r->overshoot_percent, 0.0);
  EXPECT_THROW(integralAbsoluteError(t, Series(3, 0.0)), std::invalid_argument);
}

TEST(Metrics, TailErrorIsTheMaxOverTheLastTenthSinceTheChange) {
  const double h = 1.0 / 64;
  const Series t = grid(0, h, 20 * 64);
  const Series e = sample(t, [](double s) { return -std::exp(-s); });
  ASSERT_TRUE(tailError(t, e, 0.0).has_value());
  // From 0 to 20 s: the last 2 s, from t = 18.
  EXPECT_DOUBLE_EQ(*tailError(t, e, 0.0), std::exp(-18.0));
  // A change at 10 s: the last tenth of 10 s is from 19 s; half of 20 s from 10 s.
  EXPECT_DOUBLE_EQ(*tailError(t, e, 10.0), std::exp(-19.0));
  EXPECT_DOUBLE_EQ(*tailError(t, e, 0.0, 0.5), std::exp(-10.0));
  EXPECT_FALSE(tailError({}, {}, 0.0).has_value());
}

TEST(Metrics, PeakFinalAndEffort) {
  const double h = 2 * kPi / 1000;
  const Series t = grid(0, h, 1000);
  const Series s = sample(t, [](double x) { return 3 * std::sin(x); });
  const Series c = sample(t, [](double x) { return 3 * std::cos(x); });
  EXPECT_NEAR(peakAbs(s), 3.0, 1e-5);
  EXPECT_DOUBLE_EQ(peakAbs({0.5, -2.5, 1.0}), 2.5);
  EXPECT_EQ(peakAbs({}), 0.0);
  EXPECT_DOUBLE_EQ(*finalValue({1, 2, -4}), -4.0);
  EXPECT_FALSE(finalValue({}).has_value());
  // tau^T tau = 9 at every sample: the trapezoid rule is exact.
  EXPECT_NEAR(controlEffort(t, {s, c}), 9 * 2 * kPi, 1e-11);
}

TEST(Metrics, SquareWaveTotalVariation) {
  // A = 0.8, period 1, edges every 0.5 s, on [0, 4): 7 edges of size 2A.
  const double A = 0.8, h = 1.0 / 64;
  const Series t = grid(0, h, 4 * 64 - 1);
  // +A until shift + 0.5, then alternating every 0.5 s: edges at shift + 0.5 k, k = 1..7.
  const auto square = [A](double s, double shift) {
    const int k = std::max(0, static_cast<int>(std::floor((s - shift) / 0.5)));
    return k % 2 == 0 ? A : -A;
  };
  for (double shift : {0.0, 1.0 / 128}) {  // jumps on a sample, and between samples
    const Series x = sample(t, [&](double s) { return square(s, shift); });
    std::vector<double> jumps;
    for (int k = 1; k <= 7; ++k) jumps.push_back(0.5 * k + shift);
    EXPECT_NEAR(totalVariation(t, x), 7 * 2 * A, 1e-12);
    EXPECT_NEAR(totalVariation(t, x, jumps), 0.0, 1e-12);
    EXPECT_NEAR(totalVariation(t, x, {jumps[6], jumps[1], jumps[3]}), 4 * 2 * A, 1e-12);
  }
  // Adding a ramp c t: with the jumps (between samples) excluded, exactly the 7 increments that
  // hold a jump are left out, the other increments contribute c h each.
  const double c = 0.3, shift = 1.0 / 128;
  const Series y = sample(t, [&](double s) { return c * s + square(s, shift); });
  std::vector<double> jumps;
  for (int k = 1; k <= 7; ++k) jumps.push_back(0.5 * k + shift);
  const double increments = static_cast<double>(t.size() - 1);
  EXPECT_NEAR(totalVariation(t, y, jumps), c * h * (increments - 7), 1e-12);
}

TEST(Metrics, DisturbanceRecovery) {
  // e = 0 before 20 s, then A exp(-(t - 20) / tau): peak A, |e| < 1e-3 from tau ln(A / 1e-3).
  const double A = 0.05, tau = 0.8, h = 1.0 / 2048;
  const Series t = grid(0, h, 40 * 2048);
  const Series e =
      sample(t, [&](double s) { return s < 20 ? 0.0 : -A * std::exp(-(s - 20) / tau); });
  EXPECT_DOUBLE_EQ(*peakAbsAfter(t, e, 20), A);
  EXPECT_EQ(*peakAbsAfter(t, e, 10), A);
  EXPECT_FALSE(peakAbsAfter(t, e, 41).has_value());
  ASSERT_TRUE(recoveryTime(t, e, 20, 1e-3).has_value());
  EXPECT_NEAR(*recoveryTime(t, e, 20, 1e-3), tau * std::log(A / 1e-3), 1e-6);
  EXPECT_EQ(*recoveryTime(t, e, 20, 1.0), 0.0);             // never above the threshold
  EXPECT_FALSE(recoveryTime(t, e, 20, 1e-13).has_value());  // 7e-13 at the end: still above
  EXPECT_FALSE(recoveryTime(t, e, 41, 1e-3).has_value());
}

// Margins linear in t are positive for exactly their time, wherever the samples fall.
TEST(Metrics, DurationAndShareOfPositiveMarginsAreExactForLines) {
  const double h = 1.0 / 64;
  const Series t = grid(0, h, 10 * 64);
  // 2 - |t - 4|: positive on (2, 6) (its kink at t = 4 is a sample); t - 5.1: on (5.1, 10].
  const auto outer = [&](std::size_t i) { return 2 - std::abs(t[i] - 4); };
  const auto inner = [&](std::size_t i) { return t[i] - 5.1; };
  EXPECT_NEAR(durationWherePositive(t, outer), 4, 1e-12);
  EXPECT_NEAR(durationWherePositive(t, inner), 4.9, 1e-12);
  ASSERT_TRUE(shareOfDurationWherePositive(t, outer, inner).has_value());
  EXPECT_NEAR(*shareOfDurationWherePositive(t, outer, inner), 0.9 / 4, 1e-12);
  EXPECT_FALSE(shareOfDurationWherePositive(
                   t, [](std::size_t) { return -1.0; }, inner)
                   .has_value());
  EXPECT_NEAR(durationWherePositive(t, [](std::size_t) { return 1.0; }), 10, 1e-12);
  // Zero is not positive: a margin that only touches 0, or is 0 throughout, holds nowhere.
  EXPECT_EQ(durationWherePositive(t, [](std::size_t) { return 0.0; }), 0.0);
  EXPECT_EQ(durationWherePositive(t, [&](std::size_t i) { return -std::abs(t[i] - 3); }), 0.0);
  // Not a number holds nowhere either (the interval on each side of it).
  EXPECT_NEAR(durationWherePositive(t, [](std::size_t i) { return i == 64 ? std::nan("") : 1.0; }),
              10 - 2 * h, 1e-12);
}

// A curved margin: cos t - 1/2 is positive on [0, pi/3) and (5 pi/3, 7 pi/3) within [0, 10],
// pi in all. The chord moves each of the three crossings by at most h^2 |g''| / (8 |g'|) =
// h^2 0.5 / (8 sin(pi/3)): the error bound falls as h^2. (Counting an interval with one positive
// end as half of it, the sample-counting rule, is off by up to h / 2 per crossing.)
TEST(Metrics, DurationOfACurvedMarginConvergesAsTheSquareOfTheStep) {
  for (const double h : {1.0 / 64, 1.0 / 128, 1.0 / 256}) {
    const Series t = grid(0, h, static_cast<int>(10 / h));
    const auto g = [&](std::size_t i) { return std::cos(t[i]) - 0.5; };
    const double bound = 3 * h * h * 0.5 / (8 * std::sin(kPi / 3));
    EXPECT_NEAR(durationWherePositive(t, g), kPi, bound) << "h = " << h;
    EXPECT_GT(std::abs(durationWherePositive(t, g) - kPi), bound / 100) << "h = " << h;
  }
}

TEST(Metrics, AMotionSettlesFromItsEndAndOvershootsBeyondItsEndValue) {
  // A motion 0 -> 1 over [1, 3]: q ramps to 1.05 at 3 s, stays until 4 s, then decays to 1 with
  // time constant 0.5. Outside the 2 % band until 4 + 0.5 ln(0.05 / 0.02): settling counts from
  // the motion's end (3 s), overshoot is the 5 % past its end value.
  const double h = 1.0 / 1024, tau = 0.5;
  const Series t = grid(0, h, 10 * 1024);
  const Series q = sample(t, [&](double s) {
    if (s < 1) return 0.0;
    if (s < 3) return 1.05 * (s - 1) / 2;
    if (s < 4) return 1.05;
    return 1 + 0.05 * std::exp(-(s - 4) / tau);
  });
  const control::ReferenceEdge motion{1.0, 0.0, 1.0, 2.0};
  const auto r = edgeResponse(t, q, motion, 11);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->overshoot_percent, 5.0, 1e-12);
  ASSERT_TRUE(r->settling_time.has_value());
  EXPECT_NEAR(*r->settling_time, 1 + tau * std::log(2.5), 1e-6);
  // A path that itself passes `to` while it moves is no overshoot: only from the end on counts.
  const Series past = sample(t, [](double s) { return s < 3 ? 1.5 * std::sin(s) : 1.01; });
  EXPECT_NEAR(edgeResponse(t, past, motion, 11)->overshoot_percent, 1.0, 1e-12);
  // Within the band by its end for good: 0, not a negative time.
  const Series exact = sample(t, [](double s) { return std::clamp((s - 1) / 2, 0.0, 1.0); });
  EXPECT_EQ(edgeResponse(t, exact, motion, 11)->settling_time, 0.0);
}

TEST(Metrics, TrackingErrorIsTheLargestAndTheRmsErrorOverTheMotion) {
  // e = t - 2 on [2, 5] (and 10 elsewhere, left out): max |e| = 3; RMS = sqrt(int_0^3 s^2 ds / 3)
  // = sqrt(3), the trapezoid rule adding h^2/12 (2 s)|_0^3 / 3 = h^2 / 6 to the mean square.
  const double h = 1.0 / 256;
  const Series t = grid(0, h, 8 * 256);
  const Series e = sample(t, [](double s) { return s < 2 || s > 5 ? 10.0 : s - 2; });
  const auto r = trackingError(t, e, 2.0, 5.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->max_abs, 3.0);
  EXPECT_NEAR(r->rms, std::sqrt(3 + h * h / 6), 1e-12);
  EXPECT_FALSE(trackingError(t, e, 9.0, 12.0).has_value());  // no samples
}

}  // namespace
}  // namespace spacearm::sim
