// The per-run figures by the file names the report gives them: one registry that the report,
// `spacearm figure` and `spacearm list` all draw from, so a figure is the same wherever it is made.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "scenario/Scenario.h"
#include "sim/Trace.h"

namespace spacearm::report {

// One per-run figure: its file stem in the report (<case>/<controller>/<name>.png) and what it
// shows. Closed-loop figures are the RunFigure ones; open-loop runs get their own four.
struct RegisteredFigure {
  std::string name;         // e.g. "fig12-sliding-surface", "momentum"
  std::string description;  // one line
  bool open_loop = false;   // drawn for open-loop runs only (else for closed-loop runs only)
};
const std::vector<RegisteredFigure>& runFigureRegistry();

// What the figures know of a run of `controller` in `sc`: case name, delta, disturbance onset and
// the reference edges, as the report sets them.
RunInfo runInfoOf(const scenario::Scenario& sc, const std::string& controller);

// The open-loop figure stems the report writes for a run of `sc`, in report order ("q", "dq",
// "momentum", and "ke" unless no torque acts).
std::vector<std::string> openLoopFigureNames(const scenario::Scenario& sc);

// The figure `name` of a finished run, exactly as the report draws it. Throws
// std::invalid_argument when the report has no such figure for this run: an unknown name (the
// message lists the valid ones), a figure of the other kind of run (open/closed loop), one its
// law has no meaning for (figureLeftOutBecause), or one its trace cannot draw.
graphics::plot::Figure drawRunFigure(const std::string& name, const scenario::Scenario& sc,
                                     const std::string& controller, const sim::Trace& trace);

// The caption the report's page gives the figure (same conditions as drawRunFigure).
std::string runFigureCaption(const std::string& name, const scenario::Scenario& sc,
                             const std::string& controller);

}  // namespace spacearm::report
