// The end-effector error and base-rate figure of a task run.
#include "report/figures/TaskFigures.h"

#include <cmath>
#include <vector>

#include "graphics/plot/Color.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureParts.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Figure;
using graphics::plot::Panel;

namespace {

// |a - b| row by row over three column pairs (b empty: |a|).
std::vector<double> norms(const sim::Trace& trace, const char* const a[3], const char* const b[3]) {
  std::vector<double> out(trace.rowCount(), 0.0);
  for (int k = 0; k < 3; ++k) {
    const auto& x = trace.column(a[k]);
    const std::vector<double>* y = b ? &trace.column(b[k]) : nullptr;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double d = y ? x[i] - (*y)[i] : x[i];
      out[i] += d * d;
    }
  }
  for (double& v : out) v = std::sqrt(v);
  return out;
}

// Whether the task set an orientation: the column holds a finite value other than 0 (a task
// without one writes 0 on every row).
bool hasOrientationError(const sim::Trace& trace) {
  if (trace.indexOf("ee_rot_err") < 0) return false;
  for (double v : trace.column("ee_rot_err"))
    if (std::isfinite(v) && v != 0) return true;
  return false;
}

Panel timePanel(const std::string& title, const std::vector<double>& t, std::vector<double> y,
                const char* quantity, const char* symbol, const char* unit) {
  Panel p;
  p.title = title;
  p.lines.push_back({"", t, std::move(y), po::blue});
  p.hlines.push_back({0.0});
  p.y.label = graphics::plot::axisLabel(quantity, symbol, unit);
  p.height = 230;  // the longest y label, the base rate's, fits beside the panel
  return p;
}

}  // namespace

Figure endEffectorErrorFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  requireColumns(which, trace);
  const auto& t = trace.column("t");
  static const char* const kEe[3] = {"ee_x", "ee_y", "ee_z"};
  static const char* const kDesired[3] = {"ee_d_x", "ee_d_y", "ee_d_z"};
  static const char* const kBaseRate[3] = {"w_base_x", "w_base_y", "w_base_z"};
  Figure f;
  f.title = "End-effector error and base rate" + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = true;
  f.panels.push_back(timePanel("distance of the end effector from the task's desired point", t,
                               norms(trace, kDesired, kEe), "position error", "|x_d - x|", "m"));
  if (hasOrientationError(trace))
    f.panels.push_back(timePanel("orientation error: the angle of R_d\u1D40R", t,
                                 trace.column("ee_rot_err"), "orientation error", "\u03B8_e",
                                 "rad"));
  f.panels.push_back(timePanel("the base's angular rate (the reaction to the arm's motion)", t,
                               norms(trace, kBaseRate, nullptr), "base rate", "|\u03C9_b|",
                               "rad/s"));
  for (std::size_t i = 0; i < f.panels.size(); ++i) addEventMarkers(f.panels[i], info, t, i == 0);
  finishTimeFigure(f);
  return f;
}

}  // namespace spacearm::report
