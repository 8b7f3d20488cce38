// Lookup of the embedded scenario files (their text is generated from assets/scenarios/).
#include "scenario/EmbeddedScenarios.h"

#include <stdexcept>

#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {

extern const std::vector<EmbeddedScenario> kEmbeddedScenarios;  // EmbeddedScenarioText.cpp

const std::vector<EmbeddedScenario>& embeddedScenarios() {
  return kEmbeddedScenarios;
}

Scenario embeddedScenario(const std::string& name) {
  std::string names;
  for (const auto& e : kEmbeddedScenarios) {
    if (e.name == name) return parseScenario(e.text, "embedded:" + e.name);
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw std::out_of_range("no embedded case '" + name + "' (there are: " + names + ")");
}

}  // namespace spacearm::scenario
