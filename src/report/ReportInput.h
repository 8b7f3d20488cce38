// What a report is written from: its finished cases, the model evidence, the other systems, the
// robustness study's runs and the parts asked for (plain data; ReportWriter writes them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "sim/Trace.h"
#include "study/RobustnessStudy.h"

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
  // The case pages' interactive replay and read-out plots (three.js and the report's scripts in
  // js/, the data in the pages: docs/replay.md). Without: the pages show the frames and figures
  // alone, and js/ is not written.
  bool interactive = true;
  // The model section and the other systems' checks: their open-loop verification runs
  // (ReportRun), model/, systems/, summary.json's "model" and "systems", the "Beyond the paper"
  // section and the Section 2 (DEM equivalence) claim. Without: the model section says so.
  bool model_section = true;
};

// How the index presents the report: the paper's reproduction (the default report), or a study
// of the cases a user gave, opening with their systems.
struct ReportFraming {
  // The paper's title and kicker; false: the title of the cases' [report] title, else their
  // systems' and names, and "Study report".
  bool reproduction = true;
  // The paper's sections: the claims audit, Tables 4 and 5, the fuzzy scheduler, the readings.
  bool paper_sections = true;
};

// A system other than the paper's: the cases that simulate it, and the same evidence measured on
// it (the "Beyond the paper" section).
struct SystemEvidence {
  model::ManipulatorParameters system;
  std::vector<std::string> cases;  // by name, in report order
  ModelEvidence evidence;
};

class RunCache;

struct ReportInput {
  std::vector<ReportCase> cases;
  ModelEvidence model;                  // the paper's system (unused without parts.model_section)
  std::vector<SystemEvidence> systems;  // every other system of the cases (likewise)
  // The robustness and tuning section's runs; none: the report has no such section.
  std::optional<study::RobustnessEvidence> robustness;
  ReportParts parts;
  ReportFraming framing;
  // Where the drawn parts are kept and read back (docs/run-cache.md); none: every part is drawn.
  RunCache* cache = nullptr;
};

}  // namespace spacearm::report
