// The paths in a plane: the end effector's and the phase portraits (e, de/dt) of the joints.
#pragma once

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// `which` is the figure (EndEffectorPath, PhasePortrait) whose columns are checked: each throws
// std::invalid_argument naming the first one the trace lacks.
// In the x-y plane, equal aspect; in three projections when the path leaves it (eeLeavesPlane).
graphics::plot::Figure endEffectorPathFigure(RunFigure which, const sim::Trace& trace,
                                             const RunInfo& info);
// One panel per joint over the fuzzy rule grid.
graphics::plot::Figure phasePortraitFigure(RunFigure which, const sim::Trace& trace,
                                           const RunInfo& info);

// Whether the trace has ee_z and it moves.
bool eeLeavesPlane(const sim::Trace& trace);

}  // namespace spacearm::report
