// The run figures: trace columns to plot::Figure in the paper's terms, and their files.
#include "report/figures/RunFigures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "report/plot/Color.h"
#include "report/plot/Output.h"
#include "report/plot/TextFormat.h"

namespace spacearm::report {

namespace po = plot::okabe_ito;
using plot::Dash;
using plot::Figure;
using plot::Panel;

namespace {

// The disturbance onset's line: black dash-dot, apart from the series colours and from the
// reference edges' grey dashes.
constexpr plot::Color kOnsetColor = po::black;

const std::string& figureName(RunFigure which) {
  static const std::vector<std::string> names = {
      "Fig. 8 (gains)",           "Fig. 9 (trajectory)",       "Fig. 10 (error)",
      "Fig. 11 (torque)",         "Fig. 12 (sliding surface)", "Fig. 13 (Lyapunov function)",
      "Fig. 14 (Lyapunov rate)",  "Fig. 15 (disturbance)",     "base attitude figure",
      "end-effector path figure", "phase portrait figure"};
  return names.at(static_cast<std::size_t>(which));
}

std::string jointColumn(const std::string& stem, int joint) {
  return stem + std::to_string(joint);
}

// The columns a figure needs, in the order they are checked.
std::vector<std::string> requiredColumns(RunFigure which, const std::vector<int>& joints) {
  std::vector<std::string> c;
  const auto perJoint = [&](std::initializer_list<const char*> stems) {
    for (int j : joints)
      for (const char* s : stems) c.push_back(jointColumn(s, j));
  };
  switch (which) {
    case RunFigure::Gains:
      c.push_back("t");
      perJoint({"Kp", "Kd", "Ki"});
      break;
    case RunFigure::Trajectory:
      c.push_back("t");
      perJoint({"qd", "q"});
      break;
    case RunFigure::Error:
    case RunFigure::Disturbance:
      c.push_back("t");
      perJoint({"e"});
      break;
    case RunFigure::Torque:
      c.push_back("t");
      perJoint({"tau"});
      break;
    case RunFigure::SlidingSurface:
      c.push_back("t");
      perJoint({"S"});
      break;
    case RunFigure::Lyapunov:
      c = {"t", "V", "VM"};
      break;
    case RunFigure::LyapunovRate:
      c = {"t", "dV", "dVM"};
      break;
    case RunFigure::BaseAttitude:
      c = {"t", "base_yaw"};
      break;
    case RunFigure::EndEffectorPath:
      c = {"ee_x", "ee_y"};
      break;
    case RunFigure::PhasePortrait:
      perJoint({"e", "de"});
      break;
  }
  return c;
}

bool perJoint(RunFigure which) {
  return which != RunFigure::Lyapunov && which != RunFigure::LyapunovRate &&
         which != RunFigure::BaseAttitude && which != RunFigure::EndEffectorPath;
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
    throw std::invalid_argument(figureName(which) + ": the trace has no column '" +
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
  return plot::subscript(joint);
}

std::string timeLabel() {
  return plot::axisLabel("time", "t", "s");
}

// Shortest exact decimal of a parameter for titles (with the typographic minus).
std::string number(double v) {
  return plot::withUnicodeMinus(sim::formatNumber(v));
}

// Panel height per joint panel: two joints 200 pt each, more a little lower.
double jointPanelHeight(std::size_t joints) {
  return joints <= 2 ? 200.0 : 170.0;
}

// Reference-edge markers (labelled in the first panel only) and the disturbance onset inside
// (t_first, t_last]: a marker on the left frame would only hide the frame.
void addEventMarkers(Panel& p, const RunInfo& info, const std::vector<double>& t, bool labels,
                     bool edges = true) {
  if (t.empty()) return;
  const double t0 = t.front(), t1 = t.back();
  if (edges)
    for (double te : info.reference_edges)
      if (std::isfinite(te) && te > t0 && te <= t1)
        p.markers.push_back({te, labels ? "reference edge" : "", plot::ink::frame, Dash::Dashed});
  if (info.disturbance_onset && *info.disturbance_onset > t0 && *info.disturbance_onset <= t1)
    p.markers.push_back(
        {*info.disturbance_onset, labels ? "disturbance on" : "", kOnsetColor, Dash::DashDot});
}

// Stacked panels sharing time, one per joint; the x label on the bottom one.
Figure jointFigure(const std::string& title, const std::vector<int>& joints) {
  Figure f;
  f.title = title;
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

// Spans of positive x, merged across gaps under half a point of a 640 pt wide figure.
std::vector<plot::VSpan> positiveSpans(const std::vector<double>& t, const std::vector<double>& x,
                                       const std::string& name) {
  const double duration = t.empty() ? 0.0 : t.back() - t.front();
  std::vector<plot::VSpan> out;
  for (const Interval& iv : positiveIntervals(t, x, duration / 2000.0))
    out.push_back({iv.t0, iv.t1, name});
  return out;
}

// Units of the gains: the sliding variable's (rad/s, K_D dimensionless), or the plain PID's
// torque units.
struct GainUnits {
  std::string kp, kd, ki;
};
GainUnits gainUnits(const std::string& controller) {
  if (controller == "pid") return {"N m/rad", "N m s/rad", "N m/(rad s)"};
  return {"1/s", "1", "1/s\u00B2"};
}

// Descriptions of the comparable columns.
struct Quantity {
  std::string stem, name, symbol, unit;
  bool per_joint = true;
};
const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"q", "joint angle", "q", "rad", true},
      {"qd", "desired joint angle", "q_d", "rad", true},
      {"dq", "joint rate", "dq/dt", "rad/s", true},
      {"e", "error", "e", "rad", true},
      {"de", "error rate", "\u0117", "rad/s", true},
      {"tau", "torque", "\u03C4", "N m", true},
      {"S", "sliding surface", "S", "rad/s", true},
      {"V", "Lyapunov function", "V", "rad\u00B2/s\u00B2", false},
      {"dV", "Lyapunov rate", "dV/dt", "rad\u00B2/s\u00B3", false},
      {"VM", "inertia-weighted Lyapunov function", "V_M", "J", false},
      {"dVM", "inertia-weighted Lyapunov rate", "dV_M/dt", "W", false},
      {"base_yaw", "base yaw", "\u03C8", "rad", false},
      {"ke", "kinetic energy", "T", "J", false},
  };
  return q;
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

WrittenFigure save(const Figure& fig, const plot::Fonts& fonts, const std::filesystem::path& dir,
                   const std::string& stem, std::string caption) {
  plot::saveFigure(fig, fonts, dir / stem);
  return {stem, stem + ".png", stem + ".svg", stem + ".pdf", std::move(caption)};
}

}  // namespace

std::vector<RunFigure> allRunFigures() {
  return {RunFigure::Gains,           RunFigure::Trajectory,     RunFigure::Error,
          RunFigure::Torque,          RunFigure::SlidingSurface, RunFigure::Lyapunov,
          RunFigure::LyapunovRate,    RunFigure::Disturbance,    RunFigure::BaseAttitude,
          RunFigure::EndEffectorPath, RunFigure::PhasePortrait};
}

std::string figureStem(RunFigure which) {
  switch (which) {
    case RunFigure::Gains:
      return "fig08-gains";
    case RunFigure::Trajectory:
      return "fig09-trajectory";
    case RunFigure::Error:
      return "fig10-error";
    case RunFigure::Torque:
      return "fig11-torque";
    case RunFigure::SlidingSurface:
      return "fig12-sliding-surface";
    case RunFigure::Lyapunov:
      return "fig13-lyapunov";
    case RunFigure::LyapunovRate:
      return "fig14-lyapunov-rate";
    case RunFigure::Disturbance:
      return "fig15-disturbance";
    case RunFigure::BaseAttitude:
      return "base-attitude";
    case RunFigure::EndEffectorPath:
      return "end-effector-path";
    case RunFigure::PhasePortrait:
      return "phase-portrait";
  }
  throw std::invalid_argument("figureStem: unknown figure");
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
      return "Fig. 11: exerted joint torque of each active joint in " + run +
             (info.disturbance_onset ? ", with the disturbance torque and its onset marked." : ".");
    case RunFigure::SlidingSurface:
      return "Fig. 12: sliding surfaces S in " + run +
             ", the boundary layer |S| <= delta = " + sim::formatNumber(info.delta) +
             " rad/s shaded; the last panel is a close-up.";
    case RunFigure::Lyapunov:
      return "Fig. 13: the paper's V = 1/2 S^T S (Eq. 44) and the inertia-weighted V_M = "
             "1/2 s^T M* s in " +
             run + ".";
    case RunFigure::LyapunovRate:
      return "Fig. 14: dV/dt and dV_M/dt in " + run +
             ", the intervals where each is positive shaded (V is then not decreasing).";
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
  const std::vector<int> joints = jointsOf(trace);
  std::vector<std::string> out;
  // Without joints the joint columns cannot be listed: "q2" stands for them.
  if (joints.empty() && perJoint(which)) out.push_back("q2");
  for (const auto& c : requiredColumns(which, joints))
    if (trace.indexOf(c) < 0) out.push_back(c);
  return out;
}

bool hasFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which == RunFigure::Disturbance && !info.disturbance_onset) return false;
  return missingColumns(which, trace).empty();
}

