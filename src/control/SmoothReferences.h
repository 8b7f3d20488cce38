// Rest-to-rest joint trajectories: quintic polynomial, trapezoidal rate, clamped cubic spline.
#pragma once

#include <vector>

#include "control/ReferenceSample.h"

namespace spacearm::control {

// From `initial` (at rest) to `value` (at rest) over [start, end], along
// q = initial + (value - initial) (10 s^3 - 15 s^4 + 6 s^5), s = (t - start) / (end - start);
// `initial` before start, `value` from end on. Needs end > start.
struct QuinticReference {
  double initial = 0.0;
  double value = 1.0;
  double start = 0.0;
  double end = 1.0;
};
ReferenceSample quinticAt(const QuinticReference& r, double t);

// From `initial` to `value` from `start` on, the rate rising at max_acceleration to max_rate,
// cruising, and falling at max_acceleration to rest: a triangle (peak sqrt(a d)) when the
// distance d is too short to reach max_rate. Needs max_rate > 0, max_acceleration > 0.
struct TrapezoidReference {
  double initial = 0.0;
  double value = 1.0;
  double start = 0.0;
  double max_rate = 1.0;          // rad/s
  double max_acceleration = 1.0;  // rad/s^2
};

// The phases of a trapezoid: rising (and falling) for `ramp`, cruising at `peak_rate` for
// `cruise` (0 for a triangle).
struct TrapezoidTiming {
  double ramp = 0.0;
  double cruise = 0.0;
  double peak_rate = 0.0;
  double duration() const { return 2 * ramp + cruise; }
};
TrapezoidTiming trapezoidTiming(const TrapezoidReference& r);
ReferenceSample trapezoidAt(const TrapezoidReference& r, double t);

// Through waypoints (t_i, q_i), times increasing, at least two: the cubic spline with continuous
// first and second derivatives whose rate is 0 at the first and the last point ("clamped"), the
// first value before the first point, the last after the last.
struct SplineReference {
  struct Point {
    double time = 0.0;
    double value = 0.0;
  };
  std::vector<Point> points;
};

// The spline of a SplineReference, its knots' second derivatives solved once.
class ClampedCubicSpline {
 public:
  // Throws std::invalid_argument for fewer than two points or times that do not increase.
  explicit ClampedCubicSpline(const SplineReference& r);
  ReferenceSample at(double t) const;
  // The second derivative at each knot.
  const std::vector<double>& knotAccelerations() const { return m_; }

 private:
  std::vector<double> t_, q_, m_;
};

}  // namespace spacearm::control
