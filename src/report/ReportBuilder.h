// The whole reproduction report from finished runs: data, figures, frames, pages, summary.json.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "report/StageClock.h"
#include "report/plot/Fonts.h"
#include "report/render/RendererCache.h"
#include "report/robustness/RobustnessStudy.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "sim/Trace.h"

namespace spacearm::report {

// One case: its scenario (and TOML text, for the hash) and a run per controller, in its order.
struct ReportCase {
  scenario::Scenario scenario;
  std::string toml;
  std::vector<scenario::ControllerRun> runs;
};

// The model section's evidence, measured by the caller with the same program: an open-loop case
// on both plants (equivalence) and a torque-free case on the free-floating plant (conservation).
struct ModelEvidence {
  std::string equivalence_case;
  sim::Trace free_floating, dem;
  std::string conservation_case;
  sim::Trace coast;
};

// The parts a report can be written without. The data are always written: every run's
// trace.csv and metrics.json, each case's scenario.toml, and summary.json. The pages say what is
// missing (page_notes) and link and show only the files that are there.
struct ReportParts {
  // Every figure file (.png, .svg, .pdf): the per-run figures, each case's comparison figures,
  // the comparison bars, the model and fuzzy figures. Without: the pages show the tables alone.
  bool figures = true;
  // <case>/frames/: the still frame, the filmstrip and the animation. Without: no frames section.
  bool frames = true;
  // index.html and <case>/index.html. Without: the data (and figures, frames) only.
  bool pages = true;
  // <case>/frames/<controller>-animation.webp (the longest part of the frames). Without: the
  // frames section shows the still frame and the filmstrip.
  bool animation = true;
  // The model section and the other systems' checks: their open-loop verification runs
  // (ReportRun), model/, systems/, summary.json's "model" and "systems", the "Beyond the paper"
  // section and the Section 2 (DEM equivalence) claim. Without: the model section says so.
  bool model_section = true;
};

// A system other than the paper's: the cases that simulate it, and the same evidence measured on
// it (the "Beyond the paper" section).
struct SystemEvidence {
  model::ManipulatorParameters system;
  std::vector<std::string> cases;  // by name, in report order
  ModelEvidence evidence;
};

struct ReportInput {
  std::vector<ReportCase> cases;
  ModelEvidence model;                  // the paper's system (unused without parts.model_section)
  std::vector<SystemEvidence> systems;  // every other system of the cases (likewise)
  // The robustness and tuning section's runs; none: the report has no such section.
  std::optional<RobustnessEvidence> robustness;
  ReportParts parts;
};

// Why the case's figures are drawn from its runs' full-rate records (which hold both sides of
// every zero-order-hold step), not their traces: a sampled law whose trace rows are further apart
// than its control period. Nullopt: they are drawn from the traces, and the records are not read.
std::optional<std::string> fullRateDrawingReason(const scenario::Scenario& sc);

// Called as each part is written: (what, stage), e.g. ("paper-step", "plot"); from several
// threads at once when jobs > 1; ("", "idle") when a thread has no more work.
using Progress = std::function<void(const std::string&, const std::string&)>;
// The writer's own: (what, stage) as it starts each part, e.g. ("paper-step", Plot).
using PartProgress = std::function<void(const std::string&, ReportStage)>;

// Writes a report under dir (the caller stages it, so a failure leaves the old report) from
// finished runs: it simulates nothing. Each part is written as soon as its runs are done, from
// any thread, each into its own files and its own slot of what the index needs, so the order in
// which the parts come changes no byte; finish() then writes the index and summary.json.
class ReportWriter {
 public:
  // What a thread draws with: FreeType faces and OSMesa contexts are not shared between threads;
  // the contexts are reused from case to case.
  struct ThreadResources {
    const plot::Fonts fonts;
    render::RendererCache renderers;
  };

  // Checks the case names (throws std::invalid_argument before anything is written). `input`
  // outlives the writer; the parts let go of the traces they no longer need.
  ReportWriter(ReportInput& input, std::filesystem::path dir, PartProgress progress);
  ~ReportWriter();
  ReportWriter(const ReportWriter&) = delete;
  ReportWriter& operator=(const ReportWriter&) = delete;

  // The parts, each once, after the runs it reads are done.
  void writeModelSection(ThreadResources& thread);  // input.model's runs (then let go)
  void writeFuzzySection(ThreadResources& thread);  // no run
  void writeSystemSection(std::size_t system, ThreadResources& thread);  // its runs (let go)
  // The study's runs and the cases' (their metrics).
  void writeRobustnessSection(ThreadResources& thread);
  // The comparison over every case and controller: every case's runs (their metrics).
  void writeComparison(ThreadResources& thread);
  // A case in three parts: its data, per-run figures, comparisons and resolved scenario; its
  // frames (its framed run: the paper's controller's, or the first that finished); then, after
  // both, its page. Each part reads the case's runs. After the page each run keeps only its
  // trace's last row (the claims audit reads the final S) and its metrics.
  void writeCaseData(std::size_t c, ThreadResources& thread);
  void writeCaseFrames(std::size_t c, ThreadResources& thread);
  void writeCasePage(std::size_t c);

  // After every part: the claims audit, index.html and summary.json. Returns
  // summary.json's content.
  nlohmann::json finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacearm::report
