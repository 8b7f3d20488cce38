// The per-joint figures over time (Figs. 8-12, 15): one panel per joint, sharing t.
#pragma once

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// `which`: Gains, Trajectory, Error, Torque, SlidingSurface or Disturbance (else
// std::invalid_argument). Throws std::invalid_argument naming the first column the trace lacks
// (Fig. 15 also when the run has no disturbance onset).
graphics::plot::Figure jointTimeFigure(RunFigure which, const sim::Trace& trace,
                                       const RunInfo& info);

}  // namespace spacearm::report
