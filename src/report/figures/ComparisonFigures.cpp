// The figures of several runs: one quantity of each over time, and a metric as grouped bars.
#include "report/figures/ComparisonFigures.h"

#include <algorithm>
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

}  // namespace spacearm::report
