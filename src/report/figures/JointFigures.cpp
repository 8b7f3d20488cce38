// The per-joint figures over time (Figs. 8-12, 15): a spec each, drawn by one function.
#include "report/figures/JointFigures.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "control/ControllerKind.h"
#include "graphics/plot/Color.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureParts.h"
#include "report/figures/RunFigureTable.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Dash;
using graphics::plot::Figure;
using graphics::plot::Panel;

namespace {

bool anyNonZero(const std::vector<double>& x) {
  return std::any_of(x.begin(), x.end(), [](double v) { return v != 0.0; });
}

// The samples with t >= t_from, as (t, x) pairs of a line.
std::pair<std::vector<double>, std::vector<double>> from(const std::vector<double>& t,
                                                         const std::vector<double>& x,
                                                         double t_from) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_from) out.first.push_back(t[i]), out.second.push_back(x[i]);
  return out;
}

// The unit of a gain column ("Kp", "Kd", "Ki"): the sliding variable's (rad/s, K_D
// dimensionless), or the plain PID's torque units.
std::string gainUnit(const std::string& stem, const std::string& controller) {
  const auto kind = control::controllerKindNamed(controller);
  const bool pid = kind && control::traitsOf(*kind).family == control::LawFamily::Pid;
  if (stem == "Kp") return pid ? "N m/rad" : "1/s";
  if (stem == "Kd") return pid ? "N m s/rad" : "1";
  return pid ? "N m/(rad s)" : "1/s\u00B2";
}

// What follows a line's legend text.
enum class LegendTail { None, Joint, GainUnit };  // nothing, the joint's subscript, " (unit)"

// A line of each joint's panel: the trace column <stem><joint>.
struct JointLine {
  std::string stem;
  std::string legend;  // empty: not in the legend
  LegendTail tail = LegendTail::None;
  std::optional<graphics::plot::Color> color = std::nullopt;
  Dash dash = Dash::Solid;
  double width = 1.5;
  bool only_if_nonzero = false;  // drawn when the column is there and not all zero
  bool only_if_present = false;  // drawn when the column is there
  std::string unless = "";       // not drawn when the trace has the column <unless><joint>
};

// What a per-joint figure adds to the skeleton.
enum class JointExtra {
  None,
  BoundaryLayer,  // the band ±delta on each panel and all |S_k| against delta (if delta > 0)
  FromOnset,      // from 2 s before the disturbance onset to the end, the onset marked
};

struct JointFigureSpec {
  RunFigure which;
  std::string title;  // before what the extra adds and the run suffix
  std::vector<JointLine> lines;
  AxisText y;  // the symbol, if any, takes the joint's subscript
  bool zero_line = true;
  JointExtra extra = JointExtra::None;
  std::optional<double> y_min = std::nullopt;
  graphics::plot::LegendPlacement legend = graphics::plot::LegendPlacement::Auto;
};

const std::vector<JointFigureSpec>& jointFigureSpecs() {
  using T = LegendTail;
  static const std::vector<JointFigureSpec> specs = {
      // Gains are positive: their size is read against zero.
      {RunFigure::Gains,
       "Fig. 8: gains K_P, K_D, K_I over time",
       {{"Kp", "K_P", T::GainUnit},
        {"Kd", "K_D", T::GainUnit, std::nullopt, Dash::Dashed},
        {"Ki", "K_I", T::GainUnit, std::nullopt, Dash::DashDot}},
       {"gain", "", "units in legend"},
       /*zero_line=*/false,
       JointExtra::None,
       /*y_min=*/0.0,
       graphics::plot::LegendPlacement::Outside},
      {RunFigure::Trajectory,
       "Fig. 9: desired and actual joint angles",
       {{"qd", "desired", T::None, po::black, Dash::Dashed, 1.2},
        {"q", "actual", T::None, po::blue, Dash::Solid, 1.6}},
       {"joint angle", "q", "rad"},
       /*zero_line=*/false},
      {RunFigure::Error,
       "Fig. 10: joint angle error e = q_d \u2212 q",
       {{"e", "", T::None, po::blue}},
       {"error", "e", "rad"}},
      {RunFigure::Torque,
       "Fig. 11: joint torque",
       // A closed-loop run: the controller's u, and the disturbance d beside it (the joint gets
       // u + d); an open-loop one: the prescribed torque, which is what the joint gets.
       // With a torque limit, the commanded torque u_c behind the u the actuator gives.
       {{"uc", "commanded torque u_c", T::Joint, po::sky_blue, Dash::Dashed, 1.2, false,
         /*only_if_present=*/true},
        {"u", "controller torque u", T::Joint, po::blue, Dash::Solid, 1.5, false,
         /*only_if_present=*/true},
        {"tau", "torque \u03C4", T::Joint, po::blue, Dash::Solid, 1.5, false, false,
         /*unless=*/"u"},
        {"dist", "disturbance d", T::Joint, po::orange, Dash::Dashed, 1.4,
         /*only_if_nonzero=*/true}},
       {"torque", "", "N m"}},
      {RunFigure::SlidingSurface,
       "Fig. 12: sliding surfaces",
       {{"S", "S", T::Joint, po::blue}},
       {"sliding surface", "S", "rad/s"},
       /*zero_line=*/true,
       JointExtra::BoundaryLayer},
      {RunFigure::Disturbance,
       "Fig. 15: disturbance rejection, error",
       {{"e", "", T::None, po::blue}},
       {"error", "e", "rad"},
       /*zero_line=*/true,
       JointExtra::FromOnset},
  };
  return specs;
}