plot::Figure runFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  switch (which) {
    case RunFigure::Gains:
      return gainsFigure(trace, info);
    case RunFigure::Trajectory:
      return trajectoryFigure(trace, info);
    case RunFigure::Error:
      return errorFigure(trace, info);
    case RunFigure::Torque:
      return torqueFigure(trace, info);
    case RunFigure::SlidingSurface:
      return slidingSurfaceFigure(trace, info);
    case RunFigure::Lyapunov:
      return lyapunovFigure(trace, info);
    case RunFigure::LyapunovRate:
      return lyapunovRateFigure(trace, info);
    case RunFigure::Disturbance:
      return disturbanceFigure(trace, info);
    case RunFigure::BaseAttitude:
      return baseAttitudeFigure(trace, info);
    case RunFigure::EndEffectorPath:
      return endEffectorPathFigure(trace, info);
    case RunFigure::PhasePortrait:
      return phasePortraitFigure(trace, info);
  }
  throw std::invalid_argument("runFigure: unknown figure");
}

plot::Figure gainsFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::Gains, trace);
  const auto& t = trace.column("t");
  const GainUnits u = gainUnits(info.controller);
  Figure f = jointFigure("Fig. 8: gains K_P, K_D, K_I over time" + runSuffix(info), joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    p.lines.push_back({"K_P (" + u.kp + ")", t, trace.column(jointColumn("Kp", j))});
    p.lines.push_back(
        {"K_D (" + u.kd + ")", t, trace.column(jointColumn("Kd", j)), std::nullopt, Dash::Dashed});
    p.lines.push_back(
        {"K_I (" + u.ki + ")", t, trace.column(jointColumn("Ki", j)), std::nullopt, Dash::DashDot});
    p.y.label = "gain (units in legend)";
    p.y.min = 0.0;  // gains are positive: their size is read against zero
    p.legend = plot::LegendPlacement::Outside;
    addEventMarkers(p, info, t, i == 0);
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure trajectoryFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::Trajectory, trace);
  const auto& t = trace.column("t");
  Figure f = jointFigure("Fig. 9: desired and actual joint angles" + runSuffix(info), joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    p.lines.push_back(
        {"desired", t, trace.column(jointColumn("qd", j)), po::black, Dash::Dashed, 1.2});
    p.lines.push_back({"actual", t, trace.column(jointColumn("q", j)), po::blue, Dash::Solid, 1.6});
    p.y.label = plot::axisLabel("joint angle", "q" + sub(j), "rad");
    addEventMarkers(p, info, t, i == 0);
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure errorFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::Error, trace);
  const auto& t = trace.column("t");
  Figure f = jointFigure("Fig. 10: joint angle error e = q_d \u2212 q" + runSuffix(info), joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    p.lines.push_back({"", t, trace.column(jointColumn("e", j)), po::blue});
    p.hlines.push_back({0.0});
    p.y.label = plot::axisLabel("error", "e" + sub(j), "rad");
    addEventMarkers(p, info, t, i == 0);
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure torqueFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::Torque, trace);
  const auto& t = trace.column("t");
  Figure f = jointFigure("Fig. 11: exerted joint torque" + runSuffix(info), joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    p.lines.push_back({"torque \u03C4" + sub(j), t, trace.column(jointColumn("tau", j)), po::blue});
    const std::string dist = jointColumn("dist", j);
    if (trace.indexOf(dist) >= 0 && anyNonZero(trace.column(dist)))
      p.lines.push_back(
          {"disturbance d" + sub(j), t, trace.column(dist), po::orange, Dash::Dashed, 1.4});
    p.hlines.push_back({0.0});
    p.y.label = plot::axisLabel("torque", "\u03C4" + sub(j), "N m");
    addEventMarkers(p, info, t, i == 0);
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure slidingSurfaceFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::SlidingSurface, trace);
  const auto& t = trace.column("t");
  const bool layer = std::isfinite(info.delta) && info.delta > 0.0;
  const std::string band_name = "boundary layer \u00B1\u03B4";
  Figure f = jointFigure(
      "Fig. 12: sliding surfaces" +
          (layer ? " and the boundary layer \u00B1\u03B4 = \u00B1" + number(info.delta) + " rad/s"
                 : std::string(" (no boundary layer)")) +
          runSuffix(info),
      joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    if (layer) p.bands.push_back({-info.delta, info.delta, band_name});
    p.lines.push_back({"S" + sub(j), t, trace.column(jointColumn("S", j)), po::blue});
    p.hlines.push_back({0.0});
    p.y.label = plot::axisLabel("sliding surface", "S" + sub(j), "rad/s");
    addEventMarkers(p, info, t, i == 0);
  }
  if (layer) {
    Panel p;
    p.title = "close-up of the boundary layer (\u00B14\u03B4)";
    p.bands.push_back({-info.delta, info.delta, band_name});
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const Dash dash = i == 0 ? Dash::Solid : (i == 1 ? Dash::Dashed : Dash::DashDot);
      p.lines.push_back(
          {"S" + sub(joints[i]), t, trace.column(jointColumn("S", joints[i])), std::nullopt, dash});
    }
    p.hlines.push_back({0.0});
    p.y.min = -4.0 * info.delta;
    p.y.max = 4.0 * info.delta;
    p.y.label = plot::axisLabel("sliding surface", "S", "rad/s");
    p.height = jointPanelHeight(joints.size());
    addEventMarkers(p, info, t, false);
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure lyapunovFigure(const sim::Trace& trace, const RunInfo& info) {
  requireColumns(RunFigure::Lyapunov, trace);
  const auto& t = trace.column("t");
  Figure f;
  f.title = "Fig. 13: Lyapunov functions V (Eq. 44) and V_M" + runSuffix(info);
  f.share_x = true;
  Panel v;
  v.title = "the paper's V = \u00BD S\u1D40S";
  v.lines.push_back({"", t, trace.column("V"), po::blue});
  v.y.label = plot::axisLabel("", "V", "rad\u00B2/s\u00B2");
  v.height = 200;
  addEventMarkers(v, info, t, true);
  Panel vm;
  vm.title = "inertia-weighted V_M = \u00BD s\u1D40M*s, s = K_D\u207B\u00B9S";
  vm.lines.push_back({"", t, trace.column("VM"), po::vermillion});
  vm.y.label = plot::axisLabel("", "V_M", "J");
  vm.height = 200;
  addEventMarkers(vm, info, t, false);
  f.panels = {std::move(v), std::move(vm)};
  finishTimeFigure(f);
  return f;
}

