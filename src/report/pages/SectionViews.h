// The index's and the case page's sections as plain structs, filled by sections/; toJson is the
// one step to the templates' context (Pages.h has the contract each view's JSON keeps).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/pages/FigureView.h"

namespace spacearm::report {

// Pages.h's "table": a titled table of text cells; a row may carry a class for the style sheet.
struct TableRowView {
  std::vector<std::string> cells;
  std::optional<std::string> row_class;
};
struct TableView {
  std::string title;
  std::vector<std::string> headers;
  std::vector<TableRowView> rows;
};

// One claim of the paper, its evidence and its verdict (study/Claims.h's).
struct ClaimRowView {
  std::string claim, evidence, verdict, verdict_class;
};

// The paper's system: Table 4, Table 5 computed beside the printed one, the checks' figures.
struct Table4RowView {
  std::string link, L, R, m, I;
};
struct Table5RowView {
  std::string link, W, lc, m, I, W_printed, lc_printed, m_printed, I_printed;
};
struct ModelSectionView {
  std::vector<Table4RowView> table4;
  std::vector<Table5RowView> table5;
  std::vector<FigureView> figures;
  std::vector<std::string> notes;
};

// A system other than the paper's: its tables, its checks' figures and the cases simulating it.
struct SystemCaseView {
  std::string name, page;
  bool last = false;  // no comma after it
};
struct SystemSectionView {
  std::string name;
  std::vector<std::string> sources;  // where it was read from (a study's systems)
  std::vector<TableView> tables;
  std::vector<FigureView> figures;
  std::optional<FigureView> picture;  // a study's system at its initial pose, with its names
  // The picture's interactive 3-D view: its data as scriptText (docs/replay.md); none: no view.
  std::optional<std::string> view;
  std::vector<SystemCaseView> cases;
  std::vector<std::string> notes;  // none: no "notes" key
};

// The fuzzy scheduler's surfaces.
struct FuzzySectionView {
  std::vector<FigureView> figures;
  std::vector<std::string> notes;  // none: no "notes" key
};

// The robustness and tuning section (sections/RobustnessSection.h).
struct TunedFileView {
  std::string case_name, file, command;
};
struct RobustnessSectionView {
  std::string sweep_summary, sweep_command;
  TableView sweep_table;
  std::optional<std::string> sweep_page;           // the sweep's own page, when it was written
  std::optional<std::vector<FigureView>> figures;  // none: written without figures
  std::optional<std::string> figures_note;
  std::string runs_csv;
  TableView tuning_table;
  std::vector<TunedFileView> tunings;
  TableView comparison_table;
  std::string comparison_summary;
  // Given: no case was tuned, and this says why in place of the two tables.
  std::optional<std::string> tuning_note;
};

// A reading of the paper (audit/Readings.h).
struct ReadingView {
  std::string where, reading, reason;
};

// A file the report was made from, with the hash of its text.
struct SourceFileView {
  std::string source, sha256;
};
// A case's scenario as summary.json and the provenance name it (with its arm's files).
struct ScenarioSourceView {
  std::string name, source, sha256;
  std::optional<SourceFileView> urdf, estimate_urdf;
};
struct DependencyView {
  std::string name, version;
  // Given for a library whose code the report holds (three.js): its licence and the file of it.
  std::optional<std::string> licence, licence_file;
};
// The program, its libraries and the scenarios the report was made from.
struct ProvenanceView {
  std::string version, commit, build;
  std::vector<DependencyView> dependencies;
  std::vector<ScenarioSourceView> scenarios;
};
// The program's part of it, from base::provenance().
ProvenanceView provenanceView(const nlohmann::json& program);

// The case page's "Scenario" section: the resolved scenario file and its tables.
struct ScenarioSectionView {
  std::string toml, summary;
  std::vector<TableView> tables;
};

// The case page's frames: the still frame, the filmstrip, the animation (each when drawn).
struct FramesSectionView {
  std::optional<FigureView> frame, filmstrip, animation;
  // The interactive replay's data (ArmFrames::replay) as scriptText; none: no replay.
  std::optional<std::string> replay;
};

nlohmann::json toJson(const TableView& v);
nlohmann::json toJson(const ClaimRowView& v);
nlohmann::json toJson(const std::vector<ClaimRowView>& v);  // summary.json's claims too
nlohmann::json toJson(const ModelSectionView& v);
nlohmann::json toJson(const SystemSectionView& v);
nlohmann::json toJson(const FuzzySectionView& v);
nlohmann::json toJson(const RobustnessSectionView& v);
nlohmann::json toJson(const ReadingView& v);
nlohmann::json toJson(const ScenarioSourceView& v);  // summary.json's scenarios too
nlohmann::json toJson(const ProvenanceView& v);
nlohmann::json toJson(const ScenarioSectionView& v);
nlohmann::json toJson(const FramesSectionView& v);

}  // namespace spacearm::report
