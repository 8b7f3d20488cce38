// A whole report from its cases: every simulation and every part of the report in one pool, each
// part written as soon as its runs are done. The order of the work lives here; the command line
// only loads and stages.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/ReportWriter.h"
#include "report/StageClock.h"
#include "report/cache/RunCache.h"
#include "sim/RunVerdict.h"
#include "study/RobustnessStudy.h"

namespace spacearm::report {

struct ReportRunSettings {
  int jobs = 1;                 // threads: simulations and parts at once
  Progress progress;            // (what, stage), e.g. ("simulate 3/33", "paper-step / fsmpid ...")
  StageClock* clock = nullptr;  // when given: the time of each stage
  ReportParts parts;            // what is written (the model runs only for its model section)
  ReportFraming framing;        // the paper's reproduction, or a study of the cases given
  // The robustness and tuning study (its runs are jobs of the same pool); none: no such section.
  std::optional<study::RobustnessSettings> robustness;
  // When given: the cases' and the verification runs read from it when kept there, else run and
  // kept (docs/run-cache.md); the study's runs are always run.
  RunCache* cache = nullptr;
};

struct ReportRunOutcome {
  int runs = 0;                       // the cases' runs (the model section's not counted)
  std::vector<std::string> failures;  // "case / controller: why", in case order
  // Each run's label ("case / controller") and verdict, in case order.
  std::vector<std::pair<std::string, sim::RunVerdict>> verdicts;
};

// `cases` hold their scenarios (runs empty: they are made here). Writes into dir.
ReportRunOutcome runReport(std::vector<ReportCase> cases, const std::filesystem::path& dir,
                           const ReportRunSettings& settings);

}  // namespace spacearm::report
