// The figure of the external wrenches of a run: force and torque on each body that has one.
#pragma once

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// `which` must be ExternalWrench: a panel of force (x, y, z) and one of torque for the end
// effector (F_ee_*, T_ee_*) and for the base (F_base_*, T_base_*), those the trace has and that
// are not zero throughout. Throws std::invalid_argument when it has neither body's columns.
graphics::plot::Figure wrenchFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info);

}  // namespace spacearm::report
