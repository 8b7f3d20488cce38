// The report's "Robustness and tuning" section: the sweep's distributions (its own page under
// robustness/sweep/), the tuned fixed gains per case, and fsmpid against the centre and the
// tuned gains per metric and case.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/ReportBuilder.h"
#include "report/audit/Claims.h"
#include "report/plot/Fonts.h"
#include "report/robustness/GainComparison.h"
#include "report/robustness/RobustnessStudy.h"

namespace spacearm::report {

// fsmpid against the centre and the tuned gains in every tuned case: the case's own fsmpid and
// smpid runs (the centre gains) and the tuned gains' run. Cases whose runs are missing or
// failed are left out.
std::vector<MetricComparison> gainComparisons(const RobustnessEvidence& e,
                                              const std::vector<ReportCase>& cases);

// What the claims audit takes from the study.
RobustnessClaimsEvidence robustnessClaimsEvidence(const RobustnessEvidence& e,
                                                  const std::vector<ReportCase>& cases);

// Writes robustness/ under dir (the sweep's page and figures when `figures`, runs.csv, a tuned
// scenario per case) and returns the index page's context; `summary` receives summary.json's
// "robustness".
nlohmann::json robustnessSection(const RobustnessEvidence& e, const std::vector<ReportCase>& cases,
                                 const plot::Fonts& fonts, const std::filesystem::path& dir,
                                 bool figures, nlohmann::json& summary);

}  // namespace spacearm::report
