// Reads scenario files (TOML); every mistake is a ScenarioError naming file, line, column, key.
#pragma once

#include <string>
#include <string_view>

#include "scenario/Scenario.h"
#include "scenario/ScenarioError.h"

namespace spacearm::scenario {

// `source_name` is used in messages (a path, or "embedded:NAME").
Scenario parseScenario(std::string_view toml_text, const std::string& source_name);

// Throws ScenarioError (also when the file cannot be read).
Scenario loadScenarioFile(const std::string& path);

}  // namespace spacearm::scenario
