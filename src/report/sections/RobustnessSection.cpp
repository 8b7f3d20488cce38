// The robustness and tuning section: tables, the sweep's page, the tuned scenarios.
#include "report/sections/RobustnessSection.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/AtomicFile.h"
#include "base/JoinedText.h"
#include "base/QuotedText.h"
#include "report/figures/FigureSlots.h"
#include "report/pages/FigureContext.h"
#include "report/pages/SweepPage.h"
#include "report/sections/SectionParts.h"
#include "scenario/ScenarioWriter.h"
#include "sim/Trace.h"
#include "study/SweepStatistics.h"
#include "sweep/SweepCsv.h"
#include "sweep/SweepRun.h"

namespace spacearm::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The sweep's figures the index shows (all are on the sweep's own page).
// (Not the peak torque: it is the torque at t = 0+, set by the gains and the initial error
// whatever the plant, the same in every run.)
const char* const kIndexFigures[] = {"iae", "overshoot_pct", "base_rotation_max"};

// Why a report has no tuned gains (study/RobustnessStudy.cpp's tunedCase).
const char* kNoTunedCase =
    "No case was tuned: a case is tuned when it runs both fsmpid and smpid, has a reference step "
    "or pulse, and gives its controller the plant's own model (no [estimate]); none of this "
    "report's cases does.";

const ReportCase* findCase(const std::vector<ReportCase>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.scenario.name == name) return &c;
  return nullptr;
}

const sim::RunMetrics* metricsOf(const ReportCase& c, control::ControllerKind controller) {
  for (const auto& r : c.runs)
    if (r.controller == controller && r.result.ok && r.metrics) return &*r.metrics;
  return nullptr;
}

const SweepMetric* pageMetric(const std::string& key) {
  for (const auto& m : sweepPageMetrics())
    if (m.key == key) return &m;
  return nullptr;
}

// A controller's finite values of a sweep page metric, ascending.
std::vector<double> sweptValues(const sweep::SweepData& d, const std::string& controller,
                                const SweepMetric& m) {
  std::vector<double> v = sweepValues(d, controller, m);
  std::sort(v.begin(), v.end());
  return v;
}

// The largest steady-state error over a controller's finished runs (every joint).
double worstSteadyStateError(const sweep::SweepData& d, const std::string& controller) {
  double w = NAN;
  for (const auto& r : d.rows) {
    if (r.controller != controller || !r.ok) continue;
    for (std::size_t i = 0; i < d.columns.metrics.size(); ++i)
      if (d.columns.metrics[i].rfind("steady_state_error_tail_", 0) == 0 && r.metrics[i])
        w = std::isnan(w) ? *r.metrics[i] : std::max(w, *r.metrics[i]);
  }
  return w;
}

// How many of a controller's sweep runs finished, and how many failed.
std::pair<long, long> finishedAndFailed(const sweep::SweepData& d, const std::string& controller) {
  long ok = 0, failed = 0;
  for (const auto& r : d.rows)
    if (r.controller == controller) (r.ok ? ok : failed) += 1;
  return {ok, failed};
}

std::string cell(const std::optional<double>& x) {
  return x ? shortNumber(*x) : std::string("\u2014");
}

std::string medianAndRange(const std::vector<double>& v) {
  if (v.empty()) return "\u2014";
  return shortNumber(study::quantile(v, 0.5)) + " (" + shortNumber(v.front()) + " \u2013 " +
         shortNumber(v.back()) + ")";
}

// How a command names a case: an embedded case by its name, a file by its path (as given).
std::string caseWord(const scenario::Scenario& sc) {
  return sc.source.rfind("embedded:", 0) == 0 ? sc.name : sc.source;
}

std::string tunedFile(const study::CaseTuning& t) {
  return "tuned-" + t.case_name + "-smpid.toml";
}

