// The figures of scalar columns over time: the Lyapunov functions (Fig. 13), their rates
// (Fig. 14) and the base attitude.
#pragma once

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// `which`: Lyapunov, LyapunovRate or BaseAttitude (else std::invalid_argument); the base's yaw,
// or for a base that tilts (baseTilts) its rotation angle and z-y-x angles. Throws
// std::invalid_argument naming the first column the trace lacks.
graphics::plot::Figure scalarTimeFigure(RunFigure which, const sim::Trace& trace,
                                        const RunInfo& info);

// Whether the trace has the base's quaternion and it turns about a horizontal axis.
bool baseTilts(const sim::Trace& trace);

}  // namespace spacearm::report
