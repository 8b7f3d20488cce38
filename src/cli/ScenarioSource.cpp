// Picks and loads the scenarios a command works on.
#include "cli/ScenarioSource.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "base/InputFile.h"
#include "base/JoinedText.h"
#include "cli/CommonOptions.h"
#include "scenario/CaseName.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "sim/ControlledDrive.h"

namespace spacearm::cli {

scenario::Scenario resolveScenario(const std::string& file, const std::string& embedded_case) {
  if (!file.empty()) return loadScenarioFiles({file}).front();
  if (!embedded_case.empty()) return embeddedCase(embedded_case);
  scenario::Scenario sc;
  sc.name = "table4";
  sc.source = "built-in Table 4";
  return sc;
}

scenario::Scenario embeddedCase(const std::string& name) {
  for (const auto& e : scenario::embeddedScenarios())
    if (e.name == name || e.name == "paper-" + name) return scenario::embeddedScenario(e.name);
  const std::string names =
      base::joined(scenario::embeddedScenarios(), ", ", [](const auto& e) { return e.name; });
  throw scenario::ScenarioError("--case", 0, 0, "",
                                "no embedded case '" + name + "' (there are: " + names + ")");
}

std::vector<scenario::Scenario> loadScenarioFiles(const std::vector<std::string>& files) {
  std::vector<scenario::Scenario> out;
  for (const auto& f : files) {
    out.push_back(scenario::loadScenarioFile(f));
    for (const auto& w : out.back().warnings) info() << "spacearm: warning: " << w << "\n";
    const scenario::Scenario& sc = out.back();
    if (sc.sample_rate)
      if (const auto w = sim::sampledOutputWarning(sc.run.output_interval, *sc.sample_rate))
        info() << "spacearm: warning: " << f << ": " << *w << "\n";
  }
  return out;
}

std::string scenarioText(const scenario::Scenario& sc) {
  const std::string embedded = "embedded:";
  if (sc.source.rfind(embedded, 0) == 0) {
    for (const auto& e : scenario::embeddedScenarios())
      if (e.name == sc.source.substr(embedded.size())) return e.text;
  }
  return base::readInputFile(sc.source, std::size_t{1} << 20);
}

scenario::Scenario scenarioByWord(const std::string& word) {
  std::error_code ec;
  if (std::filesystem::exists(word, ec) || word.find('/') != std::string::npos ||
      word.find(".toml") != std::string::npos)
    return loadScenarioFiles({word}).front();
  return embeddedCase(word);
}

void checkDistinctNames(const std::vector<scenario::Scenario>& cases) {
  std::map<std::string, const scenario::Scenario*> seen;
  for (const auto& sc : cases) {
    const auto [it, fresh] = seen.emplace(scenario::caseNameKey(sc.name), &sc);
    if (fresh) continue;
    const std::string what = "case name \"" + sc.name + "\"" +
                             (sc.name_line ? "" : " (from the file name)") +
                             " is already the name of " + it->second->source +
                             "; each case needs a name of its own (set `name`)";
    throw scenario::ScenarioError(sc.source, sc.name_line ? sc.name_line : 1,
                                  sc.name_line ? sc.name_column : 1, "name", what);
  }
}

}  // namespace spacearm::cli