// The command that makes the same tuning (its judged runs), for the page: each value one shell
// word, so that a copied command runs as shown.
std::string tuneCommand(const study::CaseTuning& t, const std::vector<ReportCase>& cases) {
  auto word = [](const std::string& s) { return " " + base::shellQuoted(s); };
  std::string limits;
  for (const auto& l : t.tuning.limits) limits += " --limit" + word(l.text());
  const ReportCase* rc = findCase(cases, t.case_name);
  return "spacearm tune" + word(rc ? caseWord(rc->scenario) : t.case_name) +
         " --controller smpid --objective" + word(t.tuning.objective) + limits + " --duration" +
         word(sim::formatNumber(t.judged_duration)) + " --accuracy" +
         word(sim::formatNumber(t.tuning.accuracy)) +
         (t.tuning.method ? " --method" + word(sim::toString(*t.tuning.method)) : std::string()) +
         (t.tuning.output_interval > 0
              ? " --output-interval" + word(sim::formatNumber(t.tuning.output_interval))
              : std::string()) +
         " --evaluations" + word(std::to_string(t.tuning.evaluations)) + " --polish-share" +
         word(sim::formatNumber(t.tuning.polish_share)) + " --seed" +
         word(std::to_string(t.tuning.seed));
}

TableView sweepTable(const study::RobustnessEvidence& e) {
  std::vector<TableRowView> rows;
  const SweepMetric* iae = pageMetric("iae");
  const SweepMetric* os = pageMetric("overshoot_pct");
  const SweepMetric* peak = pageMetric("peak_torque");
  const SweepMetric* rot = pageMetric("base_rotation_max");
  for (const auto& c : sweep::sweptControllers(e.sweep_case)) {
    const auto [ok, failed] = finishedAndFailed(e.data, c);
    const double sse = worstSteadyStateError(e.data, c);
    rows.push_back(
        {{c, std::to_string(ok) + " of " + std::to_string(ok + failed),
          medianAndRange(sweptValues(e.data, c, *iae)), medianAndRange(sweptValues(e.data, c, *os)),
          medianAndRange(sweptValues(e.data, c, *peak)),
          medianAndRange(sweptValues(e.data, c, *rot)),
          std::isnan(sse) ? std::string("\u2014") : shortNumber(sse)},
         std::nullopt});
  }
  return {"The sweep: median (smallest \u2013 largest) over the drawn plants",
          {"Controller", "Finished", "IAE (rad s)", "Overshoot (%)", "Peak torque (N m)",
           "Base rotation (rad)", "Largest SSE (rad)"},
          std::move(rows)};
}

TableView tuningTable(const study::RobustnessEvidence& e, const std::vector<ReportCase>& cases) {
  std::vector<TableRowView> rows;
  for (const study::CaseTuning& t : e.tunings) {
    if (!t.search) {
      const std::string dash = "\u2014";
      rows.push_back(
          {{t.case_name, dash, dash, dash, dash, dash, "not tuned: " + t.failure}, std::nullopt});
      continue;
    }
    const std::vector<double>& x = t.search->x;
    const control::JointGains k = tune::lawGains(t.tuned, control::ControllerKind::Smpid).gains();
    const ReportCase* rc = findCase(cases, t.case_name);
    const sim::RunMetrics* centre = rc ? metricsOf(*rc, control::ControllerKind::Smpid) : nullptr;
    const study::ComparedMetric& iae = study::comparedMetrics().front();
    rows.push_back(
        {{t.case_name, sim::formatNumber(t.judged_duration) + " s",
          shortNumber(t.tuning.limits.front().bound),
          // Three decimals: K'_p, K'_d in [0, 1] (a polish's 1e-17 on the edge is 0).
          fixed(x[0], 3) + ", " + fixed(x[1], 3) + ", " + fixed(x[2], 3),
          shortNumber(k.KP) + ", " + shortNumber(k.KD) + ", " + shortNumber(k.KI),
          (centre ? cell(study::comparedValue(*centre, iae)) : "\u2014") + " \u2192 " +
              (t.tuned_metrics ? cell(study::comparedValue(*t.tuned_metrics, iae)) : "\u2014"),
          std::to_string(t.search->evaluations) +
              (t.search->feasible ? "" : ", none within the limit") +
              (t.failure.empty() ? "" : "; " + t.failure)},
         std::nullopt});
  }
  return {
      "Tuned fixed gains (smpid): least IAE (rad s) with every joint's peak torque at most "
      "fsmpid's",
      {"Case", "Judged", "Limit (N m)", "K'_p, K'_d, \u03b1", "K_P, K_D, K_I",
       "IAE centre \u2192 tuned", "Runs"},
      std::move(rows)};
}