bool hasBoundaryLayer(const RunInfo& info) {
  return std::isfinite(info.delta) && info.delta > 0.0;
}

const std::string& boundaryLayerName() {
  static const std::string name = "boundary layer \u00B1\u03B4";
  return name;
}

// Fig. 12's last panel: every |S_k| on a log axis, the boundary layer's edge delta marked (a
// linear close-up shows only the band; the decades show how fast and how far S falls into it).
Panel boundaryLayerCloseUp(const sim::Trace& trace, const RunInfo& info,
                           const std::vector<int>& joints) {
  const auto& t = trace.column("t");
  Panel p;
  p.title = "|S| on a log axis against the boundary layer's edge \u03B4";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Dash dash = i == 0 ? Dash::Solid : (i == 1 ? Dash::Dashed : Dash::DashDot);
    std::vector<double> magnitude = trace.column(jointColumn("S", joints[i]));
    for (double& v : magnitude) v = std::abs(v);
    p.lines.push_back({"|S" + sub(joints[i]) + "|" + jointNameTail(joints[i], info.joint_names), t,
                       magnitude, std::nullopt, dash});
  }
  // The edge as a legend entry rather than a line label, which the legend could cover.
  if (!t.empty())
    p.lines.push_back({"\u03B4 = " + number(info.delta) + " rad/s",
                       {t.front(), t.back()},
                       {info.delta, info.delta},
                       graphics::plot::ink::frame,
                       Dash::Dotted,
                       1.2});
  p.y.scale = graphics::plot::Scale::Log;
  p.y.label = graphics::plot::axisLabel("", "|S|", "rad/s");
  p.height = jointPanelHeight(joints.size());
  addEventMarkers(p, info, t, false);
  return p;
}

// What the extra adds to the title.
std::string extraTitle(JointExtra extra, const RunInfo& info) {
  switch (extra) {
    case JointExtra::None:
      return "";
    case JointExtra::BoundaryLayer:
      return hasBoundaryLayer(info)
                 ? " and the boundary layer \u00B1\u03B4 = \u00B1" + number(info.delta) + " rad/s"
                 : " (no boundary layer)";
    case JointExtra::FromOnset:
      return " from t = " + number(*info.disturbance_onset) + " s";
  }
  return "";
}

// The line of the column <stem><joint>, over [t_from, end] when windowed.
void addJointLine(Panel& p, const JointLine& l, int joint, const sim::Trace& trace,
                  const RunInfo& info, std::optional<double> t_from) {
  const std::string column = jointColumn(l.stem, joint);
  if (l.only_if_nonzero && (trace.indexOf(column) < 0 || !anyNonZero(trace.column(column)))) return;
  if (l.only_if_present && trace.indexOf(column) < 0) return;
  if (!l.unless.empty() && trace.indexOf(jointColumn(l.unless, joint)) >= 0) return;
  std::string name = l.legend;
  if (l.tail == LegendTail::Joint) name += sub(joint);
  if (l.tail == LegendTail::GainUnit) name += " (" + gainUnit(l.stem, info.controller) + ")";
  const auto& t = trace.column("t");
  if (!t_from) {
    p.lines.push_back({name, t, trace.column(column), l.color, l.dash, l.width});
    return;
  }
  auto [tw, xw] = from(t, trace.column(column), *t_from);
  p.lines.push_back({name, std::move(tw), std::move(xw), l.color, l.dash, l.width});
}