plot::Figure lyapunovRateFigure(const sim::Trace& trace, const RunInfo& info) {
  requireColumns(RunFigure::LyapunovRate, trace);
  const auto& t = trace.column("t");
  Figure f;
  f.title = "Fig. 14: rates dV/dt and dV_M/dt, intervals where they are positive shaded" +
            runSuffix(info);
  f.share_x = true;
  Panel dv;
  dv.title = "dV/dt of the paper's V";
  dv.spans = positiveSpans(t, trace.column("dV"), "dV/dt > 0");
  dv.lines.push_back({"dV/dt", t, trace.column("dV"), po::blue});
  dv.hlines.push_back({0.0});
  dv.y.label = plot::axisLabel("", "dV/dt", "rad\u00B2/s\u00B3");
  dv.legend = plot::LegendPlacement::Outside;
  dv.height = 200;
  addEventMarkers(dv, info, t, true);
  Panel dvm;
  dvm.title = "dV_M/dt of the inertia-weighted V_M";
  dvm.spans = positiveSpans(t, trace.column("dVM"), "dV_M/dt > 0");
  dvm.lines.push_back({"dV_M/dt", t, trace.column("dVM"), po::blue});
  dvm.hlines.push_back({0.0});
  dvm.y.label = plot::axisLabel("", "dV_M/dt", "W");
  dvm.legend = plot::LegendPlacement::Outside;
  dvm.height = 200;
  addEventMarkers(dvm, info, t, false);
  f.panels = {std::move(dv), std::move(dvm)};
  finishTimeFigure(f);
  return f;
}

