// The pages' content as plain structs, filled from the typed run results; toJson is the one
// step to the templates' context (Pages.h has the contract each view's JSON keeps).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "report/ReportInput.h"
#include "scenario/ScenarioRun.h"
#include "sim/RunMetrics.h"

namespace spacearm::report {

// A metric of a run's table: a value per joint (per-joint metrics) or one for the run.
struct MetricRowView {
  std::string name, definition, unit;
  std::vector<std::string> values;  // per joint
};
struct RunMetricRowView {
  std::string name, definition, unit, value;
};

// A run's metrics as its page shows them (sim/MetricCatalog.h's entries, named, with units).
struct MetricTableView {
  std::vector<std::string> joints;  // "joint 2", "joint 3", ...
  std::vector<MetricRowView> per_joint;
  std::vector<RunMetricRowView> per_run;
};

// One run on its case's page.
struct CaseRunView {
  std::string controller;
  bool ok = true;
  std::optional<std::string> failure;
  std::string trace_csv, metrics_json;  // links from the case page
  std::vector<nlohmann::json> figures;  // pages/FigureContext.h's figure contexts
  std::vector<std::string> figure_notes;
  MetricTableView metrics;
  std::optional<std::string> metrics_note;  // shown instead of the metrics table
  // The verdict (sim/RunVerdict.h): its words with the settling time, its key (the badge's
  // class) and its reasons.
  std::string verdict, verdict_class;
  std::vector<std::string> verdict_reasons;
  // pid whose gains break the stability condition on the arm (tune/PidStability.h).
  std::optional<std::string> gain_note;
};

// A case's page.
struct CasePageView {
  std::string title, index_page;
  std::string case_name, description, source;
  nlohmann::json scenario;  // sections/ScenarioSection.h's
  nlohmann::json frames;    // null: no frames section
  std::vector<nlohmann::json> comparison_figures;
  std::optional<std::string> comparison_note;
  std::vector<CaseRunView> runs;
  std::vector<std::string> page_notes;
};

// One run's row of the index's cases table: the tracking metrics per joint, as text.
struct IndexRunView {
  std::string controller;
  bool ok = true;
  std::vector<std::string> iae, overshoot, sse;  // one per joint of the case
  std::string peak_torque;                       // the worst joint's
  std::string verdict, verdict_class;            // as CaseRunView's
};

// One case of the index.
struct IndexCaseView {
  std::string name, description, page;
  bool ok = true;
  std::vector<std::string> joints;  // "2", "3", ...
  std::vector<IndexRunView> runs;
  // The worst of its runs' verdicts (caseVerdict), as the runs' badges show theirs.
  std::string verdict, verdict_class;
};

// The worst of the runs' verdicts, failed first, then diverging, not settled, bounded, settled,
// open loop: what a case's badge says.
sim::Verdict caseVerdict(const std::vector<scenario::ControllerRun>& runs);

// The comparison over every case and controller: the main metrics' table and their bars.
struct ComparisonView {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
  std::vector<nlohmann::json> figures;
  std::optional<std::string> note;
};

// The report's index. The sections the other parts write (claims, model, fuzzy, the systems
// beyond the paper's, robustness, readings, provenance) are their JSON as those parts make it.
struct IndexView {
  std::string title, subtitle;
  std::vector<std::string> page_notes;
  nlohmann::json claims, fuzzy, readings, provenance;
  std::optional<nlohmann::json> model;
  std::optional<std::string> model_note;  // in the model section's place
  std::vector<nlohmann::json> beyond;     // the other systems; none: no such section
  std::optional<nlohmann::json> robustness;
  std::vector<IndexCaseView> cases;
  ComparisonView comparison;
};

// The metrics' keys of the active joints, joint 2 first ("2", "3", ..., numbered as the paper).
std::vector<std::string> jointKeys(std::size_t joints);

// A joint metric of a run by its catalogue key; NaN when the run has no such joint or value.
double jointValue(const std::optional<sim::RunMetrics>& m, std::size_t joint, const char* key);
// The largest value of a joint metric over the run's joints (NaN when none has it).
double worstJoint(const std::optional<sim::RunMetrics>& m, const char* key);

// The run's metrics table; a failed run's failure is a row of its own.
MetricTableView metricTableView(const scenario::ControllerRun& run);
// The run's row of the index, over the case's `joints` joints.
IndexRunView indexRunView(const scenario::ControllerRun& run, std::size_t joints);

// One sentence for each part the report was written without (the model section's is the
// index's own).
std::vector<std::string> pageNotes(const ReportParts& parts);

nlohmann::json toJson(const MetricTableView& v);
nlohmann::json toJson(const CaseRunView& v);
nlohmann::json toJson(const CasePageView& v);
nlohmann::json toJson(const IndexRunView& v);
nlohmann::json toJson(const IndexCaseView& v);
nlohmann::json toJson(const ComparisonView& v);
nlohmann::json toJson(const IndexView& v);

}  // namespace spacearm::report
