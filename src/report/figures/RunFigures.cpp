// The run figures: trace columns to graphics::plot::Figure in the paper's terms, and their files.
#include "report/figures/RunFigures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "control/ControllerKind.h"
#include "graphics/plot/Color.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/ScaleTicks.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/Attitude.h"
#include "report/figures/FigureSlots.h"
#include "sim/RunMetrics.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Dash;
using graphics::plot::Figure;
using graphics::plot::Panel;

namespace {

// The disturbance onset's line: black dash-dot, apart from the series colours and from the
// reference edges' grey dashes.
constexpr graphics::plot::Color kOnsetColor = po::black;

// What every run figure has: its file stem, its name in messages and the trace columns it
// needs, in the order they are checked (the named ones, then <stem><k> joint by joint).
struct RunFigureEntry {
  RunFigure which;
  std::string stem, name;
  std::vector<std::string> columns, joint_stems;
};

// In report order.
const std::vector<RunFigureEntry>& runFigureTable() {
  static const std::vector<RunFigureEntry> table = {
      {RunFigure::Gains, "fig08-gains", "Fig. 8 (gains)", {"t"}, {"Kp", "Kd", "Ki"}},
      {RunFigure::Trajectory, "fig09-trajectory", "Fig. 9 (trajectory)", {"t"}, {"qd", "q"}},
      {RunFigure::Error, "fig10-error", "Fig. 10 (error)", {"t"}, {"e"}},
      {RunFigure::Torque, "fig11-torque", "Fig. 11 (torque)", {"t"}, {"tau"}},
      {RunFigure::SlidingSurface,
       "fig12-sliding-surface",
       "Fig. 12 (sliding surface)",
       {"t"},
       {"S"}},
      {RunFigure::Lyapunov, "fig13-lyapunov", "Fig. 13 (Lyapunov function)", {"t", "V", "VM"}, {}},
      {RunFigure::LyapunovRate,
       "fig14-lyapunov-rate",
       "Fig. 14 (Lyapunov rate)",
       {"t", "dV", "dVM"},
       {}},
      {RunFigure::Disturbance, "fig15-disturbance", "Fig. 15 (disturbance)", {"t"}, {"e"}},
      {RunFigure::BaseAttitude, "base-attitude", "base attitude figure", {"t", "base_yaw"}, {}},
      {RunFigure::EndEffectorPath,
       "end-effector-path",
       "end-effector path figure",
       {"ee_x", "ee_y"},
       {}},
      {RunFigure::PhasePortrait, "phase-portrait", "phase portrait figure", {}, {"e", "de"}},
  };
  return table;
}

const RunFigureEntry& entryOf(RunFigure which) {
  for (const auto& e : runFigureTable())
    if (e.which == which) return e;
  throw std::invalid_argument("unknown run figure");
}

std::string jointColumn(const std::string& stem, int joint) {
  return stem + std::to_string(joint);
}

std::vector<std::string> requiredColumns(const RunFigureEntry& e, const std::vector<int>& joints) {
  std::vector<std::string> c = e.columns;
  for (int j : joints)
    for (const auto& s : e.joint_stems) c.push_back(jointColumn(s, j));
  return c;
}

// The joints "q2", "q3", ... of the trace, none if there is no "q2".
std::vector<int> jointsOf(const sim::Trace& trace) {
  std::vector<int> joints;
  for (int k = 2; trace.indexOf(jointColumn("q", k)) >= 0; ++k) joints.push_back(k);
  return joints;
}

// Throws std::invalid_argument naming the first column of the figure that the trace lacks.
std::vector<int> requireColumns(RunFigure which, const sim::Trace& trace) {
  const std::vector<std::string> missing = missingColumns(which, trace);
  if (!missing.empty())
    throw std::invalid_argument(entryOf(which).name + ": the trace has no column '" +
                                missing.front() + "'");
  return jointsOf(trace);
}

// " — step, fsmpid" (what is known of the run), for titles.
std::string runSuffix(const RunInfo& info) {
  std::string s = info.case_name;
  if (!info.controller.empty()) s += (s.empty() ? "" : ", ") + info.controller;
  return s.empty() ? std::string() : " \u2014 " + s;
}

std::string sub(int joint) {
  return graphics::plot::subscript(joint);
}

std::string timeLabel() {
  return graphics::plot::axisLabel("time", "t", "s");
}

// Shortest exact decimal of a parameter for titles (with the typographic minus).
std::string number(double v) {
  return graphics::plot::withUnicodeMinus(sim::formatNumber(v));
}

// Panel height per joint panel: two joints 200 pt each, more a little lower.
double jointPanelHeight(std::size_t joints) {
  return joints <= 2 ? 200.0 : 170.0;
}

// Reference-edge markers (labelled in the first panel only) and the disturbance onset inside
// (t_first, t_last]: a marker on the left frame would only hide the frame.
void addEventMarkers(Panel& p, const RunInfo& info, const std::vector<double>& t, bool labels) {
  if (t.empty()) return;
  const double t0 = t.front(), t1 = t.back();
  for (double te : info.reference_edges)
    if (std::isfinite(te) && te > t0 && te <= t1)
      p.markers.push_back(
          {te, labels ? "reference edge" : "", graphics::plot::ink::frame, Dash::Dashed});
  if (info.disturbance_onset && *info.disturbance_onset > t0 && *info.disturbance_onset <= t1)
    p.markers.push_back(
        {*info.disturbance_onset, labels ? "disturbance on" : "", kOnsetColor, Dash::DashDot});
}

// Stacked panels sharing time, one per joint; the x label on the bottom one (finishTimeFigure).
Figure jointFigure(const std::string& title, const std::vector<int>& joints) {
  Figure f;
  f.title = title;
  f.width = kHalfSlot;
  f.share_x = true;
  for (int j : joints) {
    Panel p;
    p.title = "joint " + std::to_string(j);
    p.height = jointPanelHeight(joints.size());
    f.panels.push_back(std::move(p));
  }
  return f;
}

void finishTimeFigure(Figure& f) {
  if (!f.panels.empty()) f.panels.back().x.label = timeLabel();
}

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

// Spans where x exceeds `above`, merged across gaps under 1/2000 of the run (under half a point
// of a plot).
std::vector<graphics::plot::VSpan> spansAbove(const std::vector<double>& t,
                                              const std::vector<double>& x, double above,
                                              const std::string& name) {
  const double duration = t.empty() ? 0.0 : t.back() - t.front();
  std::vector<double> excess(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) excess[i] = x[i] - above;
  std::vector<graphics::plot::VSpan> out;
  for (const Interval& iv : positiveIntervals(t, excess, duration / 2000.0))
    out.push_back({iv.t0, iv.t1, name});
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

// An axis label "<quantity> <symbol> (<unit>)".
struct AxisText {
  std::string quantity, symbol, unit;
};

// ---- The per-joint figures over time (Figs. 8-12, 15): one panel per joint sharing t.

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
       {{"u", "controller torque u", T::Joint, po::blue, Dash::Solid, 1.5, false,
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
    p.lines.push_back({"|S" + sub(joints[i]) + "|", t, magnitude, std::nullopt, dash});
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

Figure jointTimeFigure(const JointFigureSpec& spec, const sim::Trace& trace, const RunInfo& info) {
  const bool windowed = spec.extra == JointExtra::FromOnset;
  if (windowed && (!info.disturbance_onset || !std::isfinite(*info.disturbance_onset)))
    throw std::invalid_argument(entryOf(spec.which).name + ": the run has no disturbance onset");
  const auto joints = requireColumns(spec.which, trace);
  const auto& t = trace.column("t");
  const bool layer = spec.extra == JointExtra::BoundaryLayer && hasBoundaryLayer(info);
  std::optional<double> t_from;
  if (windowed) {
    const double onset = *info.disturbance_onset;
    t_from = t.empty() ? onset - 2.0 : std::max(t.front(), onset - 2.0);
  }
  Figure f = jointFigure(spec.title + extraTitle(spec.extra, info) + runSuffix(info), joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    if (layer) p.bands.push_back({-info.delta, info.delta, boundaryLayerName()});
    for (const JointLine& l : spec.lines) addJointLine(p, l, j, trace, info, t_from);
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

// ---- The figures of scalar columns over time (Figs. 13, 14, the base attitude).

struct ScalarPanel {
  std::string title;
  std::string column, legend;  // legend empty: not in the legend
  graphics::plot::Color color;
  AxisText y;
  bool zero_line = false;
  // Non-empty: where the column (a rate) shows `rate_of` rising shaded, under this name.
  std::string positive_spans = {};
  graphics::plot::LegendPlacement legend_at = graphics::plot::LegendPlacement::Auto;
  double height = 200.0;
  // V and V_M fall over many decades, their rates change sign: log and symlog axes.
  graphics::plot::Scale scale = graphics::plot::Scale::Linear;
  // The function the column is the rate of: it rises where the rate exceeds
  // sim::MetricsContext's rise_per_second of its largest value, as the metrics count it
  // (dV_rising_share), so that the rounding of a constant V is not shaded.
  std::string rate_of = {};
};

struct ScalarFigureSpec {
  RunFigure which;
  std::string title;  // before the run suffix
  bool share_x = true;
  std::vector<ScalarPanel> panels;
};

const std::vector<ScalarFigureSpec>& scalarFigureSpecs() {
  using L = graphics::plot::LegendPlacement;
  static const std::vector<ScalarFigureSpec> specs = {
      {RunFigure::Lyapunov,
       "Fig. 13: Lyapunov functions V (Eq. 44) and V_M",
       /*share_x=*/true,
       {{"the paper's V = \u00BD S\u1D40S",
         "V",
         "",
         po::blue,
         {"", "V", "rad\u00B2/s\u00B2"},
         /*zero_line=*/false,
         "",
         L::Auto,
         /*height=*/200.0,
         graphics::plot::Scale::Log},
        {"inertia-weighted V_M = \u00BD s\u1D40M*s, s = K_D\u207B\u00B9S",
         "VM",
         "",
         po::vermillion,
         {"", "V_M", "J"},
         /*zero_line=*/false,
         "",
         L::Auto,
         /*height=*/200.0,
         graphics::plot::Scale::Log}}},
      {RunFigure::LyapunovRate,
       "Fig. 14: rates dV/dt and dV_M/dt, intervals where V and V_M rise shaded",
       /*share_x=*/true,
       {{"the paper's dV/dt",
         "dV",
         "dV/dt",
         po::blue,
         {"", "dV/dt", "rad\u00B2/s\u00B3"},
         /*zero_line=*/true,
         "V rising",
         L::Outside,
         /*height=*/200.0,
         graphics::plot::Scale::SymLog,
         "V"},
        {"inertia-weighted dV_M/dt",
         "dVM",
         "dV_M/dt",
         po::blue,
         {"", "dV_M/dt", "W"},
         /*zero_line=*/true,
         "V_M rising",
         L::Outside,
         /*height=*/200.0,
         graphics::plot::Scale::SymLog,
         "VM"}}},
      {RunFigure::BaseAttitude,
       "Base attitude: yaw of the free-floating base",
       /*share_x=*/false,
       {{"",
         "base_yaw",
         "",
         po::blue,
         {"base yaw", "\u03C8", "rad"},
         /*zero_line=*/true,
         "",
         L::Auto,
         /*height=*/240.0}}},
  };
  return specs;
}

Figure scalarTimeFigure(const ScalarFigureSpec& spec, const sim::Trace& trace,
                        const RunInfo& info) {
  requireColumns(spec.which, trace);
  const auto& t = trace.column("t");
  Figure f;
  f.title = spec.title + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = spec.share_x;
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const ScalarPanel& s = spec.panels[i];
    const auto& x = trace.column(s.column);
    Panel p;
    p.title = s.title;
    if (!s.positive_spans.empty()) {
      double above = 0;
      if (!s.rate_of.empty() && trace.indexOf(s.rate_of) >= 0) {
        double largest = 0;
        for (double v : trace.column(s.rate_of)) largest = std::max(largest, std::abs(v));
        above = sim::MetricsContext{}.rise_per_second * largest;
      }
      p.spans = spansAbove(t, x, above, s.positive_spans);
    }
    p.lines.push_back({s.legend, t, x, s.color});
    if (s.zero_line) p.hlines.push_back({0.0});
    p.y.label = graphics::plot::axisLabel(s.y.quantity, s.y.symbol, s.y.unit);
    p.y.scale = s.scale;
    if (s.scale == graphics::plot::Scale::SymLog) {
      p.y.linear_width = graphics::plot::symlogLinearWidth(x);
      const int k = static_cast<int>(std::lround(std::log10(*p.y.linear_width)));
      p.title += ", linear in \u00B1" + graphics::plot::decadeLabel(k) + " " + s.y.unit;
    }
    p.legend = s.legend_at;
    p.height = s.height;
    addEventMarkers(p, info, t, i == 0);
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

// ---- The paths in a plane (the end effector's, the phase portraits).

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

// Out of the plane: beyond this, in m (the end effector's z) or as a quaternion component (the
// base's qx, qy: a turn about a horizontal axis), the motion is drawn in three dimensions.
constexpr double kOutOfPlane = 1e-9;

bool leavesPlane(const sim::Trace& trace, const char* column) {
  if (trace.indexOf(column) < 0) return false;
  const auto& z = trace.column(column);
  return std::any_of(z.begin(), z.end(),
                     [&](double v) { return !(std::abs(v - z.front()) <= kOutOfPlane); });
}

bool eeLeavesPlane(const sim::Trace& trace) {
  return leavesPlane(trace, "ee_z");
}

bool baseTilts(const sim::Trace& trace) {
  for (const char* c : {"base_qw", "base_qx", "base_qy", "base_qz"})
    if (trace.indexOf(c) < 0) return false;
  for (const char* c : {"base_qx", "base_qy"}) {
    const auto& v = trace.column(c);
    if (std::any_of(v.begin(), v.end(), [](double x) { return !(std::abs(x) <= kOutOfPlane); }))
      return true;
  }
  return false;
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

Figure pathFigure(const sim::Trace& trace, const RunInfo& info) {
  requireColumns(RunFigure::EndEffectorPath, trace);
  if (eeLeavesPlane(trace)) return pathFigure3d(trace, info);
  Figure f;
  f.title = "End-effector path in the inertial plane" + runSuffix(info);
  f.width = kHalfSlot;
  Panel p;
  addPath(p, trace.column("ee_x"), trace.column("ee_y"));
  p.x.label = graphics::plot::axisLabel("", "x", "m");
  p.y.label = graphics::plot::axisLabel("", "y", "m");
  p.equal_aspect = true;
  p.legend = graphics::plot::LegendPlacement::Outside;
  p.height = 360;
  f.panels.push_back(std::move(p));
  return f;
}

// A base that tilts: its rotation angle, and its roll, pitch and yaw (z-y-x, Attitude.h), from
// the quaternion columns.
Figure attitudeFigure3d(const sim::Trace& trace, const RunInfo& info) {
  const auto& t = trace.column("t");
  const auto& qw = trace.column("base_qw");
  const auto& qx = trace.column("base_qx");
  const auto& qy = trace.column("base_qy");
  const auto& qz = trace.column("base_qz");
  std::vector<double> angle, roll, pitch, yaw;
  for (std::size_t i = 0; i < t.size(); ++i) {
    angle.push_back(rotationAngle(qw[i], qx[i], qy[i], qz[i]));
    const RollPitchYaw a = rollPitchYaw(qw[i], qx[i], qy[i], qz[i]);
    roll.push_back(a.roll);
    pitch.push_back(a.pitch);
    yaw.push_back(a.yaw);
  }
  roll = unwrapAngles(std::move(roll));
  yaw = unwrapAngles(std::move(yaw));
  Figure f;
  f.title = "Base attitude: rotation angle and z-y-x roll, pitch, yaw" + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = true;
  struct Series {
    const char* title;
    const std::vector<double>* x;
    const char *quantity, *symbol;
  };
  const Series series[] = {{"rotation angle of the base from the inertial axes, 2 acos|q_w|",
                            &angle, "rotation angle", "\u03B8"},
                           {"roll: about the base's x (last of z-y-x)", &roll, "roll", "\u03C6"},
                           {"pitch: about the base's y", &pitch, "pitch", "\u03D1"},
                           {"yaw: about the inertial z (first of z-y-x)", &yaw, "yaw", "\u03C8"}};
  for (std::size_t i = 0; i < std::size(series); ++i) {
    Panel p;
    p.title = series[i].title;
    p.lines.push_back({"", t, *series[i].x, po::blue});
    p.hlines.push_back({0.0});
    p.y.label = graphics::plot::axisLabel(series[i].quantity, series[i].symbol, "rad");
    p.height = 170;
    addEventMarkers(p, info, t, i == 0);
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

// The caption of a figure drawn for this trace: the 3-D variants say what they show.
std::string captionFor(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  std::string run = info.case_name.empty() ? "this run" : "the " + info.case_name + " case";
  if (!info.controller.empty()) run += " under " + info.controller;
  if (which == RunFigure::BaseAttitude && baseTilts(trace)) {
    return "Base attitude over time in " + run +
           ": its rotation angle 2 acos|q_w| and its z-y-x (yaw, then pitch, then roll) angles "
           "from the quaternion; the base tilts out of the x-y plane.";
  }
  if (which == RunFigure::EndEffectorPath && eeLeavesPlane(trace)) {
    return "End-effector path in " + run +
           " projected on the x-y, x-z and y-z planes, equal scales: it leaves the x-y plane.";
  }
  return figureCaption(which, info);
}

Figure phaseFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::PhasePortrait, trace);
  static const char* const kTerms[] = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
  Figure f;
  f.title = "Phase portraits (e, \u0117) over the fuzzy rule grid" + runSuffix(info);
  f.width = kHalfSlot;
  const graphics::plot::Color grid_line = graphics::plot::Color::hex(0x8C8C8C);
  for (int j : joints) {
    Panel p;
    p.title = "joint " + std::to_string(j);
    for (int k = 0; k <= 6; ++k) {
      const double c = -1.0 + k / 3.0;
      const Dash dash = (k == 0 || k == 6) ? Dash::Dashed : Dash::Dotted;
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

// ---- Comparisons.

// Descriptions of the comparable columns.
struct Quantity {
  std::string stem, name, symbol, unit;
  bool per_joint = true;
  graphics::plot::Scale scale =
      graphics::plot::Scale::Linear;  // V, V_M over decades; their rates signed
};
// The quantity of a column stem, or null.
const Quantity* findQuantity(const std::string& stem) {
  static const std::vector<Quantity> q = {
      {"q", "joint angle", "q", "rad", true},
      {"qd", "desired joint angle", "q_d", "rad", true},
      {"dq", "joint rate", "dq/dt", "rad/s", true},
      {"e", "error", "e", "rad", true},
      {"de", "error rate", "\u0117", "rad/s", true},
      {"tau", "applied torque", "\u03C4", "N m", true},
      {"u", "controller torque", "u", "N m", true},
      {"S", "sliding surface", "S", "rad/s", true},
      {"V", "Lyapunov function", "V", "rad\u00B2/s\u00B2", false, graphics::plot::Scale::Log},
      {"dV", "Lyapunov rate", "dV/dt", "rad\u00B2/s\u00B3", false, graphics::plot::Scale::SymLog},
      {"VM", "inertia-weighted Lyapunov function", "V_M", "J", false, graphics::plot::Scale::Log},
      {"dVM", "inertia-weighted Lyapunov rate", "dV_M/dt", "W", false,
       graphics::plot::Scale::SymLog},
      {"base_yaw", "base yaw", "\u03C8", "rad", false},
      {"ke", "kinetic energy", "T", "J", false},
  };
  const auto it =
      std::find_if(q.begin(), q.end(), [&](const Quantity& x) { return x.stem == stem; });
  return it == q.end() ? nullptr : &*it;
}

std::string slug(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) && c < 0x80) {
      out.push_back(static_cast<char>(std::tolower(c)));
    } else if (!out.empty() && out.back() != '-') {
      out.push_back('-');
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "metric" : out.substr(0, 40);
}

bool anyNaN(const MetricTable& t) {
  for (const auto& row : t.values)
    for (double v : row)
      if (!std::isfinite(v)) return true;
  return false;
}

WrittenFigure save(const Figure& fig, const graphics::plot::Fonts& fonts,
                   const std::filesystem::path& dir, const std::string& stem, std::string caption) {
  graphics::plot::saveFigure(fig, fonts, dir / stem);
  return {stem, stem + ".png", stem + ".svg", stem + ".pdf", std::move(caption)};
}

}  // namespace

std::vector<RunFigure> allRunFigures() {
  std::vector<RunFigure> out;
  for (const auto& e : runFigureTable()) out.push_back(e.which);
  return out;
}

std::string figureStem(RunFigure which) {
  return entryOf(which).stem;
}

std::string figureCaption(RunFigure which, const RunInfo& info) {
  std::string run = info.case_name.empty() ? "this run" : "the " + info.case_name + " case";
  if (!info.controller.empty()) run += " under " + info.controller;
  switch (which) {
    case RunFigure::Gains:
      return "Fig. 8: the gains K_P, K_D and K_I of each active joint over time, in " + run +
             " (fixed for the baselines, set by the fuzzy scheduler for fsmpid).";
    case RunFigure::Trajectory:
      return "Fig. 9: desired (dashed) and actual joint angles of each active joint in " + run +
             ", reference edges marked.";
    case RunFigure::Error:
      return "Fig. 10: joint angle error e = q_d - q of each active joint in " + run + ".";
    case RunFigure::Torque:
      return std::string("Fig. 11: ") +
             (control::controllerKindNamed(info.controller) == control::ControllerKind::OpenLoop
                  ? "the prescribed torque"
                  : "the controller's torque u") +
             " of each active joint in " + run +
             (info.disturbance_onset
                  ? ", with the disturbance torque d and its onset marked (the joint gets u + d)."
                  : ".");
    case RunFigure::SlidingSurface:
      return "Fig. 12: sliding surfaces S in " + run +
             ", the boundary layer |S| <= delta = " + sim::formatNumber(info.delta) +
             " rad/s shaded; the last panel shows |S| on a log axis against delta.";
    case RunFigure::Lyapunov:
      return "Fig. 13: the paper's V = 1/2 S^T S (Eq. 44) and the inertia-weighted V_M = "
             "1/2 s^T M* s in " +
             run + ", on log axes (where V is 0 nothing is drawn).";
    case RunFigure::LyapunovRate:
      return "Fig. 14: dV/dt and dV_M/dt in " + run +
             " on symmetric-log axes (linear near 0, logarithmic beyond), the intervals where "
             "each rises shaded: the rate above 10\u207b\u2076 of the function's largest value per "
             "second, as the rising-share metrics count it (below, the rounding of a constant V).";
    case RunFigure::Disturbance:
      return "Fig. 15: disturbance rejection in " + run +
             ": joint angle errors from 2 s before the disturbance onset (marked) to the end.";
    case RunFigure::BaseAttitude:
      return "Base attitude (yaw) over time in " + run +
             ": the free-floating base turns while the arm moves.";
    case RunFigure::EndEffectorPath:
      return "End-effector path in the inertial x-y plane in " + run + ", equal scales.";
    case RunFigure::PhasePortrait:
      return "Phase portraits (e, de/dt) of each active joint in " + run +
             " over the fuzzy rule grid (term centres -1 + k/3).";
  }
  throw std::invalid_argument("figureCaption: unknown figure");
}

std::vector<int> traceJoints(const sim::Trace& trace) {
  std::vector<int> joints = jointsOf(trace);
  if (joints.empty()) throw std::invalid_argument("the trace has no column 'q2' (no active joint)");
  return joints;
}

std::vector<std::string> missingColumns(RunFigure which, const sim::Trace& trace) {
  const RunFigureEntry& e = entryOf(which);
  const std::vector<int> joints = jointsOf(trace);
  std::vector<std::string> out;
  // Without joints the joint columns cannot be listed: "q2" stands for them.
  if (joints.empty() && !e.joint_stems.empty()) out.push_back("q2");
  for (const auto& c : requiredColumns(e, joints))
    if (trace.indexOf(c) < 0) out.push_back(c);
  return out;
}

bool hasFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which == RunFigure::Disturbance && !info.disturbance_onset) return false;
  return missingColumns(which, trace).empty();
}

graphics::plot::Figure runFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which == RunFigure::BaseAttitude && hasFigure(which, trace, info) && baseTilts(trace))
    return attitudeFigure3d(trace, info);
  for (const auto& spec : jointFigureSpecs())
    if (spec.which == which) return jointTimeFigure(spec, trace, info);
  for (const auto& spec : scalarFigureSpecs())
    if (spec.which == which) return scalarTimeFigure(spec, trace, info);
  if (which == RunFigure::EndEffectorPath) return pathFigure(trace, info);
  if (which == RunFigure::PhasePortrait) return phaseFigure(trace, info);
  throw std::invalid_argument("runFigure: unknown figure");
}

std::vector<Interval> positiveIntervals(const std::vector<double>& t, const std::vector<double>& x,
                                        double min_gap) {
  if (t.size() != x.size())
    throw std::invalid_argument("positiveIntervals: t has " + std::to_string(t.size()) +
                                " samples, x " + std::to_string(x.size()));
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] >= t[i - 1]))
      throw std::invalid_argument("positiveIntervals: t decreases at sample " + std::to_string(i));
  const auto positive = [&](std::size_t i) { return x[i] > 0.0; };  // NaN: false
  // Where the line through samples a (not positive) and b (positive) crosses zero.
  const auto crossing = [&](std::size_t a, std::size_t b) {
    if (!std::isfinite(x[a]) || !std::isfinite(x[b])) return t[b];
    return t[a] + (t[b] - t[a]) * (0.0 - x[a]) / (x[b] - x[a]);
  };
  std::vector<Interval> out;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!positive(i)) continue;
    std::size_t j = i;
    while (j + 1 < n && positive(j + 1)) ++j;
    const double t0 = i == 0 ? t[0] : crossing(i - 1, i);
    const double t1 = j + 1 == n ? t[j] : crossing(j + 1, j);
    if (!out.empty() && t0 - out.back().t1 <= min_gap)
      out.back().t1 = t1;
    else
      out.push_back({t0, t1});
    i = j;
  }
  return out;
}

