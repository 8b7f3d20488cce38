// The report's "Robustness and tuning" section: the sweep's distributions (its own page under
// robustness/sweep/), the tuned fixed gains per case, and fsmpid against the centre and the
// tuned gains per metric and case.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "graphics/plot/Fonts.h"
#include "report/ReportInput.h"
#include "report/pages/SectionViews.h"
#include "study/Claims.h"
#include "study/GainComparison.h"
#include "study/RobustnessStudy.h"

namespace spacearm::report {

// fsmpid against the centre and the tuned gains in every tuned case: the case's own fsmpid and
// smpid runs (the centre gains) and the tuned gains' run. Cases whose runs are missing or
// failed are left out.
std::vector<study::MetricComparison> gainComparisons(const study::RobustnessEvidence& e,
                                                     const std::vector<ReportCase>& cases);

// What the claims audit takes from the study.
study::RobustnessClaimsEvidence robustnessClaimsEvidence(const study::RobustnessEvidence& e,
                                                         const std::vector<ReportCase>& cases);

// Writes robustness/ under dir (the sweep's page and figures when `figures`, runs.csv, a tuned
// scenario per case) and returns the index page's section; `summary` receives summary.json's
// "robustness".
RobustnessSectionView robustnessSection(const study::RobustnessEvidence& e,
                                        const std::vector<ReportCase>& cases,
                                        const graphics::plot::Fonts& fonts,
                                        const std::filesystem::path& dir, bool figures,
                                        nlohmann::json& summary);

}  // namespace spacearm::report