plot::Figure disturbanceFigure(const sim::Trace& trace, const RunInfo& info) {
  if (!info.disturbance_onset || !std::isfinite(*info.disturbance_onset))
    throw std::invalid_argument(figureName(RunFigure::Disturbance) +
                                ": the run has no disturbance onset");
  const auto joints = requireColumns(RunFigure::Disturbance, trace);
  const auto& t = trace.column("t");
  const double onset = *info.disturbance_onset;
  const double t_from = t.empty() ? onset - 2.0 : std::max(t.front(), onset - 2.0);
  Figure f = jointFigure(
      "Fig. 15: disturbance rejection, error from t = " + number(onset) + " s" + runSuffix(info),
      joints);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Panel& p = f.panels[i];
    const int j = joints[i];
    auto [tw, ew] = from(t, trace.column(jointColumn("e", j)), t_from);
    p.lines.push_back({"", std::move(tw), std::move(ew), po::blue});
    p.hlines.push_back({0.0});
    p.markers.push_back({onset, i == 0 ? "disturbance on, t = " + number(onset) + " s" : "",
                         kOnsetColor, Dash::DashDot});
    p.y.label = plot::axisLabel("error", "e" + sub(j), "rad");
  }
  Panel& bottom = f.panels.back();
  bottom.x.min = t_from;
  if (!t.empty() && t.back() > t_from) bottom.x.max = t.back();
  finishTimeFigure(f);
  return f;
}