TableView comparisonTable(const std::vector<study::MetricComparison>& comparisons) {
  std::vector<TableRowView> rows;
  for (const auto& c : comparisons) {
    const std::string unit = *c.metric.unit ? std::string(" (") + c.metric.unit + ")" : "";
    auto value = [](double x) { return std::isinf(x) ? std::string("never") : shortNumber(x); };
    rows.push_back({{c.case_name, std::string(c.metric.name) + unit, value(c.fsmpid),
                     value(c.centre), value(c.tuned), toString(c.beats)},
                    c.beats == study::Beats::Both      ? "beats-both"
                    : c.beats == study::Beats::Neither ? "beats-neither"
                                                       : "beats-one"});
  }
  return {"fsmpid against fixed gains, per metric and case (lower is better)",
          {"Case", "Metric", "fsmpid", "Centre gains", "Tuned gains", "fsmpid beats"},
          std::move(rows)};
}

// robustness/ (`out`): the runs' table, the sweep's page when `figures`, a tuned scenario per
// tuned case.
void writeRobustnessFiles(const study::RobustnessEvidence& e, const graphics::plot::Fonts& fonts,
                          const fs::path& out, bool figures) {
  fs::create_directories(out / "sweep");
  // The runs' table without the wall times, so that the report is the same bytes every time.
  base::writeFileAtomic(out / "runs.csv", sweep::runsCsv(e.data, false));
  if (figures)
    base::writeFileAtomic(out / "sweep" / "index.html",
                          writeSweepPage(
                              e.data, fonts,
                              [&](const fs::path& rel, const std::string& bytes) {
                                base::writeFileAtomic(out / "sweep" / rel, bytes);
                              },
                              SweepDataLink{"../runs.csv", false}));
  for (const study::CaseTuning& t : e.tunings)
    if (t.search)
      base::writeFileAtomic(out / tunedFile(t), scenario::resolvedScenarioToml(t.tuned));
}

std::string sweepSummary(const study::RobustnessEvidence& e) {
  return std::to_string(e.sweep.runs) + " runs each of " +
         base::joined(sweep::sweptControllers(e.sweep_case), ", ") + " on " + e.sweep_case.name +
         " (" + sim::formatNumber(e.sweep_case.run.duration) + " s), each plant's " +
         base::joined(e.sweep.parameters, ", ") + " drawn (" + e.sweep.distribution + ", seed " +
         std::to_string(e.sweep.seed) + ") within \u00b1" +
         sim::formatNumber(100 * e.sweep.spread) +
         " % of the controller's model, which the controller keeps; integrator accuracy " +
         sim::formatNumber(e.sweep_case.run.integrator.accuracy) + ".";
}

// The index's sweep figures that the sweep's page drew.
std::vector<FigureView> sweepFigures(const fs::path& dir) {
  std::vector<FigureView> figs;
  for (const char* key : kIndexFigures) {
    const SweepMetric* m = pageMetric(key);
    if (!fs::exists(dir / "robustness" / "sweep" / (std::string(key) + ".png"))) continue;
    figs.push_back(figureContext(dir, "robustness/sweep/" + std::string(key) + ".png",
                                 "box plots and ECDFs of " + m->name + " over the sweep",
                                 m->name + " per run: " + m->how + ".", kFigureDensity));
  }
  return figs;
}

// Each tuned scenario with the command that makes it again.
std::vector<TunedFileView> tuningFiles(const study::RobustnessEvidence& e,
                                       const std::vector<ReportCase>& cases) {
  std::vector<TunedFileView> tunings;
  for (const study::CaseTuning& t : e.tunings)
    if (t.search)
      tunings.push_back({t.case_name, "robustness/" + tunedFile(t), tuneCommand(t, cases)});
  return tunings;
}

