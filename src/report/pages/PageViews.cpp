// The page views from the runs, and each view's JSON for the templates.
#include "report/pages/PageViews.h"

#include <algorithm>
#include <cmath>

#include "control/ControllerKind.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "report/sections/SectionParts.h"
#include "sim/MetricCatalog.h"

namespace spacearm::report {

namespace {

// What the pages say of a part the report was written without (ReportParts).
const char* kNoFigures =
    "This report was written without its figures (spacearm report --only did not name them): the "
    "pages show the tables alone; trace.csv and metrics.json are complete.";
const char* kNoFrames =
    "This report was written without the arm frames (spacearm report --only did not name them).";
const char* kNoAnimation =
    "This report was written without the animation (spacearm report --no-animation).";

// A metric's unit as a page writes it (the catalogue's "rad^2 s" as "rad² s").
std::string pageUnit(std::string unit) {
  for (std::size_t at; (at = unit.find("^2")) != std::string::npos;) unit.replace(at, 2, "\u00b2");
  return unit;
}

// A value of the metrics table: a metric that does not apply is a dash.
std::string metricCell(const std::optional<double>& v) {
  return v ? shortNumber(*v) : std::string("—");
}

}  // namespace

std::vector<std::string> jointKeys(std::size_t joints) {
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < joints; ++k) keys.push_back(model::jointLabel(k));
  return keys;
}

std::string jointDisplayName(const model::ManipulatorParameters& system, std::size_t joint) {
  const std::string name = model::jointName(system, static_cast<int>(joint));
  return name.empty() ? "joint " + model::jointLabel(joint) : name;
}

double jointValue(const std::optional<sim::RunMetrics>& m, std::size_t joint, const char* key) {
  if (!m || joint >= m->joints.size()) return NAN;
  return sim::jointMetricValue(m->joints[joint], key).value_or(NAN);
}

double worstJoint(const std::optional<sim::RunMetrics>& m, const char* key) {
  double worst = NAN;
  for (std::size_t k = 0; m && k < m->joints.size(); ++k) {
    const double v = jointValue(m, k, key);
    if (std::isfinite(v)) worst = std::isfinite(worst) ? std::max(worst, v) : v;
  }
  return worst;
}

namespace {

// The per-joint metrics' column headers when a table has a row per joint: as the field writes
// them, so that eight columns fit the page at 800 px (the definitions follow the table).
std::string abbreviationOf(const sim::MetricEntry& e) {
  static const std::pair<const char*, const char*> kShort[] = {
      {"iae", "IAE"},
      {"ise", "ISE"},
      {"itae", "ITAE"},
      {"overshoot_pct", "overshoot"},
      {"settling_time_s", "settling"},
      {"steady_state_error_tail", "SSE"},
      {"peak_torque", "peak |\u03c4|"},
      {"tracking_error_max", "max |e| moving"},
      {"tracking_error_rms", "RMS e moving"},
      {"saturated_share", "saturated"},
      {"lower_excess", "below"},
      {"upper_excess", "above"},
      {"velocity_excess", "rate over"}};
  for (const auto& [key, abbreviation] : kShort)
    if (std::string(key) == e.key) return abbreviation;
  return e.name;
}

}  // namespace

