// The comparison section from the cases' runs' metrics.
#include "report/sections/ComparisonSection.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "control/ControllerKind.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/RunFigures.h"
#include "report/sections/SectionParts.h"
#include "sim/MetricCatalog.h"

namespace spacearm::report {

namespace {

// Beyond kJointColumnsUpTo joints the table gives each run's worst joint, and the bars are one
// figure per metric, a panel per case, its joints the categories.

// The runs compared, their cases and controllers in the order they first come. The joint laws
// alone: gjm-rmrc follows an end-effector task, not the references, and its case page and the
// claims audit give its task metrics.
struct Compared {
  std::vector<std::string> cases;
  std::vector<control::ControllerKind> controllers;
  std::size_t joints = 0;
  std::vector<std::pair<std::string, const scenario::ControllerRun*>> runs;  // (case, run)
  std::map<std::string, const model::ManipulatorParameters*> systems;        // by case

  const scenario::ControllerRun* find(const std::string& c, control::ControllerKind k) const {
    for (const auto& [case_name, run] : runs)
      if (case_name == c && run->controller == k) return run;
    return nullptr;
  }
};

Compared comparedRuns(const std::vector<ReportCase>& cases) {
  Compared out;
  for (const ReportCase& rc : cases)
    for (const scenario::ControllerRun& run : rc.runs) {
      if (run.controller == control::ControllerKind::OpenLoop ||
          run.controller == control::ControllerKind::GjmRmrc)
        continue;
      const std::string& c = rc.scenario.name;
      if (std::find(out.cases.begin(), out.cases.end(), c) == out.cases.end())
        out.cases.push_back(c);
      if (std::find(out.controllers.begin(), out.controllers.end(), run.controller) ==
          out.controllers.end())
        out.controllers.push_back(run.controller);
      out.joints = std::max(out.joints, run.metrics ? run.metrics->joints.size() : 0);
      out.runs.emplace_back(c, &run);
      out.systems[c] = &rc.scenario.system;
    }
  return out;
}

// A run metric by its catalogue key; NaN when the run has none.
double runValue(const std::optional<sim::RunMetrics>& m, const char* key) {
  return m ? sim::runMetricValue(*m, key).value_or(NAN) : NAN;
}

std::vector<std::vector<std::string>> comparisonRows(const Compared& cmp) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : cmp.cases)
    for (const control::ControllerKind k : cmp.controllers) {
      const scenario::ControllerRun* r = cmp.find(c, k);
      if (!r) continue;
      const std::optional<sim::RunMetrics>& m = r->metrics;
      std::vector<std::string> cells = {c, control::nameOf(k)};
      if (cmp.joints <= kJointColumnsUpTo) {
        for (std::size_t j = 0; j < cmp.joints; ++j)
          cells.push_back(fixed(jointValue(m, j, "iae"), 4));
        for (std::size_t j = 0; j < cmp.joints; ++j)
          cells.push_back(fixed(jointValue(m, j, "overshoot_pct"), 1));
      } else {
        const model::ManipulatorParameters& system = *cmp.systems.at(c);
        cells.push_back(worstJointCell(
            m, "iae", [](double x) { return fixed(x, 4); }, system));
        cells.push_back(worstJointCell(
            m, "overshoot_pct", [](double x) { return fixed(x, 1); }, system));
      }
      cells.push_back(sci(worstJoint(m, "steady_state_error_tail")));
      cells.push_back(fixed(worstJoint(m, "peak_torque"), 2));
      cells.push_back(fixed(runValue(m, "effort"), 2));
      cells.push_back(fixed(runValue(m, "chattering"), 2));
      cells.push_back(fixed(runValue(m, "base_rotation_max"), 3));
      cells.push_back(fixed(runValue(m, "recovery_time_s"), 2));
      rows.push_back(std::move(cells));
    }
  return rows;
}

// A bar chart of the comparison: one metric of every controller in every case.
struct Bar {
  std::string stem, metric, symbol, unit;
  std::function<double(const std::optional<sim::RunMetrics>&)> value;
};

std::vector<Bar> comparisonBars(std::size_t joints) {
  std::vector<Bar> bars;
  const std::vector<std::string> keys = jointKeys(joints <= kJointColumnsUpTo ? joints : 0);
  for (std::size_t j = 0; j < keys.size(); ++j)
    bars.push_back({"iae" + keys[j], "IAE of joint " + keys[j],
                    "IAE" + graphics::plot::subscript(std::stoi(keys[j])), "rad s",
                    [j](const auto& m) { return jointValue(m, j, "iae"); }});
  for (std::size_t j = 0; j < keys.size(); ++j)
    bars.push_back({"overshoot" + keys[j], "overshoot of joint " + keys[j], "overshoot", "%",
                    [j](const auto& m) { return jointValue(m, j, "overshoot_pct"); }});
  bars.push_back({"peak-torque", "peak torque", "max |\u03c4|", "N m",
                  [](const auto& m) { return worstJoint(m, "peak_torque"); }});
  bars.push_back({"effort", "control effort", "\u222b\u03c4\u1d40\u03c4 dt", "N\u00b2 m\u00b2 s",
                  [](const auto& m) { return runValue(m, "effort"); }});
  return bars;
}

