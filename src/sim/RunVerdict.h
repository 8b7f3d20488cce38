// A run's judgement: settled, not settled, diverging, failed or open loop, from its trace and
// metrics (docs/metrics.md, "The verdict"), never from prose.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "sim/RunMetrics.h"
#include "sim/Trace.h"

namespace spacearm::sim {

enum class Verdict {
  Settled,     // every joint with a reference edge inside its 2 % band for good
  NotSettled,  // bounded, but a joint is outside its band at the end of its window
  Diverging,   // a joint's error or rate grew past the bounds below
  Bounded,     // no reference edge to settle on (a sinusoid, holds only) and not diverging
  Failed,      // the run stopped early (the numerical failure)
  OpenLoop,    // prescribed torques: nothing to judge
};

// The bounds of "diverging", per joint j. A stable loop's error stays within its start error
// plus its overshoot (an underdamped second-order step response peaks below twice the step);
// three times the largest move the reference asks for, and at least half a turn, is past any
// overshoot of a stable loop (docs/metrics.md). No fixed bound on the rates: a settled ctc run
// of the UR5-like arm peaks at 5.65 rad/s. A rate that grows geometrically with no input to drive
// it is an unstable mode, whatever its size yet: the peak |dq_j| of each of the last two quarters
// of the time since the last input change at least growth_ratio times the quarter's before (a rate
// that only ramps up from rest grows by 3/2 then 4/3 there), above growth_floor, the error not
// falling.
struct DivergenceBounds {
  double error_factor = 3.0;               // |e_j| > error_factor * span_j ...
  double error_floor = 3.141592653589793;  // ... and > error_floor (rad)
  double growth_ratio = 1.5;
  double growth_floor = 0.01;  // rad/s
};

// A joint's limits, as the model carries them (none: the flags are unknown).
using JointLimits = model::JointLimits;

struct RunVerdict {
  Verdict verdict = Verdict::OpenLoop;
  // Settled: the worst joint's settling time (from its edge, s).
  std::optional<double> settling_time_s;
  std::vector<std::string> reasons;  // one plain sentence each, why the verdict is what it is
  // Whether the controller's commanded torque passed a joint's effort limit (it is clipped
  // there unless saturation is off), a joint angle or rate its limits; nullopt when no joint has
  // such a limit.
  std::optional<bool> torque_saturated;
  std::optional<bool> limit_exceeded;
  // An end-effector task's run whose inverted Jacobian (J*, or J* P in the reaction null space)
  // fell below the damping threshold: the first time, s, and the smallest singular value over the
  // run. The damped inverse leaves the path there (docs/tasks.md).
  std::optional<double> singular_time_s, singular_sigma_min;
};

// The closed-loop verdict of a run. `full_rate` is its full-rate closed-loop record (may be
// empty for a run that failed before a row), `metrics` those computed on it.
RunVerdict judgeRun(bool ok, const std::string& failure, const Trace& full_rate,
                    const std::optional<RunMetrics>& metrics, const MetricsContext& context,
                    const std::vector<JointLimits>& limits = {},
                    const DivergenceBounds& bounds = {});

// The verdict of an open-loop run (failed when it did not complete).
RunVerdict openLoopVerdict(bool ok, const std::string& failure);

// "settled", "not settled", "diverging", "bounded", "failed", "open loop": the words shown.
std::string verdictText(Verdict v);
// "settled", "not-settled", "diverging", "bounded", "failed", "open-loop": the key in JSON, the
// CSS class suffix and the --fail-on value.
std::string verdictKey(Verdict v);

// "settled at 4.21 s", "not settled", ...: the verdict with its time; a task run that met a
// singularity adds "singular at t = 1.2 s (sigma_min = 0.012)".
std::string verdictSummary(const RunVerdict& v);

}  // namespace spacearm::sim