MetricTableView metricTableView(const scenario::ControllerRun& run,
                                const model::ManipulatorParameters& system) {
  const std::optional<sim::RunMetrics>& m = run.metrics;
  const std::size_t joints = m ? m->joints.size() : 0;
  MetricTableView v;
  for (std::size_t k = 0; k < joints; ++k)
    v.joints.push_back(model::jointTitle(system, static_cast<int>(k)));
  for (const sim::MetricEntry& e : sim::metricCatalog()) {
    if (e.per_joint) {
      MetricRowView row{e.name, e.definition, pageUnit(e.unit), abbreviationOf(e), {}};
      for (std::size_t k = 0; k < joints; ++k)
        row.values.push_back(metricCell(sim::jointMetricValue(m->joints[k], e.key)));
      v.per_joint.push_back(std::move(row));
    } else {
      const std::optional<double> value = m ? sim::runMetricValue(*m, e.key) : std::nullopt;
      v.per_run.push_back({e.name, e.definition, pageUnit(e.unit), metricCell(value)});
    }
  }
  if (m && m->has_motions)
    for (const sim::MetricEntry& e : sim::trackingMetricCatalog()) {
      MetricRowView row{e.name, e.definition, pageUnit(e.unit), abbreviationOf(e), {}};
      for (std::size_t k = 0; k < joints; ++k)
        row.values.push_back(metricCell(sim::jointMetricValue(m->joints[k], e.key)));
      v.per_joint.push_back(std::move(row));
    }
  if (m && m->task)
    for (const sim::MetricEntry& e : sim::taskMetricCatalog())
      v.per_run.push_back(
          {e.name, e.definition, pageUnit(e.unit), metricCell(sim::runMetricValue(*m, e.key))});
  const bool rows_by_joint = joints > kJointColumnsUpTo;
  if (m && m->has_limits)
    for (const sim::MetricEntry& e : sim::limitMetricCatalog()) {
      MetricRowView row{e.name, e.definition, pageUnit(e.unit), abbreviationOf(e), {}};
      for (std::size_t k = 0; k < joints; ++k)
        row.values.push_back(metricCell(sim::jointMetricValue(m->joints[k], e.key)));
      (rows_by_joint ? v.limits : v.per_joint).push_back(std::move(row));
    }
  // Shown under its own name, as metrics.json's one key the catalogue does not know.
  if (!run.result.ok) v.per_run.push_back({"failure", "", "", run.result.failure});
  if (rows_by_joint)
    for (std::size_t k = 0; k < joints; ++k) {
      const std::string joint = model::jointTitle(system, static_cast<int>(k));
      JointMetricRowView row{joint, {}}, limit_row{joint, {}};
      for (const MetricRowView& metric : v.per_joint) row.values.push_back(metric.values[k]);
      for (const MetricRowView& metric : v.limits) limit_row.values.push_back(metric.values[k]);
      v.by_joint.push_back(std::move(row));
      if (!v.limits.empty()) v.limits_by_joint.push_back(std::move(limit_row));
    }
  return v;
}

std::string worstJointCell(const std::optional<sim::RunMetrics>& m, const char* key,
                           const std::function<std::string(double)>& format,
                           const model::ManipulatorParameters& system) {
  std::size_t worst = 0;
  double value = NAN;
  for (std::size_t j = 0; m && j < m->joints.size(); ++j) {
    const double v = jointValue(m, j, key);
    if (std::isfinite(v) && !(v <= value)) value = v, worst = j;
  }
  if (!std::isfinite(value)) return format(value);
  return format(value) + ", " + jointDisplayName(system, worst);
}

IndexRunView indexRunView(const scenario::ControllerRun& run, std::size_t joints,
                          const model::ManipulatorParameters& system) {
  IndexRunView v;
  v.controller = control::nameOf(run.controller);
  v.ok = run.result.ok;
  v.peak_torque = fixed(worstJoint(run.metrics, "peak_torque"), 2);
  v.verdict = sim::verdictSummary(run.verdict);
  v.verdict_class = "run-" + sim::verdictKey(run.verdict.verdict);
  if (joints > kJointColumnsUpTo) {
    v.iae = {worstJointCell(
        run.metrics, "iae", [](double x) { return fixed(x, 4); }, system)};
    v.overshoot = {worstJointCell(
        run.metrics, "overshoot_pct", [](double x) { return fixed(x, 1); }, system)};
    v.sse = {worstJointCell(
        run.metrics, "steady_state_error_tail", [](double x) { return sci(x); }, system)};
    return v;
  }
  for (std::size_t k = 0; k < joints; ++k) {
    v.iae.push_back(fixed(jointValue(run.metrics, k, "iae"), 4));
    v.overshoot.push_back(fixed(jointValue(run.metrics, k, "overshoot_pct"), 1));
    v.sse.push_back(sci(jointValue(run.metrics, k, "steady_state_error_tail")));
  }
  return v;
}

