// Trapezoid integrals, edge responses, tracking, variation and recovery on sampled series.
#include "sim/Metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace spacearm::sim {

namespace {

void checkSizes(const Series& t, const Series& x, const char* what) {
  if (t.size() != x.size())
    throw std::invalid_argument(std::string("metrics: ") + what + " has " +
                                std::to_string(x.size()) + " samples for " +
                                std::to_string(t.size()) + " times");
}

// int f(t_i) dt by the trapezoid rule, f given by sample index.
template <class F>
double trapezoid(const Series& t, F f) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) sum += 0.5 * (t[i + 1] - t[i]) * (f(i) + f(i + 1));
  return sum;
}

// The fraction s in (0, 1] of the segment a -> b (|a| >= band > |b|) where |x| falls to band.
double bandCrossing(double a, double b, double band) {
  const double target = a > 0 ? band : -band;
  return (a - target) / (a - b);
}

// Last index in [first, last) whose |deviation| is at or above the band, or `last` if none.
template <class Dev>
std::size_t lastOutside(std::size_t first, std::size_t last, Dev dev, double band) {
  for (std::size_t i = last; i > first; --i)
    if (std::abs(dev(i - 1)) >= band) return i - 1;
  return last;
}

}  // namespace

double integralAbsoluteError(const Series& t, const Series& e) {
  checkSizes(t, e, "the error");
  return trapezoid(t, [&](std::size_t i) { return std::abs(e[i]); });
}

double integralSquaredError(const Series& t, const Series& e) {
  checkSizes(t, e, "the error");
  return trapezoid(t, [&](std::size_t i) { return e[i] * e[i]; });
}

double integralTimeAbsoluteError(const Series& t, const Series& e) {
  checkSizes(t, e, "the error");
  return trapezoid(t, [&](std::size_t i) { return t[i] * std::abs(e[i]); });
}

std::optional<EdgeResponse> edgeResponse(const Series& t, const Series& q,
                                         const control::ReferenceEdge& edge, double window_end,
                                         double band) {
  checkSizes(t, q, "the joint angle");
  const double size = edge.size();
  if (size == 0 || !std::isfinite(size)) return std::nullopt;
  const auto first =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), edge.time) - t.begin());
  const auto last =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), window_end) - t.begin());
  if (first >= last) return std::nullopt;

  const double direction = size > 0 ? 1.0 : -1.0;
  const double magnitude = std::abs(size);
  EdgeResponse r;
  // From the edge's end on: while a motion moves, its own path may pass `to` (a spline through a
  // higher point); how far q lags or leads it then is the tracking error's matter.
  const auto rest =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), edge.end()) - t.begin());
  double excursion = 0;
  for (std::size_t i = std::max(first, rest); i < last; ++i)
    excursion = std::max(excursion, direction * (q[i] - edge.to));
  r.overshoot_percent = 100.0 * excursion / magnitude;

  const double tolerance = band * magnitude;
  const auto dev = [&](std::size_t i) { return q[i] - edge.to; };
  const std::size_t k = lastOutside(first, last, dev, tolerance);
  if (k == last)
    r.settling_time = 0.0;
  else if (k + 1 < last)
    // Counted from the end of a motion (a jump's end is its time); 0 if within the band by then.
    r.settling_time = std::max(
        0.0, t[k] + bandCrossing(dev(k), dev(k + 1), tolerance) * (t[k + 1] - t[k]) - edge.end());
  return r;
}

std::optional<TrackingError> trackingError(const Series& t, const Series& e, double from,
                                           double to) {
  checkSizes(t, e, "the error");
  const auto first =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from) - t.begin());
  const auto last = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), to) - t.begin());
  if (last < first + 2 || !(t[last - 1] > t[first])) return std::nullopt;
  TrackingError r;
  double squares = 0;
  for (std::size_t i = first; i < last; ++i) {
    r.max_abs = std::max(r.max_abs, std::abs(e[i]));
    if (i + 1 < last) squares += 0.5 * (t[i + 1] - t[i]) * (e[i] * e[i] + e[i + 1] * e[i + 1]);
  }
  r.rms = std::sqrt(squares / (t[last - 1] - t[first]));
  return r;
}