std::string comparisonSummary(const std::vector<study::MetricComparison>& comparisons,
                              const study::RobustnessEvidence& e) {
  if (comparisons.empty())
    return e.tunings.empty() ? std::string("Nothing to compare: no case was tuned (above).")
                             : "No comparison: no tuned case has finished fsmpid, smpid and "
                               "tuned-gain runs to compare.";
  long both = 0, centre_only = 0, tuned_only = 0, neither = 0;
  for (const auto& c : comparisons)
    (c.beats == study::Beats::Both         ? both
     : c.beats == study::Beats::CentreOnly ? centre_only
     : c.beats == study::Beats::TunedOnly  ? tuned_only
                                           : neither) += 1;
  return "Of " + std::to_string(comparisons.size()) + " (case, metric) pairs, fsmpid beats both " +
         "fixed-gain runs on " + std::to_string(both) + ", only the centre gains on " +
         std::to_string(centre_only) + ", only the tuned gains on " + std::to_string(tuned_only) +
         " and neither on " + std::to_string(neither) + " (beating means lower by more than " +
         sim::formatNumber(100 * study::kBeatMargin) + " %, chattering " +
         sim::formatNumber(100 * study::kChatteringBeatMargin) + " %: the metrics' accuracy).";
}

// summary.json's sweep: its settings and each controller's distributions.
json sweepSummaryJson(const study::RobustnessEvidence& e) {
  json sweep = {{"case", e.sweep_case.name},
                {"runs", e.sweep.runs},
                {"spread", e.sweep.spread},
                {"seed", e.sweep.seed},
                {"parameters", e.sweep.parameters},
                {"duration", e.sweep_case.run.duration},
                {"accuracy", e.sweep_case.run.integrator.accuracy}};
  json per = json::object();
  for (const auto& c : sweep::sweptControllers(e.sweep_case)) {
    const auto [ok, failed] = finishedAndFailed(e.data, c);
    json entry = {{"finished", ok}, {"failed", failed}};
    for (const char* key : {"iae", "overshoot_pct", "peak_torque", "chattering"}) {
      const std::vector<double> v = sweptValues(e.data, c, *pageMetric(key));
      if (!v.empty())
        entry[key] = {{"median", study::quantile(v, 0.5)}, {"min", v.front()}, {"max", v.back()}};
    }
    const double sse = worstSteadyStateError(e.data, c);
    entry["steady_state_error_max"] = std::isnan(sse) ? json(nullptr) : json(sse);
    per[c] = entry;
  }
  sweep["controllers"] = per;
  return sweep;
}

// summary.json's "robustness": the numbers behind the tables.
json robustnessSummary(const study::RobustnessEvidence& e,
                       const std::vector<study::MetricComparison>& comparisons) {
  json s;
  s["sweep"] = sweepSummaryJson(e);
  json st = json::array();
  for (const study::CaseTuning& t : e.tunings) {
    json entry = {{"case", t.case_name},
                  {"judged_duration", t.judged_duration},
                  {"accuracy", t.tuning.accuracy},
                  {"peak_torque_limit", t.tuning.limits.front().bound},
                  {"failure", t.failure}};
    if (t.search)
      entry["search"] = {{"KPN", t.search->x[0]},
                         {"KDN", t.search->x[1]},
                         {"alpha", t.search->x[2]},
                         {"feasible", t.search->feasible},
                         {"evaluations", t.search->evaluations},
                         {"judged_iae", t.search->best.objective}};
    st.push_back(entry);
  }
  s["tunings"] = st;
  json sc = json::array();
  for (const auto& c : comparisons)
    sc.push_back({{"case", c.case_name},
                  {"metric", c.metric.key},
                  {"fsmpid", c.fsmpid},
                  {"centre", c.centre},
                  {"tuned", c.tuned},
                  {"fsmpid_beats", toString(c.beats)}});
  s["comparisons"] = sc;
  return s;
}

}  // namespace