sim::Verdict caseVerdict(const std::vector<scenario::ControllerRun>& runs) {
  static const sim::Verdict order[] = {sim::Verdict::Failed,     sim::Verdict::Diverging,
                                       sim::Verdict::NotSettled, sim::Verdict::Bounded,
                                       sim::Verdict::Settled,    sim::Verdict::OpenLoop};
  for (const sim::Verdict v : order)
    for (const auto& r : runs)
      if (r.verdict.verdict == v) return v;
  return sim::Verdict::OpenLoop;
}

std::vector<std::string> pageNotes(const ReportParts& parts) {
  std::vector<std::string> notes;
  if (!parts.figures) notes.push_back(kNoFigures);
  if (!parts.frames) notes.push_back(kNoFrames);
  if (parts.frames && !parts.animation) notes.push_back(kNoAnimation);
  return notes;
}

nlohmann::json toJson(const MetricTableView& v) {
  nlohmann::json per_run = nlohmann::json::array();
  const auto rows = [](const std::vector<MetricRowView>& in) {
    nlohmann::json out = nlohmann::json::array();
    for (const MetricRowView& r : in)
      out.push_back({{"name", r.name},
                     {"definition", r.definition},
                     {"unit", r.unit},
                     {"abbreviation", r.abbreviation},
                     {"values", r.values}});
    return out;
  };
  const auto jointRows = [](const std::vector<JointMetricRowView>& in) {
    nlohmann::json out = nlohmann::json::array();
    for (const JointMetricRowView& r : in)
      out.push_back({{"joint", r.joint}, {"values", r.values}});
    return out;
  };
  const nlohmann::json per_joint = rows(v.per_joint);
  for (const RunMetricRowView& r : v.per_run)
    per_run.push_back(
        {{"name", r.name}, {"definition", r.definition}, {"unit", r.unit}, {"value", r.value}});
  nlohmann::json j = {{"joints", v.joints},
                      {"per_joint", per_joint},
                      {"per_run", per_run},
                      {"rows_by_joint", !v.by_joint.empty()}};
  if (!v.by_joint.empty()) j["by_joint"] = jointRows(v.by_joint);
  if (!v.limits_by_joint.empty()) {
    j["rows_limits"] = true;
    j["limits"] = rows(v.limits);
    j["limits_by_joint"] = jointRows(v.limits_by_joint);
  }
  return j;
}

nlohmann::json toJson(const CaseRunView& v) {
  nlohmann::json j = {{"controller", v.controller},
                      {"ok", v.ok},
                      {"failure", v.failure ? nlohmann::json(*v.failure) : nlohmann::json()},
                      {"trace_csv", v.trace_csv},
                      {"metrics_json", v.metrics_json},
                      {"figures", toJson(v.figures)},
                      {"metrics", toJson(v.metrics)}};
  if (!v.figure_notes.empty()) j["figure_notes"] = v.figure_notes;
  if (v.metrics_note) j["metrics_note"] = *v.metrics_note;
  j["verdict"] = v.verdict;
  j["verdict_class"] = v.verdict_class;
  if (!v.verdict_reasons.empty()) j["verdict_reasons"] = {{"reasons", v.verdict_reasons}};
  if (v.gain_note) j["gain_note"] = *v.gain_note;
  if (v.plot_data) j["plot_data"] = *v.plot_data;
  return j;
}

