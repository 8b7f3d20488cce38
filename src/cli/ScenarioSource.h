// Where a command's scenario comes from: a file, an embedded case, or the built-in default.
#pragma once

#include <string>

#include "scenario/Scenario.h"

namespace spacearm::cli {

// A file path wins; else the embedded case; else nullopt-like empty name means Table 4 defaults.
scenario::Scenario resolveScenario(const std::string& file, const std::string& embedded_case);

}  // namespace spacearm::cli
