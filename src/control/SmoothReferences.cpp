// Sampling the rest-to-rest trajectories: closed forms for the quintic and the trapezoid, the
// clamped spline's knot accelerations by one tridiagonal solve.
#include "control/SmoothReferences.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spacearm::control {

ReferenceSample quinticAt(const QuinticReference& r, double t) {
  if (t < r.start) return {r.initial, 0, 0};
  if (t >= r.end) return {r.value, 0, 0};
  const double T = r.end - r.start, D = r.value - r.initial, s = (t - r.start) / T;
  const double s2 = s * s, s3 = s2 * s;
  return {r.initial + D * s3 * (10 - 15 * s + 6 * s2), D / T * 30 * s2 * (1 - 2 * s + s2),
          D / (T * T) * 60 * s * (1 - 3 * s + 2 * s2)};
}

TrapezoidTiming trapezoidTiming(const TrapezoidReference& r) {
  const double d = std::abs(r.value - r.initial), v = r.max_rate, a = r.max_acceleration;
  if (d == 0) return {};
  // The triangle reaches sqrt(a d) at half way; max_rate caps it.
  if (d <= v * v / a) {
    const double ramp = std::sqrt(d / a);
    return {ramp, 0.0, a * ramp};
  }
  return {v / a, d / v - v / a, v};
}

ReferenceSample trapezoidAt(const TrapezoidReference& r, double t) {
  const TrapezoidTiming p = trapezoidTiming(r);
  const double tau = t - r.start;
  if (tau < 0 || p.duration() == 0) return {tau < 0 ? r.initial : r.value, 0, 0};
  if (tau >= p.duration()) return {r.value, 0, 0};
  const double sign = r.value > r.initial ? 1.0 : -1.0, a = r.max_acceleration;
  if (tau < p.ramp) return {r.initial + sign * 0.5 * a * tau * tau, sign * a * tau, sign * a};
  if (tau < p.ramp + p.cruise)
    return {r.initial + sign * (0.5 * a * p.ramp * p.ramp + p.peak_rate * (tau - p.ramp)),
            sign * p.peak_rate, 0};
  // Measured back from the end, so that the last phase lands on `value` exactly.
  const double left = p.duration() - tau;
  return {r.value - sign * 0.5 * a * left * left, sign * a * left, -sign * a};
}

ClampedCubicSpline::ClampedCubicSpline(const SplineReference& r) {
  const std::size_t n = r.points.size();
  if (n < 2) throw std::invalid_argument("spline reference: needs at least two points");
  for (const auto& p : r.points) {
    if (!std::isfinite(p.time) || !std::isfinite(p.value))
      throw std::invalid_argument("spline reference: a point is not finite");
    if (!t_.empty() && !(p.time > t_.back()))
      throw std::invalid_argument("spline reference: point times must increase");
    t_.push_back(p.time);
    q_.push_back(p.value);
  }
  // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i - slope_{i-1}), with the
  // end rows for a zero rate at both ends (slope_{-1} = slope_{n-1} = 0, h_{-1} = h_{n-1} = 0).
  std::vector<double> h(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    slope[i] = (q_[i + 1] - q_[i]) / h[i];
  }
  std::vector<double> lower(n, 0), diag(n, 0), upper(n, 0), rhs(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double h_left = i > 0 ? h[i - 1] : 0, h_right = i + 1 < n ? h[i] : 0;
    const double s_left = i > 0 ? slope[i - 1] : 0, s_right = i + 1 < n ? slope[i] : 0;
    lower[i] = h_left;
    diag[i] = 2 * (h_left + h_right);
    upper[i] = h_right;
    rhs[i] = 6 * (s_right - s_left);
  }
  // Thomas algorithm: the system is strictly diagonally dominant.
  for (std::size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m_.assign(n, 0);
  m_[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
}

ReferenceSample ClampedCubicSpline::at(double t) const {
  if (t < t_.front()) return {q_.front(), 0, 0};
  if (t >= t_.back()) return {q_.back(), 0, 0};
  const auto i =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const double A = (t_[i + 1] - t) / h, B = (t - t_[i]) / h;
  const double Mi = m_[i], Mj = m_[i + 1];
  return {A * q_[i] + B * q_[i + 1] + ((A * A * A - A) * Mi + (B * B * B - B) * Mj) * h * h / 6,
          (q_[i + 1] - q_[i]) / h - (3 * A * A - 1) / 6 * h * Mi + (3 * B * B - 1) / 6 * h * Mj,
          A * Mi + B * Mj};
}

}  // namespace spacearm::control
