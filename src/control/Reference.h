// Desired trajectories of one active joint: step, pulse, sinusoid, piecewise constant.
#pragma once

#include <variant>
#include <vector>

namespace spacearm::control {

// q_d, dq_d, ddq_d at one instant.
struct ReferenceSample {
  double qd = 0.0;
  double dqd = 0.0;
  double ddqd = 0.0;
};

// A jump of a piecewise-constant reference, from its value before to its value after `time`.
struct ReferenceEdge {
  double time = 0.0;
  double from = 0.0;
  double to = 0.0;

  double size() const { return to - from; }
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
// and have dq_d = ddq_d = 0 everywhere (the jumps are not differentiated).
class Reference {
 public:
  using Shape =
      std::variant<StepReference, PulseReference, SinusoidReference, PiecewiseConstantReference>;

  Reference(StepReference step);    // NOLINT: implicit on purpose, so a list of shapes converts
  Reference(PulseReference pulse);  // NOLINT
  Reference(SinusoidReference sinusoid);        // NOLINT
  Reference(PiecewiseConstantReference holds);  // NOLINT (throws if times decrease or are NaN)

  ReferenceSample at(double t) const;

  // The jumps, in time order (only those that change the value; none for a sinusoid).
  std::vector<ReferenceEdge> edges() const;

  const Shape& shape() const { return shape_; }

 private:
  Shape shape_;
};

}  // namespace spacearm::control
