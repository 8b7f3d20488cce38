// The one table of a closed-loop run's figures: for each, its file stem, its name in a sentence,
// the laws it means something for, the trace columns it needs, its caption and its drawing. The
// report, `spacearm figure` and `spacearm list` all read it.
#pragma once

#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// The laws a figure has a meaning for (RunFigureChoice.h says why the others are left out).
enum class LawNeed {
  Any,             // every run, open loop too
  Reference,       // a closed-loop run: it has a reference, so an error
  GainSchedule,    // a law that schedules its gains (fuzzy)
  SlidingSurface,  // a sliding-mode law: S, V and V_M are what it acts on
};

// The trace columns a figure needs, in the order they are checked: these, then <stem><k> joint
// by joint.
struct NeededColumns {
  std::vector<std::string> columns, joint_stems;
  // Non-empty: at least one of these too (the first is named missing when none is there).
  std::vector<std::string> any_of = {};
};

// One figure of a closed-loop run.
struct RunFigureRow {
  RunFigure which;
  std::string stem;   // the file stem, e.g. "fig08-gains"
  std::string label;  // in a sentence, e.g. "Fig. 8 (gains)"
  LawNeed law;        // the laws it applies to
  NeededColumns needs;
  std::string (*caption)(const RunInfo& info);
  // Its family's drawing (JointFigures.h, ScalarFigures.h, PathFigures.h), given `which`.
  graphics::plot::Figure (*draw)(RunFigure which, const sim::Trace& trace, const RunInfo& info);
  bool needs_onset = false;  // drawn only for a run with a disturbance
};

// In report order.
const std::vector<RunFigureRow>& runFigureTable();
const RunFigureRow& runFigureRow(RunFigure which);

}  // namespace spacearm::report
