// The pieces the run figures share: column names, titles, the joint panels and the event markers.
#pragma once

#include <string>
#include <vector>

#include "graphics/plot/Color.h"
#include "graphics/plot/Figure.h"
#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

// The disturbance onset's line: black dash-dot, apart from the series colours and from the
// reference edges' grey dashes.
inline constexpr graphics::plot::Color kOnsetColor = graphics::plot::okabe_ito::black;

// Out of the plane: beyond this, in m (the end effector's z) or as a quaternion component (the
// base's qx, qy: a turn about a horizontal axis), the motion is drawn in three dimensions.
inline constexpr double kOutOfPlane = 1e-9;

// An axis label "<quantity> <symbol> (<unit>)".
struct AxisText {
  std::string quantity, symbol, unit;
};

// The per-joint column <stem><joint>, e.g. "q2".
std::string jointColumn(const std::string& stem, int joint);

// The joints of the trace (traceJoints) after checking that it has every column the figure
// needs; throws std::invalid_argument naming the figure and the first missing column.
std::vector<int> requireColumns(RunFigure which, const sim::Trace& trace);

// " — step, fsmpid" (what is known of the run), for titles.
std::string runSuffix(const RunInfo& info);
std::string sub(int joint);  // the joint's subscript
// A joint's panel title: "joint 3 (shoulder_lift_joint)", or "joint 3" when it has no name;
// joint_names[k] names joint k + 2.
std::string jointPanelTitle(int joint, const std::vector<std::string>& joint_names);
// The joint's name after a legend's symbol (" shoulder_lift_joint"), or "" when it has none.
std::string jointNameTail(int joint, const std::vector<std::string>& joint_names);
std::string timeLabel();
// Shortest exact decimal of a parameter for titles (with the typographic minus).
std::string number(double v);

// Panel height per joint panel: two joints 200 pt each, more a little lower.
double jointPanelHeight(std::size_t joints);

// Reference-edge markers (labelled in the first panel only when `labels`) and the disturbance
// onset inside (t_first, t_last]: a marker on the left frame would only hide the frame.
void addEventMarkers(graphics::plot::Panel& p, const RunInfo& info, const std::vector<double>& t,
                     bool labels);

// Stacked panels sharing time, one per joint; the x label on the bottom one (finishTimeFigure).
graphics::plot::Figure jointFigure(const std::string& title, const std::vector<int>& joints,
                                   const std::vector<std::string>& joint_names);
void finishTimeFigure(graphics::plot::Figure& f);

}  // namespace spacearm::report
