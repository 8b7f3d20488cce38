// The paths in a plane (the end effector's, the phase portraits), start and end marked.
#include "report/figures/PathFigures.h"

#include <algorithm>
#include <cmath>

#include "graphics/plot/Color.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureParts.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Figure;
using graphics::plot::Panel;

namespace {

// The path with its start and end marked; the end over the start, smaller: both visible when
// the path returns.
void addPath(Panel& p, const std::vector<double>& x, const std::vector<double>& y) {
  p.lines.push_back({"path", x, y, po::blue});
  if (x.empty()) return;
  p.points.push_back({"start",
                      {x.front()},
                      {y.front()},
                      po::bluish_green,
                      graphics::plot::MarkerShape::Circle,
                      10});
  p.points.push_back(
      {"end", {x.back()}, {y.back()}, po::vermillion, graphics::plot::MarkerShape::Square, 6});
}

// A task run's desired path (ee_d_*, dashed, under the actual one) and its target, the desired
// position at the end: where the end effector was asked to go.
void addDesiredPath(Panel& p, const sim::Trace& trace, const char* u, const char* v) {
  const std::string du = std::string("ee_d_") + u, dv = std::string("ee_d_") + v;
  if (trace.indexOf(du) < 0 || trace.indexOf(dv) < 0) return;
  const auto &x = trace.column(du), &y = trace.column(dv);
  p.lines.insert(p.lines.begin(), {"desired", x, y, po::orange, graphics::plot::Dash::Dashed, 2.5});
  if (x.empty()) return;
  p.points.push_back(
      {"target", {x.back()}, {y.back()}, po::black, graphics::plot::MarkerShape::Cross, 12});
}

bool leavesPlane(const sim::Trace& trace, const char* column) {
  if (trace.indexOf(column) < 0) return false;
  const auto& z = trace.column(column);
  return std::any_of(z.begin(), z.end(),
                     [&](double v) { return !(std::abs(v - z.front()) <= kOutOfPlane); });
}

// The path in three equal-aspect projections: x-y (from above), x-z (from the front, -y) and
// y-z (from the side, +x), the views of the arm frames' top, front and side cameras.
Figure pathFigure3d(const sim::Trace& trace, const RunInfo& info) {
  Figure f;
  f.title = "End-effector path in three dimensions" + runSuffix(info);
  f.width = kHalfSlot;
  const auto& x = trace.column("ee_x");
  const auto& y = trace.column("ee_y");
  const auto& z = trace.column("ee_z");
  struct Projection {
    const char* title;
    const std::vector<double>*u, *v;
    const char *uName, *vName;
  };
  const Projection views[] = {{"x-y plane, seen from above", &x, &y, "x", "y"},
                              {"x-z plane, seen from the front (-y)", &x, &z, "x", "z"},
                              {"y-z plane, seen from the side (+x)", &y, &z, "y", "z"}};
  for (const Projection& view : views) {
    Panel p;
    p.title = view.title;
    addPath(p, *view.u, *view.v);
    addDesiredPath(p, trace, view.uName, view.vName);
    p.x.label = graphics::plot::axisLabel("", view.uName, "m");
    p.y.label = graphics::plot::axisLabel("", view.vName, "m");
    p.equal_aspect = true;
    p.legend = f.panels.empty() ? graphics::plot::LegendPlacement::Outside
                                : graphics::plot::LegendPlacement::Hidden;
    p.height = 300;
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace

bool eeLeavesPlane(const sim::Trace& trace) {
  return leavesPlane(trace, "ee_z");
}

Figure endEffectorPathFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  requireColumns(which, trace);
  if (eeLeavesPlane(trace)) return pathFigure3d(trace, info);
  Figure f;
  f.title = "End-effector path in the inertial plane" + runSuffix(info);
  f.width = kHalfSlot;
  Panel p;
  addPath(p, trace.column("ee_x"), trace.column("ee_y"));
  addDesiredPath(p, trace, "x", "y");
  p.x.label = graphics::plot::axisLabel("", "x", "m");
  p.y.label = graphics::plot::axisLabel("", "y", "m");
  p.equal_aspect = true;
  p.legend = graphics::plot::LegendPlacement::Outside;
  p.height = 360;
  f.panels.push_back(std::move(p));
  return f;
}

Figure phasePortraitFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(which, trace);
  static const char* const kTerms[] = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
  Figure f;
  f.title = "Phase portraits (e, \u0117) over the fuzzy rule grid" + runSuffix(info);
  f.width = kHalfSlot;
  const graphics::plot::Color grid_line = graphics::plot::Color::hex(0x8C8C8C);
  for (int j : joints) {
    Panel p;
    p.title = jointPanelTitle(j, info.joint_names);
    for (int k = 0; k <= 6; ++k) {
      const double c = -1.0 + k / 3.0;
      const auto dash =
          (k == 0 || k == 6) ? graphics::plot::Dash::Dashed : graphics::plot::Dash::Dotted;
      p.markers.push_back({c, kTerms[k], grid_line, dash});
      p.hlines.push_back({c, "", grid_line, dash});
    }
    addPath(p, trace.column(jointColumn("e", j)), trace.column(jointColumn("de", j)));
    p.x.label = graphics::plot::axisLabel("error", "e" + sub(j), "rad");
    p.y.label = graphics::plot::axisLabel("error rate", "\u0117" + sub(j), "rad/s");
    p.x.grid = false;  // the rule grid is the grid
    p.y.grid = false;
    p.legend = graphics::plot::LegendPlacement::Outside;
    p.height = 300;
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace spacearm::report
