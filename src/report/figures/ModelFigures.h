// The model section's figures, measured on the spot: DEM equivalence and conservation.
#pragma once

#include "graphics/plot/Figure.h"
#include "sim/Trace.h"

namespace spacearm::report {

// |q_i(free-floating) - q_i(DEM)| and |end effector difference| over time, from two open-loop
// runs with the same torques and initial state (the paper's premise, Section 2).
graphics::plot::Figure equivalenceFigure(const sim::Trace& free_floating, const sim::Trace& dem,
                                         const std::string& case_name);

// On the free-floating plant: the drift of the centre of mass C0 from the origin and of the
// angular momentum from its initial value (and of the kinetic energy when no torque acts).
graphics::plot::Figure conservationFigure(const sim::Trace& free_floating,
                                          const std::string& case_name, bool torque_free);

}  // namespace spacearm::report