// The limits of joint `joint` drawn across the run: the effort +-limit on the torque figure, the
// angle limits on the angle figure, as lines in the legend (a line, unlike an HLine, keeps its
// value inside the axis range).
void addLimitLines(Panel& p, RunFigure which, int joint, const RunInfo& info,
                   const std::vector<double>& t) {
  const std::size_t k = static_cast<std::size_t>(joint - 2);
  if (k >= info.limits.size() || t.empty()) return;
  const model::JointLimits& l = info.limits[k];
  auto line = [&](const std::string& name, double y) {
    p.lines.push_back({name, {t.front(), t.back()}, {y, y}, po::vermillion, Dash::Dotted, 1.4});
  };
  if (which == RunFigure::Torque && l.effort) {
    line("effort limit \u00B1" + number(*l.effort) + " N m", *l.effort);
    line("", -*l.effort);
  }
  if (which == RunFigure::Trajectory && (l.lower || l.upper)) {
    const std::string name = "angle limits " + (l.lower ? number(*l.lower) : std::string("-")) +
                             " to " + (l.upper ? number(*l.upper) : std::string("-")) + " rad";
    if (l.lower) line(name, *l.lower);
    if (l.upper) line(l.lower ? "" : name, *l.upper);
  }
}

Figure drawJointFigure(const JointFigureSpec& spec, const sim::Trace& trace, const RunInfo& info) {
  const bool windowed = spec.extra == JointExtra::FromOnset;
  if (windowed && (!info.disturbance_onset || !std::isfinite(*info.disturbance_onset)))
    throw std::invalid_argument(runFigureRow(spec.which).label +
                                ": the run has no disturbance onset");
  const auto joints = requireColumns(spec.which, trace);
  const auto& t = trace.column("t");
  const bool layer = spec.extra == JointExtra::BoundaryLayer && hasBoundaryLayer(info);
  std::optional<double> t_from;
  if (windowed) {
    const double onset = *info.disturbance_onset;
    t_from = t.empty() ? onset - 2.0 : std::max(t.front(), onset - 2.0);
  }
  Figure f = jointFigure(spec.title + extraTitle(spec.extra, info) + runSuffix(info), joints,
                         info.joint_names);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    if (layer) p.bands.push_back({-info.delta, info.delta, boundaryLayerName()});
    for (const JointLine& l : spec.lines) addJointLine(p, l, j, trace, info, t_from);
    if (!windowed) addLimitLines(p, spec.which, j, info, t);
    if (spec.zero_line) p.hlines.push_back({0.0});
    p.y.label = graphics::plot::axisLabel(
        spec.y.quantity, spec.y.symbol.empty() ? "" : spec.y.symbol + sub(j), spec.y.unit);
    p.y.min = spec.y_min;
    p.legend = spec.legend;
    if (windowed) {
      const double onset = *info.disturbance_onset;
      p.markers.push_back({onset, i == 0 ? "disturbance on, t = " + number(onset) + " s" : "",
                           kOnsetColor, Dash::DashDot});
    } else {
      addEventMarkers(p, info, t, i == 0);
    }
  }
  if (layer) f.panels.push_back(boundaryLayerCloseUp(trace, info, joints));
  if (windowed) {
    Panel& bottom = f.panels.back();
    bottom.x.min = t_from;
    if (!t.empty() && t.back() > *t_from) bottom.x.max = t.back();
  }
  finishTimeFigure(f);
  return f;
}

}  // namespace

Figure jointTimeFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  for (const JointFigureSpec& spec : jointFigureSpecs())
    if (spec.which == which) return drawJointFigure(spec, trace, info);
  throw std::invalid_argument("not a per-joint figure: " + runFigureRow(which).label);
}

}  // namespace spacearm::report
