// `spacearm run`: simulate a scenario file, an embedded case, or every embedded case.
#include <iostream>

#include "cli/Commands.h"
#include "cli/OutputStaging.h"
#include "report/MetricsJson.h"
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
  if (!o.embedded_case.empty()) {
    // The paper's cases answer to their short names too: --case step is paper-step.
    for (const auto& e : scenario::embeddedScenarios())
      if (e.name == "paper-" + o.embedded_case) return {scenario::embeddedScenario(e.name)};
    return {scenario::embeddedScenario(o.embedded_case)};
  }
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
    // An open-loop scenario writes its trace.csv; a closed-loop one a folder per controller.
    const bool open_loop_only = sc.controllers == std::vector<std::string>{"open-loop"};
    const std::filesystem::path base = one_file ? "" : sc.name;
    for (const std::string& controller : sc.controllers) {
      const scenario::ControllerRun run = scenario::runController(sc, controller);
      const sim::RunResult& r = run.result;
      const std::filesystem::path dir = open_loop_only ? base : base / controller;
      staging.write(dir / "trace.csv", r.trace.toCsv());
      if (!open_loop_only)
        staging.write(
            dir / "metrics.json",
            report::metricsJson(sc.name, controller, r.ok, r.failure, run.metrics).dump(2) + "\n");
      const std::string label = sc.name + (open_loop_only ? "" : " / " + controller);
      if (r.ok) {
        std::cerr << "spacearm: " << label << ": " << r.trace.rowCount() << " rows, " << r.steps
                  << " steps -> " << (std::filesystem::path(o.out) / dir).string() << "\n";
      } else {
        ++failed;
        std::cerr << "spacearm: " << label << ": FAILED: " << r.failure << "\n";
      }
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