plot::Figure baseAttitudeFigure(const sim::Trace& trace, const RunInfo& info) {
  requireColumns(RunFigure::BaseAttitude, trace);
  const auto& t = trace.column("t");
  Figure f;
  f.title = "Base attitude: yaw of the free-floating base" + runSuffix(info);
  Panel p;
  p.lines.push_back({"", t, trace.column("base_yaw"), po::blue});
  p.hlines.push_back({0.0});
  p.y.label = plot::axisLabel("base yaw", "\u03C8", "rad");
  p.x.label = timeLabel();
  p.height = 240;
  addEventMarkers(p, info, t, true);
  f.panels.push_back(std::move(p));
  return f;
}

plot::Figure endEffectorPathFigure(const sim::Trace& trace, const RunInfo& info) {
  requireColumns(RunFigure::EndEffectorPath, trace);
  const auto& x = trace.column("ee_x");
  const auto& y = trace.column("ee_y");
  Figure f;
  f.title = "End-effector path in the inertial plane" + runSuffix(info);
  f.width = 520;
  Panel p;
  p.lines.push_back({"path", x, y, po::blue});
  if (!x.empty()) {
    // The end over the start, smaller: both visible when the path returns.
    p.points.push_back(
        {"start", {x.front()}, {y.front()}, po::bluish_green, plot::MarkerShape::Circle, 10});
    p.points.push_back(
        {"end", {x.back()}, {y.back()}, po::vermillion, plot::MarkerShape::Square, 6});
  }
  p.x.label = plot::axisLabel("", "x", "m");
  p.y.label = plot::axisLabel("", "y", "m");
  p.equal_aspect = true;
  p.legend = plot::LegendPlacement::Outside;
  p.height = 360;
  f.panels.push_back(std::move(p));
  return f;
}

