// Picks the scenario a command works on.
#include "cli/ScenarioSource.h"

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::cli {

scenario::Scenario resolveScenario(const std::string& file, const std::string& embedded_case) {
  if (!file.empty()) return scenario::loadScenarioFile(file);
  if (!embedded_case.empty()) return scenario::embeddedScenario(embedded_case);
  scenario::Scenario sc;
  sc.name = "table4";
  sc.source = "built-in Table 4";
  return sc;
}

}  // namespace spacearm::cli
