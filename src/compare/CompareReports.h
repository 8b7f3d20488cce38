// `spacearm compare`'s work: two sides read, every run, claim and image compared.
#pragma once

#include <filesystem>

#include "compare/Comparison.h"
#include "compare/Tolerances.h"

namespace spacearm::compare {

// Throws CompareError (naming the path) for a side that is not a report or run output of this
// format version, for a report compared with a run output, and for a file that cannot be read
// or decoded.
Comparison compareReports(const std::filesystem::path& baseline,
                          const std::filesystem::path& changed,
                          const ToleranceSettings& tolerances);

}  // namespace spacearm::compare
