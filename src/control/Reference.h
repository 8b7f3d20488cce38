// Desired trajectories of one active joint: step, pulse, sinusoid, piecewise constant, and the
// rest-to-rest trajectories of SmoothReferences.h (quintic, trapezoid, spline).
#pragma once

#include <optional>
#include <variant>
#include <vector>

#include "control/ReferenceSample.h"
#include "control/SmoothReferences.h"

namespace spacearm::control {

// A change of the reference from `from` to `to`: a jump at `time` (duration 0: a piecewise-
// constant reference's value before and after it) or a rest-to-rest motion over
// [time, time + duration].
struct ReferenceEdge {
  double time = 0.0;
  double from = 0.0;
  double to = 0.0;
  double duration = 0.0;

  double size() const { return to - from; }
  double end() const { return time + duration; }
};

// `initial` before `time`, `value` from `time` on.
struct StepReference {
  double value = 1.0;
  double time = 0.0;
  double initial = 0.0;
};

// `amplitude` on [start, end), 0 otherwise (the paper's pulse case by default).
struct PulseReference {
  double start = 5.0;
  double end = 25.0;
  double amplitude = 0.5;
};

// offset + amplitude sin(omega t + phase).
struct SinusoidReference {
  double amplitude = 1.0;
  double omega = 1.0;  // rad/s
  double phase = 0.0;  // rad
  double offset = 0.0;
};

// `initial` before the first hold; holds[k].value on [holds[k].time, holds[k+1].time).
struct PiecewiseConstantReference {
  struct Hold {
    double time = 0.0;
    double value = 0.0;
  };
  std::vector<Hold> holds;  // times non-decreasing
  double initial = 0.0;
};

// One of the shapes above. Piecewise-constant kinds (step, pulse, piecewise) are right-continuous
// and have dq_d = ddq_d = 0 everywhere (the jumps are not differentiated); the rest-to-rest kinds
// have q_d and dq_d continuous and their exact dq_d, ddq_d.
class Reference {
 public:
  using Shape =
      std::variant<StepReference, PulseReference, SinusoidReference, PiecewiseConstantReference,
                   QuinticReference, TrapezoidReference, SplineReference>;

  Reference(StepReference step);    // NOLINT: implicit on purpose, so a list of shapes converts
  Reference(PulseReference pulse);  // NOLINT
  Reference(SinusoidReference sinusoid);        // NOLINT
  Reference(PiecewiseConstantReference holds);  // NOLINT (throws if times decrease or are NaN)
  Reference(QuinticReference quintic);          // NOLINT (throws unless end > start)
  Reference(TrapezoidReference trapezoid);      // NOLINT (throws unless both limits are > 0)
  Reference(SplineReference spline);            // NOLINT (throws, see ClampedCubicSpline)

  ReferenceSample at(double t) const;

  // The jumps, in time order (only those that change the value; none for a sinusoid or a
  // rest-to-rest kind): where q_d is discontinuous.
  std::vector<ReferenceEdge> edges() const;
  // The changes to measure a response to, in time order: the jumps, and a rest-to-rest kind's
  // one motion (duration > 0, from its first to its last value; a spline's from its first point
  // to its last). None for a sinusoid.
  std::vector<ReferenceEdge> motions() const;
  // The instants, sorted, where q_d, dq_d or ddq_d jump: the jumps' times, a trapezoid's phase
  // changes (its acceleration steps), a spline's first and last point (its acceleration steps
  // to 0). The integrator stops there (a quintic's ddq_d is continuous: none).
  std::vector<double> breakpoints() const;

  const Shape& shape() const { return shape_; }

 private:
  Shape shape_;
  std::optional<ClampedCubicSpline> spline_;  // the spline of a SplineReference
};

}  // namespace spacearm::control