nlohmann::json toJson(const CasePageView& v) {
  nlohmann::json runs = nlohmann::json::array();
  for (const CaseRunView& r : v.runs) runs.push_back(toJson(r));
  nlohmann::json j = {
      {"title", v.title},
      {"index_page", v.index_page},
      {"index_kicker", v.index_kicker},
      {"index_label", v.index_label},
      {"case", {{"name", v.case_name}, {"description", v.description}, {"source", v.source}}},
      {"comparison_figures", toJson(v.comparison_figures)},
      {"runs", runs}};
  if (v.comparison_note) j["comparison_note"] = *v.comparison_note;
  if (!v.page_notes.empty()) j["page_notes"] = v.page_notes;
  if (v.scenario) j["scenario"] = toJson(*v.scenario);
  if (v.frames) j["frames"] = toJson(*v.frames);
  if (v.script_dir)
    j["scripts"] = {{"three", *v.script_dir + "three.min.js"},
                    {"replay", *v.script_dir + "replay.js"},
                    {"plots", *v.script_dir + "plots.js"},
                    {"licence", *v.script_dir + "three-LICENSE.txt"}};
  return j;
}

nlohmann::json toJson(const IndexRunView& v) {
  return {{"controller", v.controller},
          {"ok", v.ok},
          {"iae", v.iae},
          {"overshoot", v.overshoot},
          {"sse", v.sse},
          {"peak_torque", v.peak_torque},
          {"verdict", v.verdict},
          {"verdict_class", v.verdict_class}};
}

nlohmann::json toJson(const IndexCaseView& v) {
  nlohmann::json runs = nlohmann::json::array();
  for (const IndexRunView& r : v.runs) runs.push_back(toJson(r));
  return {{"name", v.name},
          {"description", v.description},
          {"page", v.page},
          {"ok", v.ok},
          {"joints", v.joints},
          {"runs", runs},
          {"verdict", v.verdict},
          {"verdict_class", v.verdict_class},
          {"worst_joint", v.worst_joint}};
}

nlohmann::json toJson(const ComparisonView& v) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& cells : v.rows) rows.push_back({{"cells", cells}});
  nlohmann::json j = {{"headers", v.headers}, {"rows", rows}, {"figures", toJson(v.figures)}};
  if (v.note) j["note"] = *v.note;
  return j;
}

nlohmann::json toJson(const IndexView& v) {
  nlohmann::json cases = nlohmann::json::array(), readings = nlohmann::json::array(),
                 beyond = nlohmann::json::array(), study = nlohmann::json::array();
  for (const IndexCaseView& c : v.cases) cases.push_back(toJson(c));
  for (const ReadingView& r : v.readings) readings.push_back(toJson(r));
  for (const SystemSectionView& s : v.beyond) beyond.push_back(toJson(s));
  for (const SystemSectionView& s : v.study_systems) study.push_back(toJson(s));
  nlohmann::json j = {{"kicker", v.kicker},
                      {"title", v.title},
                      {"paper", v.paper_sections},
                      {"cases", cases},
                      {"comparison", toJson(v.comparison)},
                      {"provenance", toJson(v.provenance)}};
  if (!v.subtitle.empty()) j["subtitle"] = v.subtitle;
  if (v.paper_sections) {
    j["claims"] = toJson(v.claims);
    j["readings"] = readings;
  }
  if (v.fuzzy) j["fuzzy"] = toJson(*v.fuzzy);
  if (!v.study_systems.empty()) j["study_systems"] = {{"systems", study}};
  if (v.model) j["model"] = toJson(*v.model);
  if (v.model_note) j["model_note"] = *v.model_note;
  if (!v.beyond.empty()) j["beyond"] = {{"systems", beyond}};
  if (v.robustness) j["robustness"] = toJson(*v.robustness);
  if (!v.page_notes.empty()) j["page_notes"] = v.page_notes;
  if (v.script_dir)
    j["scripts"] = {{"three", *v.script_dir + "three.min.js"},
                    {"replay", *v.script_dir + "replay.js"},
                    {"licence", *v.script_dir + "three-LICENSE.txt"}};
  return j;
}

}  // namespace spacearm::report
