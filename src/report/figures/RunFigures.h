// The figures of one closed-loop run (the paper's Figs. 8-15 and more) and of run comparisons.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "model/ManipulatorParameters.h"
#include "sim/Trace.h"

namespace spacearm::report {

// Units (SI; docs/readings.md): q, e in rad, dq, de in rad/s, tau in N m. With S = K_D de + K_P e +
// z and s = K_D^-1 S a velocity error, K_D is taken as dimensionless, so S is in rad/s, K_P in 1/s,
// K_I in 1/s^2, V = 1/2 S^T S in rad^2/s^2 (dV/dt in rad^2/s^3), and V_M = 1/2 s^T M* s in J
// (dV_M/dt in W).

// What a figure needs to know about a run beyond its trace.
struct RunInfo {
  std::string case_name;                    // e.g. "step"
  std::string controller;                   // e.g. "fsmpid"
  double delta = 0.05;                      // boundary layer of sat(S/delta), rad/s
  std::optional<double> disturbance_onset;  // s; set for runs with a disturbance
  std::vector<double> reference_edges;      // s, the instants the reference jumps
  // joint_names[k]: the name of joint k + 2 ("" or past the end: none), for panel titles.
  std::vector<std::string> joint_names;
  // limits[k]: the limits in force on joint k + 2 (empty or past the end: none), drawn as lines
  // on the torque and angle figures.
  std::vector<model::JointLimits> limits;
};

// The figures of one run, in report order.
enum class RunFigure {
  Gains,       // Fig. 8: K_P, K_D, K_I per joint
  Trajectory,  // Fig. 9: q_d and q per joint
  Error,       // Fig. 10: e per joint
  Torque,      // Fig. 11: tau per joint, with the disturbance torque where there is one
  // Fig. 12: one panel of S_k per joint, the band +-delta shaded, and a panel of every |S_k| on a
  // log axis with delta marked (the band is thin beside the start of a step; the decades show
  // how far S falls into it). With delta <= 0 (the sgn variant): no band and no |S| panel.
  SlidingSurface,
  Lyapunov,  // Fig. 13: V; V_M, on log axes (they fall over many decades)
  // Fig. 14: dV/dt and dV_M/dt on symlog axes (the linear width, chosen from the data, in the
  // panel title), each with the spans where it is > 0 shaded (positiveIntervals, gaps under
  // 1/2000 of the run merged: below half a point on the page).
  LyapunovRate,
  Disturbance,       // Fig. 15: e_k from onset - 2 s to the end, the onset marked
  BaseAttitude,      // beyond the paper: the base's yaw
  EndEffectorPath,   // beyond the paper: in the x-y plane, equal aspect
  PhasePortrait,     // beyond the paper: e_k against de_k over the fuzzy rule grid
  ExternalWrench,    // beyond the paper: the external force and torque on each body that has one
  EndEffectorError,  // beyond the paper: a task run's end-effector error and base rate
};
// In report order: the rows of runFigureTable (RunFigureTable.h), which says for each figure its
// stem, caption, drawing and the columns and laws it needs.
std::vector<RunFigure> allRunFigures();

// The stable file stem ("fig08-gains", ..., "phase-portrait") and a one-sentence caption.
std::string figureStem(RunFigure which);
std::string figureCaption(RunFigure which, const RunInfo& info);

// The active joints of a trace: the numbers k = 2, 3, ... for which "q<k>" exists, consecutive
// from 2. Throws std::invalid_argument when there is no "q2".
std::vector<int> traceJoints(const sim::Trace& trace);

// The trace columns a figure needs that the trace lacks (empty: it can be drawn).
std::vector<std::string> missingColumns(RunFigure which, const sim::Trace& trace);
// Whether the figure can be drawn: no column missing and, for Disturbance, an onset in info.
bool hasFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info);

// One figure. Throws std::invalid_argument naming the first missing column (or, for
// Disturbance, the missing disturbance onset); see hasFigure.
graphics::plot::Figure runFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info);

