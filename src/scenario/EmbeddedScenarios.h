// The scenario files compiled into the executable: `spacearm run --case NAME` and the defaults.
#pragma once

#include <string>
#include <vector>

#include "scenario/Scenario.h"

namespace spacearm::scenario {

struct EmbeddedScenario {
  std::string name;  // the file's stem under assets/scenarios/
  std::string text;  // its TOML
};

const std::vector<EmbeddedScenario>& embeddedScenarios();

// Parsed, with source "embedded:NAME". Throws std::out_of_range listing the names when unknown.
Scenario embeddedScenario(const std::string& name);

}  // namespace spacearm::scenario