plot::Figure phasePortraitFigure(const sim::Trace& trace, const RunInfo& info) {
  const auto joints = requireColumns(RunFigure::PhasePortrait, trace);
  static const char* const kTerms[] = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
  Figure f;
  f.title = "Phase portraits (e, \u0117) over the fuzzy rule grid" + runSuffix(info);
  f.width = 600;
  const plot::Color grid_line = plot::Color::hex(0x8C8C8C);
  for (int j : joints) {
    const auto& e = trace.column(jointColumn("e", j));
    const auto& de = trace.column(jointColumn("de", j));
    Panel p;
    p.title = "joint " + std::to_string(j);
    for (int k = 0; k <= 6; ++k) {
      const double c = -1.0 + k / 3.0;
      const Dash dash = (k == 0 || k == 6) ? Dash::Dashed : Dash::Dotted;
      p.markers.push_back({c, kTerms[k], grid_line, dash});
      p.hlines.push_back({c, "", grid_line, dash});
    }
    p.lines.push_back({"path", e, de, po::blue});
    if (!e.empty()) {
      p.points.push_back(
          {"start", {e.front()}, {de.front()}, po::bluish_green, plot::MarkerShape::Circle, 10});
      p.points.push_back(
          {"end", {e.back()}, {de.back()}, po::vermillion, plot::MarkerShape::Square, 6});
    }
    p.x.label = plot::axisLabel("error", "e" + sub(j), "rad");
    p.y.label = plot::axisLabel("error rate", "\u0117" + sub(j), "rad/s");
    p.x.grid = false;  // the rule grid is the grid
    p.y.grid = false;
    p.legend = plot::LegendPlacement::Outside;
    p.height = 300;
    f.panels.push_back(std::move(p));
  }
  return f;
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

plot::Figure comparisonFigure(const std::vector<LabeledTrace>& runs, const std::string& stem,
                              const std::string& case_name) {
  const auto& qs = quantities();
  const auto q =
      std::find_if(qs.begin(), qs.end(), [&](const Quantity& x) { return x.stem == stem; });
  if (q == qs.end())
    throw std::invalid_argument("comparisonFigure: unknown quantity '" + stem + "'");
  if (runs.empty()) throw std::invalid_argument("comparisonFigure: no runs");
  for (const auto& r : runs)
    if (!r.trace)
      throw std::invalid_argument("comparisonFigure: run '" + r.label + "' has no trace");
  const std::vector<int> joints =
      q->per_joint ? traceJoints(*runs.front().trace) : std::vector<int>{0};
  Figure f;
  f.title = "Controllers compared: " + q->name + (case_name.empty() ? "" : " \u2014 " + case_name);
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
    p.y.label = plot::axisLabel(q->name, q->symbol + (q->per_joint ? sub(j) : ""), q->unit);
    p.legend = plot::LegendPlacement::Outside;
    p.height = joints.size() == 1 ? 260.0 : jointPanelHeight(joints.size());
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

plot::Figure metricBarsFigure(const MetricTable& table) {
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
  Panel p;
  plot::BarChart b;
  b.categories = table.cases;
  for (std::size_t i = 0; i < table.controllers.size(); ++i)
    b.series.push_back({table.controllers[i], table.values[i]});
  p.bars = std::move(b);
  // The title names the metric; the axis its symbol (or name) and unit.
  p.y.label = table.symbol.empty() ? plot::axisLabel(table.metric, "", table.unit)
                                   : plot::axisLabel("", table.symbol, table.unit);
  p.legend = plot::LegendPlacement::Outside;
  p.height = 280;
  f.panels.push_back(std::move(p));
  return f;
}

std::vector<WrittenFigure> writeRunFigures(const sim::Trace& trace, const RunInfo& info,
                                           const plot::Fonts& fonts,
                                           const std::filesystem::path& out_dir) {
  std::vector<WrittenFigure> out;
  for (RunFigure which : allRunFigures()) {
    if (!hasFigure(which, trace, info)) continue;
    out.push_back(save(runFigure(which, trace, info), fonts, out_dir, figureStem(which),
                       figureCaption(which, info)));
  }
  return out;
}

std::vector<WrittenFigure> writeComparisonFigures(const std::vector<LabeledTrace>& runs,
                                                  const std::string& case_name,
                                                  const std::vector<std::string>& stems,
                                                  const std::vector<MetricTable>& tables,
                                                  const plot::Fonts& fonts,
                                                  const std::filesystem::path& out_dir) {
  std::vector<WrittenFigure> out;
  std::string labels;
  for (const auto& r : runs) labels += (labels.empty() ? "" : ", ") + r.label;
  for (const auto& stem : stems) {
    const auto& qs = quantities();
    const auto q =
        std::find_if(qs.begin(), qs.end(), [&](const Quantity& x) { return x.stem == stem; });
    if (q == qs.end())
      throw std::invalid_argument("writeComparisonFigures: unknown quantity '" + stem + "'");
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
