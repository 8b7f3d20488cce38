// The scenario and robot files compiled into the executable: `spacearm run --case NAME`, the
// defaults, and the arms the embedded scenarios name.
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

struct EmbeddedRobot {
  std::string name;  // the file's stem under assets/robots/
  std::string text;  // its URDF
};

const std::vector<EmbeddedRobot>& embeddedRobots();

// The robot of that stem, or nullptr.
const EmbeddedRobot* embeddedRobot(const std::string& name);

// Parsed, with source "embedded:NAME". Throws std::out_of_range listing the names when unknown.
Scenario embeddedScenario(const std::string& name);

}  // namespace spacearm::scenario