std::optional<WorstEdgeResponse> worstEdgeResponse(const Series& t, const Series& q,
                                                   const std::vector<control::ReferenceEdge>& edges,
                                                   double end_time, double band) {
  std::optional<WorstEdgeResponse> worst;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double window_end =
        k + 1 < edges.size() ? edges[k + 1].time
                             : std::nextafter(end_time, std::numeric_limits<double>::infinity());
    const auto r = edgeResponse(t, q, edges[k], window_end, band);
    if (!r) continue;
    if (!worst) {
      worst = WorstEdgeResponse{*r, k, k};
      continue;
    }
    if (r->overshoot_percent > worst->worst.overshoot_percent) {
      worst->worst.overshoot_percent = r->overshoot_percent;
      worst->overshoot_edge = k;
    }
    const auto& best_so_far = worst->worst.settling_time;
    if (best_so_far && (!r->settling_time || *r->settling_time > *best_so_far)) {
      worst->worst.settling_time = r->settling_time;
      worst->settling_edge = k;
    }
  }
  return worst;
}

std::optional<double> tailError(const Series& t, const Series& e, double since, double fraction) {
  checkSizes(t, e, "the error");
  if (t.empty()) return std::nullopt;
  const double from = t.back() - fraction * (t.back() - since);
  double m = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) m = std::max(m, std::abs(e[i]));
  return m;
}

double peakAbs(const Series& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

std::optional<double> finalValue(const Series& x) {
  if (x.empty()) return std::nullopt;
  return x.back();
}

double controlEffort(const Series& t, const std::vector<Series>& tau) {
  double sum = 0;
  for (const Series& x : tau) sum += integralSquaredError(t, x);
  return sum;
}

double totalVariation(const Series& t, const Series& x, const std::vector<double>& jump_times) {
  checkSizes(t, x, "the signal");
  std::vector<double> jumps(jump_times);
  std::sort(jumps.begin(), jumps.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const auto j = std::lower_bound(jumps.begin(), jumps.end(), t[i]);
    if (j != jumps.end() && *j <= t[i + 1]) continue;
    sum += std::abs(x[i + 1] - x[i]);
  }
  return sum;
}

std::optional<double> peakAbsAfter(const Series& t, const Series& x, double t0) {
  checkSizes(t, x, "the signal");
  std::optional<double> m;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) m = std::max(m.value_or(0.0), std::abs(x[i]));
  return m;
}

std::optional<double> recoveryTime(const Series& t, const Series& e, double t0, double threshold) {
  checkSizes(t, e, "the error");
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t0) - t.begin());
  const std::size_t last = t.size();
  if (first >= last) return std::nullopt;
  const auto dev = [&](std::size_t i) { return e[i]; };
  const std::size_t k = lastOutside(first, last, dev, threshold);
  if (k == last) return 0.0;
  if (k + 1 == last) return std::nullopt;
  return t[k] + bandCrossing(e[k], e[k + 1], threshold) * (t[k + 1] - t[k]) - t0;
}

namespace {

// The part [lo, hi] of [0, 1] where a + (b - a) u > 0 (lo >= hi: none).
void positivePart(double a, double b, double& lo, double& hi) {
  if (a > 0 && b > 0) {
    lo = 0, hi = 1;
  } else if (a > 0) {  // falls to b <= 0
    lo = 0, hi = a / (a - b);
  } else if (b > 0) {  // rises from a <= 0
    lo = a / (a - b), hi = 1;
  } else {  // neither end positive (or not a number)
    lo = 1, hi = 0;
  }
}

}  // namespace

double durationWherePositive(const Series& t, const SampleMargin& g) {
  double sum = 0, lo = 0, hi = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    positivePart(g(i), g(i + 1), lo, hi);
    if (hi > lo) sum += (hi - lo) * (t[i + 1] - t[i]);
  }
  return sum;
}

std::optional<double> shareOfDurationWherePositive(const Series& t, const SampleMargin& outer,
                                                   const SampleMargin& inner) {
  double total = 0, both = 0, lo = 0, hi = 0, lo_in = 0, hi_in = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    positivePart(outer(i), outer(i + 1), lo, hi);
    if (!(hi > lo)) continue;
    const double h = t[i + 1] - t[i];
    total += (hi - lo) * h;
    positivePart(inner(i), inner(i + 1), lo_in, hi_in);
    const double from = std::max(lo, lo_in), to = std::min(hi, hi_in);
    if (to > from) both += (to - from) * h;
  }
  if (!(total > 0)) return std::nullopt;
  return both / total;
}

}  // namespace spacearm::sim
