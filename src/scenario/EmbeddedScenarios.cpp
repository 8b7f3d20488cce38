// Lookup of the embedded scenario files (their text is generated from assets/scenarios/).
#include "scenario/EmbeddedScenarios.h"

#include <stdexcept>

#include "base/JoinedText.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {

extern const std::vector<EmbeddedScenario> kEmbeddedScenarios;  // EmbeddedScenarioText.cpp
extern const std::vector<EmbeddedRobot> kEmbeddedRobots;        // EmbeddedScenarioText.cpp

const std::vector<EmbeddedScenario>& embeddedScenarios() {
  return kEmbeddedScenarios;
}

const std::vector<EmbeddedRobot>& embeddedRobots() {
  return kEmbeddedRobots;
}

const EmbeddedRobot* embeddedRobot(const std::string& name) {
  for (const auto& r : kEmbeddedRobots)
    if (r.name == name) return &r;
  return nullptr;
}

Scenario embeddedScenario(const std::string& name) {
  for (const auto& e : kEmbeddedScenarios)
    if (e.name == name) return parseScenario(e.text, "embedded:" + e.name);
  const std::string names =
      base::joined(kEmbeddedScenarios, ", ", [](const auto& e) { return e.name; });
  throw std::out_of_range("no embedded case '" + name + "' (there are: " + names + ")");
}

}  // namespace spacearm::scenario
