// `spacearm run`: simulate a scenario file, an embedded case, or every embedded case.
#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/Progress.h"
#include "cli/ScenarioSource.h"
#include "report/MetricsJson.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::cli {

namespace {

// Without --out, each case goes to a folder of its own here: never into the report's folder.
constexpr const char* kDefaultRunRoot = "runs";

struct RunOptions {
  std::string file;
  std::string embedded_case;
  std::string out;  // empty: runs/<case>
  bool force = false;
  double max_wall = kDefaultMaxWall;
};

// Loads everything first, so that bad input stops the command before anything is written.
std::vector<scenario::Scenario> scenariosToRun(const RunOptions& o) {
  if (!o.file.empty()) return loadScenarioFiles({o.file});
  if (!o.embedded_case.empty()) return {embeddedCase(o.embedded_case)};
  std::vector<scenario::Scenario> all;
  for (const auto& e : scenario::embeddedScenarios())
    all.push_back(scenario::embeddedScenario(e.name));
  return all;
}

bool openLoopOnly(const scenario::Scenario& sc) {
  return sc.controllers == std::vector<std::string>{"open-loop"};
}

// The entries a case writes at the top of its folder: trace.csv, or a folder per controller.
std::vector<std::string> caseEntries(const scenario::Scenario& sc) {
  if (openLoopOnly(sc)) return {"trace.csv"};
  return sc.controllers;
}

// Runs one case into `staging` under `base` ("" or the case's name); returns the failures.
int runCase(scenario::Scenario sc, OutputStaging& staging, const std::filesystem::path& base,
            const std::string& shown_root, double max_wall, ProgressLine& progress) {
  int failed = 0;
  sc.run.max_wall_seconds = max_wall;
  for (const std::string& controller : sc.controllers) {
    const std::string label = sc.name + (openLoopOnly(sc) ? "" : " / " + controller);
    sc.run.progress = [&, T = sc.run.duration](double t) {
      progress(label, "t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                          sim::formatNumber(T) + " s");
    };
    const scenario::ControllerRun run = scenario::runController(sc, controller);
    progress.done();
    const sim::RunResult& r = run.result;
    // An open-loop scenario writes its trace.csv; a closed-loop one a folder per controller.
    const std::filesystem::path dir = openLoopOnly(sc) ? base : base / controller;
    staging.write(dir / "trace.csv", r.trace.toCsv());
    if (!openLoopOnly(sc)) {
      const nlohmann::json m =
          report::metricsJson(sc.name, controller, r.ok, r.failure, run.metrics);
      staging.write(dir / "metrics.json", report::metricsFile(m).dump(2) + "\n");
    }
    if (r.ok) {
      std::cerr << "spacearm: " << label << ": " << r.trace.rowCount() << " rows, " << r.steps
                << " steps -> " << (std::filesystem::path(shown_root) / dir).string() << "\n";
    } else {
      ++failed;
      std::cerr << "spacearm: " << label << ": FAILED: " << r.failure << "\n";
    }
  }
  return failed;
}

int run(const RunOptions& o) {
  const std::vector<scenario::Scenario> scenarios = scenariosToRun(o);
  const bool one_case = !o.file.empty() || !o.embedded_case.empty();
  checkDistinctNames(scenarios);
  ProgressLine progress;
  int failed = 0;
  if (!o.out.empty()) {
    // One folder: the case's entries at its top, or (every embedded case) a folder per case.
    std::vector<std::string> entries;
    if (one_case)
      entries = caseEntries(scenarios.front());
    else
      for (const auto& sc : scenarios) entries.push_back(sc.name);
    OutputStaging staging(o.out, entries, o.force);
    for (const auto& sc : scenarios)
      failed += runCase(sc, staging, one_case ? "" : sc.name, o.out, o.max_wall, progress);
    staging.commit();
  } else {
    // runs/<case>, each replaced on its own: every output folder is checked before any runs.
    std::vector<std::unique_ptr<OutputStaging>> stagings;
    for (const auto& sc : scenarios)
      stagings.push_back(std::make_unique<OutputStaging>(
          std::filesystem::path(kDefaultRunRoot) / sc.name, caseEntries(sc), o.force));
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const std::string root =
          (std::filesystem::path(kDefaultRunRoot) / scenarios[i].name).string();
      failed += runCase(scenarios[i], *stagings[i], "", root, o.max_wall, progress);
      stagings[i]->commit();
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Simulate a scenario and write its trace.csv (and metrics.json per controller); default: "
      "every embedded case");
  auto o = std::make_shared<RunOptions>();
  addScenarioOptions(*cmd, o->file, o->embedded_case);
  addOutputOptions(*cmd, o->out, o->force, std::string(kDefaultRunRoot) + "/<case>");
  addMaxWallOption(*cmd, o->max_wall);
  return [o] { return run(*o); };
}

}  // namespace spacearm::cli