// A per-joint metric as one figure: a panel per case, the case's joints grouped.
struct JointBar {
  std::string stem, metric, symbol, unit, key;
};

std::vector<MetricTable> jointBarPanels(const Compared& cmp, const JointBar& b) {
  std::vector<MetricTable> panels;
  for (const auto& c : cmp.cases) {
    MetricTable t;
    t.metric = b.metric;
    t.symbol = b.symbol;
    t.unit = b.unit;
    t.group = c;
    const scenario::ControllerRun* any = nullptr;
    for (const control::ControllerKind k : cmp.controllers)
      if (const auto* r = cmp.find(c, k); r && r->metrics && !any) any = r;
    if (!any) continue;
    for (std::size_t j = 0; j < any->metrics->joints.size(); ++j)
      t.cases.push_back(jointDisplayName(*cmp.systems.at(c), j));
    for (const control::ControllerKind k : cmp.controllers) {
      const scenario::ControllerRun* r = cmp.find(c, k);
      if (!r) continue;
      t.controllers.push_back(control::nameOf(k));
      std::vector<double> v;
      for (std::size_t j = 0; j < t.cases.size(); ++j)
        v.push_back(jointValue(r->metrics, j, b.key.c_str()));
      t.values.push_back(std::move(v));
    }
    panels.push_back(std::move(t));
  }
  return panels;
}

std::vector<FigureView> jointGroupedFigures(const Compared& cmp, const graphics::plot::Fonts& fonts,
                                            const std::filesystem::path& dir) {
  std::vector<FigureView> figures;
  for (const JointBar& b :
       {JointBar{"iae", "IAE", "IAE", "rad s", "iae"},
        JointBar{"overshoot", "overshoot", "overshoot", "%", "overshoot_pct"}}) {
    const std::vector<MetricTable> panels = jointBarPanels(cmp, b);
    if (panels.empty()) continue;
    figures.push_back(saveFigureView(metricBarsFigure(panels), fonts, dir, "comparison",
                                     "bars-" + b.stem,
                                     "The " + b.metric +
                                         " of every joint under every controller, a panel per "
                                         "case."));
  }
  return figures;
}

std::vector<FigureView> comparisonFigures(const Compared& cmp, const graphics::plot::Fonts& fonts,
                                          const std::filesystem::path& dir) {
  std::vector<FigureView> figures;
  if (cmp.cases.empty()) return figures;
  if (cmp.joints > kJointColumnsUpTo) figures = jointGroupedFigures(cmp, fonts, dir);
  for (const Bar& b : comparisonBars(cmp.joints)) {
    MetricTable t;
    t.metric = b.metric;
    t.symbol = b.symbol;
    t.unit = b.unit;
    t.cases = cmp.cases;
    for (const control::ControllerKind k : cmp.controllers) {
      t.controllers.push_back(control::nameOf(k));
      std::vector<double> v;
      for (const auto& c : cmp.cases) {
        const scenario::ControllerRun* r = cmp.find(c, k);
        v.push_back(r ? b.value(r->metrics) : NAN);
      }
      t.values.push_back(v);
    }
    figures.push_back(saveFigureView(metricBarsFigure(t), fonts, dir, "comparison",
                                     "bars-" + b.stem,
                                     "The " + b.metric + " of every controller in every case."));
  }
  return figures;
}

std::vector<std::string> comparisonHeaders(std::size_t joints) {
  std::vector<std::string> headers = {"case", "controller"};
  if (joints > kJointColumnsUpTo) {
    headers.push_back("IAE, worst joint");
    headers.push_back("overshoot %, worst joint");
  }
  const std::vector<std::string> keys = jointKeys(joints <= kJointColumnsUpTo ? joints : 0);
  for (const auto& j : keys) headers.push_back("IAE" + graphics::plot::subscript(std::stoi(j)));
  for (const auto& j : keys)
    headers.push_back("overshoot" + graphics::plot::subscript(std::stoi(j)) + " %");
  for (const char* h : {"steady-state error", "peak |\u03c4|", "effort", "chattering",
                        "base rotation", "recovery (s)"})
    headers.push_back(h);
  return headers;
}

}  // namespace

ComparisonView comparisonSection(const std::vector<ReportCase>& cases,
                                 const graphics::plot::Fonts& fonts,
                                 const std::filesystem::path& dir, bool with_figures) {
  const Compared cmp = comparedRuns(cases);
  ComparisonView v;
  v.headers = comparisonHeaders(cmp.joints);
  v.rows = comparisonRows(cmp);
  if (with_figures)
    v.figures = comparisonFigures(cmp, fonts, dir);
  else
    v.note = kNoFiguresHere;
  return v;
}

}  // namespace spacearm::report
