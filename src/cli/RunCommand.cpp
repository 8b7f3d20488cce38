// `spacearm run`: simulate a scenario file, an embedded case, or every embedded case.
#include <iostream>

#include "cli/Commands.h"
#include "cli/OutputStaging.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::cli {

namespace {

struct RunOptions {
  std::string file;
  std::string embedded_case;
  std::string out = "reports";
};

// Loads everything first, so that bad input stops the command before anything is written.
std::vector<scenario::Scenario> scenariosToRun(const RunOptions& o) {
  if (!o.file.empty()) return {scenario::loadScenarioFile(o.file)};
  if (!o.embedded_case.empty()) return {scenario::embeddedScenario(o.embedded_case)};
  std::vector<scenario::Scenario> all;
  for (const auto& e : scenario::embeddedScenarios())
    all.push_back(scenario::embeddedScenario(e.name));
  return all;
}

int run(const RunOptions& o) {
  const std::vector<scenario::Scenario> scenarios = scenariosToRun(o);
  const bool one_file = !o.file.empty() || !o.embedded_case.empty();
  OutputStaging staging(o.out);
  int failed = 0;
  for (const scenario::Scenario& sc : scenarios) {
    const sim::RunResult r = scenario::runScenario(sc);
    const std::string rel = one_file ? "trace.csv" : sc.name + "/trace.csv";
    staging.write(rel, r.trace.toCsv());
    if (r.ok) {
      std::cerr << "spacearm: " << sc.name << ": " << r.trace.rowCount() << " rows, " << r.steps
                << " steps -> " << (std::filesystem::path(o.out) / rel).string() << "\n";
    } else {
      ++failed;
      std::cerr << "spacearm: " << sc.name << ": FAILED: " << r.failure << "\n";
    }
  }
  staging.commit();
  return failed == 0 ? 0 : 1;
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Simulate a scenario and write its trace.csv (default: every embedded case)");
  auto o = std::make_shared<RunOptions>();
  auto* file = cmd->add_option("scenario", o->file, "Scenario file (TOML)");
  std::string names;
  for (const auto& e : scenario::embeddedScenarios()) names += (names.empty() ? "" : ", ") + e.name;
  cmd->add_option("--case", o->embedded_case, "Embedded case: " + names)->excludes(file);
  cmd->add_option("--out", o->out, "Output folder (default: reports)");
  return [o] { return run(*o); };
}

}  // namespace spacearm::cli