// An interval [t0, t1] of time.
struct Interval {
  double t0 = 0.0, t1 = 0.0;
};
// The intervals where x > 0 (strictly; a non-finite sample counts as not positive), with the
// ends interpolated linearly to the zero crossing between a positive and a non-positive sample
// (a run of positive samples starting or ending the series ends at that sample). Intervals
// separated by a gap of at most min_gap are merged. t non-decreasing, same size as x (else
// std::invalid_argument).
std::vector<Interval> positiveIntervals(const std::vector<double>& t, const std::vector<double>& x,
                                        double min_gap = 0.0);

// Several runs in one figure.
struct LabeledTrace {
  std::string label;  // legend entry, e.g. the controller's name
  const sim::Trace* trace = nullptr;
};
// One panel per joint (joints of the first run) with the per-joint column <stem><k> of every run
// ("e", "q", "dq", "de", "tau", "u", "S"), or one panel for a scalar column ("V", "dV", "VM",
// "dVM", "base_yaw", "ke"). Throws std::invalid_argument for an unknown stem, no runs, a null trace
// or a missing column (named, with the run's label). joint_names as RunInfo's, for the titles.
graphics::plot::Figure comparisonFigure(const std::vector<LabeledTrace>& runs,
                                        const std::string& stem, const std::string& case_name,
                                        const std::vector<std::string>& joint_names = {});

// A metric over categories (cases, or one case's joints) and controllers (series) as grouped
// bars.
struct MetricTable {
  std::string metric;              // e.g. "IAE of joint 2"
  std::string symbol;              // e.g. "IAE₂"
  std::string unit;                // e.g. "rad s"
  std::vector<std::string> cases;  // the categories
  std::vector<std::string> controllers;
  std::vector<std::vector<double>> values;  // [controller][case]; NaN: not measured (no bar)
  std::string group;                        // the panel's title when a figure has several
};
// Throws std::invalid_argument when values is not controllers x cases or there are no cases.
graphics::plot::Figure metricBarsFigure(const MetricTable& table);
// One metric in several panels (e.g. a case each, its joints the categories), one figure;
// the tables share metric, symbol and unit (the first's name the figure). Throws as above, and
// for no tables.
graphics::plot::Figure metricBarsFigure(const std::vector<MetricTable>& panels);
// The value axis of bars: linear unless the positive values span more than two decades, then
// log; symlog when some values are 0 or below or lie more than six decades under the largest
// (linear below the smallest positive value, or below the sixth decade under the largest).
graphics::plot::Axis barValueAxis(const std::vector<MetricTable>& panels);

// A saved figure: file names relative to the output folder, and its caption.
struct WrittenFigure {
  std::string stem;           // e.g. "fig08-gains"
  std::string png, svg, pdf;  // "fig08-gains.png", ...
  std::string caption;
};
// Saves every figure the run has (hasFigure) as <out_dir>/<stem>.png (2x), .svg and .pdf, in
// the order of allRunFigures; creates out_dir. Same inputs, same bytes.
std::vector<WrittenFigure> writeRunFigures(const sim::Trace& trace, const RunInfo& info,
                                           const graphics::plot::Fonts& fonts,
                                           const std::filesystem::path& out_dir);

// Saves comparisonFigure for each stem whose column every run has ("compare-<stem>") and
// metricBarsFigure for each table ("bars-<i>", i from 1), under out_dir.
std::vector<WrittenFigure> writeComparisonFigures(const std::vector<LabeledTrace>& runs,
                                                  const std::string& case_name,
                                                  const std::vector<std::string>& stems,
                                                  const std::vector<MetricTable>& tables,
                                                  const graphics::plot::Fonts& fonts,
                                                  const std::filesystem::path& out_dir,
                                                  const std::vector<std::string>& joint_names = {});

}  // namespace spacearm::report
