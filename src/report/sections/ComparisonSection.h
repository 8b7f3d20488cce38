// The index's comparison over every case and controller: the main metrics' table and bars.
#pragma once

#include <filesystem>
#include <vector>

#include "graphics/plot/Fonts.h"
#include "report/ReportInput.h"
#include "report/pages/PageViews.h"

namespace spacearm::report {

// The comparison of every closed-loop run of `cases` (open-loop runs have no tracking metrics),
// per joint for every joint of any case (a case with fewer joints has no value there); the bars
// saved under dir/comparison/ when with_figures.
ComparisonView comparisonSection(const std::vector<ReportCase>& cases,
                                 const graphics::plot::Fonts& fonts,
                                 const std::filesystem::path& dir, bool with_figures);

}  // namespace spacearm::report