graphics::plot::Figure comparisonFigure(const std::vector<LabeledTrace>& runs,
                                        const std::string& stem, const std::string& case_name) {
  const Quantity* q = findQuantity(stem);
  if (!q) throw std::invalid_argument("comparisonFigure: unknown quantity '" + stem + "'");
  if (runs.empty()) throw std::invalid_argument("comparisonFigure: no runs");
  for (const auto& r : runs)
    if (!r.trace)
      throw std::invalid_argument("comparisonFigure: run '" + r.label + "' has no trace");
  const std::vector<int> joints =
      q->per_joint ? traceJoints(*runs.front().trace) : std::vector<int>{0};
  Figure f;
  f.title = "Controllers compared: " + q->name + (case_name.empty() ? "" : " \u2014 " + case_name);
  f.width = kHalfSlot;
  f.share_x = true;
  for (int j : joints) {
    const std::string column = q->per_joint ? jointColumn(stem, j) : stem;
    Panel p;
    if (q->per_joint) p.title = "joint " + std::to_string(j);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const sim::Trace& tr = *runs[r].trace;
      for (const char* c : {"t", column.c_str()})
        if (tr.indexOf(c) < 0)
          throw std::invalid_argument("comparisonFigure: run '" + runs[r].label +
                                      "' has no column '" + c + "'");
      // Dashes as well as colours, so that lines lying on each other stay told apart.
      static const Dash kDashes[] = {Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted};
      p.lines.push_back({runs[r].label, tr.column("t"), tr.column(column), std::nullopt,
                         kDashes[r % 4], r == 0 ? 1.8 : 1.5});
    }
    if (stem != "q" && stem != "qd") p.hlines.push_back({0.0});
    p.y.label =
        graphics::plot::axisLabel(q->name, q->symbol + (q->per_joint ? sub(j) : ""), q->unit);
    p.y.scale = q->scale;
    p.legend = graphics::plot::LegendPlacement::Outside;
    p.height = joints.size() == 1 ? 260.0 : jointPanelHeight(joints.size());
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

graphics::plot::Figure metricBarsFigure(const MetricTable& table) {
  if (table.cases.empty()) throw std::invalid_argument("metricBarsFigure: no cases");
  if (table.values.size() != table.controllers.size())
    throw std::invalid_argument("metricBarsFigure: " + std::to_string(table.values.size()) +
                                " rows of values for " + std::to_string(table.controllers.size()) +
                                " controllers");
  for (std::size_t i = 0; i < table.values.size(); ++i)
    if (table.values[i].size() != table.cases.size())
      throw std::invalid_argument("metricBarsFigure: controller '" + table.controllers[i] +
                                  "' has " + std::to_string(table.values[i].size()) +
                                  " values for " + std::to_string(table.cases.size()) + " cases");
  Figure f;
  f.title = table.metric + " by case and controller";
  f.width = kHalfSlot;
  Panel p;
  graphics::plot::BarChart b;
  b.categories = table.cases;
  for (std::size_t i = 0; i < table.controllers.size(); ++i)
    b.series.push_back({table.controllers[i], table.values[i]});
  p.bars = std::move(b);
  // The title names the metric; the axis its symbol (or name) and unit.
  p.y.label = table.symbol.empty() ? graphics::plot::axisLabel(table.metric, "", table.unit)
                                   : graphics::plot::axisLabel("", table.symbol, table.unit);
  p.legend = graphics::plot::LegendPlacement::Outside;
  p.height = 280;
  f.panels.push_back(std::move(p));
  return f;
}

std::vector<WrittenFigure> writeRunFigures(const sim::Trace& trace, const RunInfo& info,
                                           const graphics::plot::Fonts& fonts,
                                           const std::filesystem::path& out_dir) {
  std::vector<WrittenFigure> out;
  for (RunFigure which : allRunFigures()) {
    if (!hasFigure(which, trace, info)) continue;
    out.push_back(save(runFigure(which, trace, info), fonts, out_dir, figureStem(which),
                       captionFor(which, trace, info)));
  }
  return out;
}

std::vector<WrittenFigure> writeComparisonFigures(const std::vector<LabeledTrace>& runs,
                                                  const std::string& case_name,
                                                  const std::vector<std::string>& stems,
                                                  const std::vector<MetricTable>& tables,
                                                  const graphics::plot::Fonts& fonts,
                                                  const std::filesystem::path& out_dir) {
  std::vector<WrittenFigure> out;
  std::string labels;
  for (const auto& r : runs) labels += (labels.empty() ? "" : ", ") + r.label;
  for (const auto& stem : stems) {
    const Quantity* q = findQuantity(stem);
    if (!q) throw std::invalid_argument("writeComparisonFigures: unknown quantity '" + stem + "'");
    bool all = !runs.empty();
    for (const auto& r : runs) {
      if (!r.trace) throw std::invalid_argument("writeComparisonFigures: a run has no trace");
      const std::string probe = q->per_joint ? stem + "2" : stem;
      all = all && r.trace->indexOf(probe) >= 0 && r.trace->indexOf("t") >= 0;
    }
    if (!all) continue;
    out.push_back(save(comparisonFigure(runs, stem, case_name), fonts, out_dir,
                       "compare-" + slug(stem),
                       "The " + q->name + " of " + labels +
                           (case_name.empty() ? "" : " in the " + case_name + " case") + "."));
  }
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string num = (i + 1 < 10 ? "0" : "") + std::to_string(i + 1);
    out.push_back(save(
        metricBarsFigure(tables[i]), fonts, out_dir, "bars-" + num + "-" + slug(tables[i].metric),
        tables[i].metric + " of each controller (bars) in each case" +
            (anyNaN(tables[i]) ? "; no bar where the value was not measured." : ".")));
  }
  return out;
}

}  // namespace spacearm::report
