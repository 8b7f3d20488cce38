// The pages' content as plain structs, filled from the typed run results; toJson is the one
// step to the templates' context (Pages.h has the contract each view's JSON keeps).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "report/ReportInput.h"
#include "report/pages/FigureView.h"
#include "report/pages/SectionViews.h"
#include "scenario/ScenarioRun.h"
#include "sim/RunMetrics.h"

namespace spacearm::report {

// Tables give a column per joint while a case has at most this many joints (the paper's arm
// has 2: its tables fit the page at 800 px); beyond it the index and the comparison give each
// run's worst joint, and a run's metrics table has a row per joint.
inline constexpr std::size_t kJointColumnsUpTo = 3;

// A metric of a run's table: a value per joint (per-joint metrics) or one for the run.
struct MetricRowView {
  std::string name, definition, unit;
  std::string abbreviation;         // a column header when the joints are rows ("IAE", "SSE", ...)
  std::vector<std::string> values;  // per joint
};
struct RunMetricRowView {
  std::string name, definition, unit, value;
};

// A joint's row of the per-joint metrics when the joints are rows.
struct JointMetricRowView {
  std::string joint;
  std::vector<std::string> values;  // per metric, as MetricTableView::per_joint
};

// A run's metrics as its page shows them (sim/MetricCatalog.h's entries, named, with units).
// Up to kJointColumnsUpTo joints the per-joint metrics are rows and the joints columns; beyond
// it `by_joint` holds the same values with a row per joint (`per_joint` still names the
// metrics, their definitions and units, the columns' order).
struct MetricTableView {
  std::vector<std::string> joints;  // "joint 2", "joint 3", ...
  std::vector<MetricRowView> per_joint;
  std::vector<RunMetricRowView> per_run;
  std::vector<JointMetricRowView> by_joint;
  // With joints as rows and joint limits: the limit metrics in a table of their own beside it
  // (one more table keeps each within the page), `limits` naming them as `per_joint` does.
  std::vector<MetricRowView> limits;
  std::vector<JointMetricRowView> limits_by_joint;
};

// One run on its case's page.
struct CaseRunView {
  std::string controller;
  bool ok = true;
  std::optional<std::string> failure;
  std::string trace_csv, metrics_json;  // links from the case page
  std::vector<FigureView> figures;
  std::vector<std::string> figure_notes;
  MetricTableView metrics;
  std::optional<std::string> metrics_note;  // shown instead of the metrics table
  // The verdict (sim/RunVerdict.h): its words with the settling time, its key (the badge's
  // class) and its reasons.
  std::string verdict, verdict_class;
  std::vector<std::string> verdict_reasons;
  // pid whose gains break the stability condition on the arm (tune/PidStability.h).
  std::optional<std::string> gain_note;
  // The interactive plots' data (RunPlotData) as scriptText; none: no interactive plots.
  std::optional<std::string> plot_data;
};

// A case's page.
struct CasePageView {
  std::string title, index_page;
  // How the page names the index: "Reproduction report" / "reproduction report", or a study's.
  std::string index_kicker = "Reproduction report", index_label = "reproduction report";
  std::string case_name, description, source;
  std::optional<ScenarioSectionView> scenario;  // sections/ScenarioSection.h's
  std::optional<FramesSectionView> frames;      // none: no frames section
  std::vector<FigureView> comparison_figures;
  std::optional<std::string> comparison_note;
  std::vector<CaseRunView> runs;
  std::vector<std::string> page_notes;
  // The folder of the report's scripts (three.js, the replay's and the plots'), relative to the
  // page, when it has a replay or plots: "../js/".
  std::optional<std::string> script_dir;
};

// One run's row of the index's cases table: the tracking metrics per joint, as text (beyond
// kJointColumnsUpTo joints one cell each: the worst joint's value and its name).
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
  std::vector<std::string> joints;  // "2", "3", ...; none when worst_joint
  bool worst_joint = false;         // the runs' cells are their worst joints'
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
  std::vector<FigureView> figures;
  std::optional<std::string> note;
};

// The report's index, its sections as the sections/ make them.
struct IndexView {
  std::string kicker = "Reproduction report";
  std::string title, subtitle;  // an empty subtitle: none
  std::vector<std::string> page_notes;
  // A study's systems, atop the page (ReportFraming); none: no such section.
  std::vector<SystemSectionView> study_systems;
  // The paper's sections: the claims audit, the model (or model_note) and the readings.
  bool paper_sections = true;
  std::vector<ClaimRowView> claims;
  std::optional<FuzzySectionView> fuzzy;
  std::vector<ReadingView> readings;
  ProvenanceView provenance;
  std::optional<ModelSectionView> model;
  std::optional<std::string> model_note;  // in the model section's place
  std::vector<SystemSectionView> beyond;  // the other systems; none: no such section
  std::optional<RobustnessSectionView> robustness;
  std::vector<IndexCaseView> cases;
  ComparisonView comparison;
  // The folder of the report's scripts (three.js and the replay's), relative to the page, when a
  // system's picture has its 3-D view: "js/".
  std::optional<std::string> script_dir;
};

// The metrics' keys of the active joints, joint 2 first ("2", "3", ..., numbered as the paper).
std::vector<std::string> jointKeys(std::size_t joints);

// How a worst-joint cell, a joint's row and a bar's category name active joint `joint` (from
// 0): its name ("shoulder_lift_joint") when the system gives one, else "joint 3".
std::string jointDisplayName(const model::ManipulatorParameters& system, std::size_t joint);

// A joint metric of a run by its catalogue key; NaN when the run has no such joint or value.
double jointValue(const std::optional<sim::RunMetrics>& m, std::size_t joint, const char* key);
// The largest value of a joint metric over the run's joints, formatted, with the joint's name
// ("0.0530, joint 4"); the format of NaN alone when no joint has one.
std::string worstJointCell(const std::optional<sim::RunMetrics>& m, const char* key,
                           const std::function<std::string(double)>& format,
                           const model::ManipulatorParameters& system);
// The largest value of a joint metric over the run's joints (NaN when none has it).
double worstJoint(const std::optional<sim::RunMetrics>& m, const char* key);

// The run's metrics table; a failed run's failure is a row of its own.
// Its joint columns are headed "joint 3", or "joint 3 (shoulder_lift_joint)" when `system` names
// it.
MetricTableView metricTableView(const scenario::ControllerRun& run,
                                const model::ManipulatorParameters& system);
// The run's row of the index, over the case's `joints` joints.
IndexRunView indexRunView(const scenario::ControllerRun& run, std::size_t joints,
                          const model::ManipulatorParameters& system = {});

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
