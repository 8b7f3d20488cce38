// The metrics of a run that follows an end-effector task, from its task columns (docs/metrics.md).
#pragma once

#include <optional>

#include "sim/Trace.h"

namespace spacearm::sim {

struct TaskMetrics {
  // |ee - ee_d|, the plant's end effector against the desired position, m: at the end, the
  // largest, and the root mean square over the run.
  double ee_error_final = 0, ee_error_max = 0, ee_error_rms = 0;
  // The orientation error, rad (nullopt for a position task): at the end and the largest.
  std::optional<double> ee_rotation_error_final, ee_rotation_error_max;
  double base_rate_max = 0;  // max |w_base|, rad/s
  // The smallest singular value of the inverted Jacobian over the run (gjm_sigma_min), and the
  // first time it is below the damping threshold (a dynamic or algorithmic singularity: the
  // damped inverse leaves the path there); nullopt: never below it.
  double sigma_min = 0;
  std::optional<double> singular_time_s;
};

// From the columns of taskColumns() and ee_x, ee_y, ee_z; nullopt when the trace has no task
// columns or no row. `orientation`: the task gives one; `damping_threshold`: the task's epsilon.
std::optional<TaskMetrics> computeTaskMetrics(const Trace& trace, bool orientation,
                                              double damping_threshold);

}  // namespace spacearm::sim