std::vector<study::MetricComparison> gainComparisons(const study::RobustnessEvidence& e,
                                                     const std::vector<ReportCase>& cases) {
  std::vector<study::MetricComparison> out;
  for (const study::CaseTuning& t : e.tunings) {
    const ReportCase* rc = findCase(cases, t.case_name);
    if (!rc || !t.tuned_metrics) continue;
    const sim::RunMetrics* f = metricsOf(*rc, control::ControllerKind::Fsmpid);
    const sim::RunMetrics* c = metricsOf(*rc, control::ControllerKind::Smpid);
    if (!f || !c) continue;
    for (auto& m : study::compareGains(t.case_name, *f, *c, *t.tuned_metrics)) out.push_back(m);
  }
  return out;
}

study::RobustnessClaimsEvidence robustnessClaimsEvidence(const study::RobustnessEvidence& e,
                                                         const std::vector<ReportCase>& cases) {
  study::RobustnessClaimsEvidence r;
  r.sweep_case = e.sweep_case.name;
  r.sweep_duration = e.sweep_case.run.duration;
  r.spread = e.sweep.spread;
  const auto controllers = sweep::sweptControllers(e.sweep_case);
  // The sweep's rows name their controller as its file does.
  const std::string fsmpid = control::nameOf(control::ControllerKind::Fsmpid);
  if (std::find(controllers.begin(), controllers.end(), fsmpid) != controllers.end()) {
    r.runs = e.sweep.runs;
    for (const auto& row : e.data.rows) r.fsmpid_ok += row.controller == fsmpid && row.ok;
    r.fsmpid_worst_sse = worstSteadyStateError(e.data, fsmpid);
    // Settled: every joint with an overshoot (a reference edge) has a settling time.
    for (const auto& row : e.data.rows) {
      if (row.controller != fsmpid || !row.ok) continue;
      bool settled = true;
      for (std::size_t i = 0; i < e.data.columns.metrics.size(); ++i) {
        const std::string& c = e.data.columns.metrics[i];
        if (c.rfind("overshoot_pct_", 0) != 0 || !row.metrics[i]) continue;
        const std::string joint = c.substr(std::string("overshoot_pct_").size());
        for (std::size_t k = 0; k < e.data.columns.metrics.size(); ++k)
          if (e.data.columns.metrics[k] == "settling_time_s_" + joint)
            settled = settled && row.metrics[k].has_value();
      }
      r.fsmpid_settled += settled;
    }
    const std::vector<double> v = sweptValues(e.data, fsmpid, *pageMetric("iae"));
    if (!v.empty()) {
      r.fsmpid_iae_median = study::quantile(v, 0.5);
      r.fsmpid_iae_max = v.back();
    }
    const std::vector<double> s =
        sweptValues(e.data, control::nameOf(control::ControllerKind::Smpid), *pageMetric("iae"));
    if (!s.empty()) r.smpid_iae_median = study::quantile(s, 0.5);
  }
  r.tune_evaluations = e.tunings.empty() ? 0 : e.tunings.front().tuning.evaluations;
  r.comparisons = gainComparisons(e, cases);
  return r;
}

RobustnessSectionView robustnessSection(const study::RobustnessEvidence& e,
                                        const std::vector<ReportCase>& cases,
                                        const graphics::plot::Fonts& fonts, const fs::path& dir,
                                        bool figures, json& summary) {
  writeRobustnessFiles(e, fonts, dir / "robustness", figures);
  const std::vector<study::MetricComparison> comparisons = gainComparisons(e, cases);
  RobustnessSectionView v;
  v.sweep_summary = sweepSummary(e);
  v.sweep_command = "spacearm sweep " + base::shellQuoted(caseWord(e.sweep_case));
  v.sweep_table = sweepTable(e);
  if (figures) {
    v.sweep_page = "robustness/sweep/index.html";
    v.figures = sweepFigures(dir);
  } else {
    v.figures_note = kNoFiguresHere;
  }
  v.runs_csv = "robustness/runs.csv";
  v.tuning_table = tuningTable(e, cases);
  v.tunings = tuningFiles(e, cases);
  v.comparison_table = comparisonTable(comparisons);
  v.comparison_summary = comparisonSummary(comparisons, e);
  if (e.tunings.empty()) v.tuning_note = kNoTunedCase;
  summary = robustnessSummary(e, comparisons);
  return v;
}

}  // namespace spacearm::report
