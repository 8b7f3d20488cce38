// The figure of an end-effector task's run: how far the end effector is from where the task
// wants it, and how fast the base turns meanwhile.
#pragma once

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// Over time: |x_d - x| between the task's desired point (ee_d_*) and the simulated end effector
// (ee_*); the orientation error angle (ee_rot_err, 0 on every row of a position task) when the
// task sets an orientation; and the base's angular rate |w_b| (w_base_*), the reaction that rns
// keeps at zero. The same quantities as the task metrics (sim::computeTaskMetrics). Throws
// std::invalid_argument naming the first column the trace lacks.
graphics::plot::Figure endEffectorErrorFigure(RunFigure which, const sim::Trace& trace,
                                              const RunInfo& info);

}  // namespace spacearm::report
