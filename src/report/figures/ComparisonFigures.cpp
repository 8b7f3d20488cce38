// The figures of several runs: one quantity of each over time, and a metric as grouped bars.
#include "report/figures/ComparisonFigures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureParts.h"
#include "report/figures/FigureSlots.h"
#include "report/figures/RunFigures.h"

namespace spacearm::report {

using graphics::plot::Dash;
using graphics::plot::Figure;
using graphics::plot::Panel;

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

graphics::plot::Figure comparisonFigure(const std::vector<LabeledTrace>& runs,
                                        const std::string& stem, const std::string& case_name,
                                        const std::vector<std::string>& joint_names) {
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
    if (q->per_joint) p.title = jointPanelTitle(j, joint_names);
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

namespace {

void checkTable(const MetricTable& table) {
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
}

}  // namespace

graphics::plot::Axis barValueAxis(const std::vector<MetricTable>& panels) {
  double lo = INFINITY, hi = 0.0;
  bool non_positive = false;
  for (const MetricTable& t : panels)
    for (const auto& row : t.values)
      for (double v : row) {
        if (!std::isfinite(v)) continue;
        if (v > 0.0) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        } else {
          non_positive = true;
        }
      }
  graphics::plot::Axis a;
  if (!(hi > 100.0 * lo)) return a;
  // Six decades below the largest value are as far as a bar's length reads; a value below them
  // (a law that tracks exactly, to rounding) is drawn near zero, on the linear part of a symlog.
  const double floor = hi * 1e-6;
  if (!non_positive && lo >= floor) {
    a.scale = graphics::plot::Scale::Log;
    return a;
  }
  a.scale = graphics::plot::Scale::SymLog;
  a.linear_width = std::max(lo, floor);
  return a;
}

graphics::plot::Figure metricBarsFigure(const MetricTable& table) {
  return metricBarsFigure(std::vector<MetricTable>{table});
}

graphics::plot::Figure metricBarsFigure(const std::vector<MetricTable>& panels) {
  if (panels.empty()) throw std::invalid_argument("metricBarsFigure: no tables");
  for (const MetricTable& t : panels) checkTable(t);
  const MetricTable& first = panels.front();
  const graphics::plot::Axis value_axis = barValueAxis(panels);
  Figure f;
  f.title =
      first.metric + (panels.size() > 1 ? " by joint and controller" : " by case and controller");
  f.width = kHalfSlot;
  for (const MetricTable& table : panels) {
    Panel p;
    if (panels.size() > 1) p.title = table.group;
    graphics::plot::BarChart b;
    b.categories = table.cases;
    for (std::size_t i = 0; i < table.controllers.size(); ++i)
      b.series.push_back({table.controllers[i], table.values[i]});
    p.bars = std::move(b);
    p.y = value_axis;
    // The title names the metric; the axis its symbol (or name) and unit.
    p.y.label = first.symbol.empty() ? graphics::plot::axisLabel(first.metric, "", first.unit)
                                     : graphics::plot::axisLabel("", first.symbol, first.unit);
    // The panels share their series: one legend, beside the first.
    p.legend = f.panels.empty() ? graphics::plot::LegendPlacement::Outside
                                : graphics::plot::LegendPlacement::Hidden;
    p.height = panels.size() > 1 ? 200 : 280;
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace spacearm::report
