// Finds and loads (or runs) the run a drawing command was pointed at.
#include "cli/RunSource.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "base/InputFile.h"
#include "base/JoinedText.h"
#include "cli/ScenarioSource.h"
#include "compare/TraceDifference.h"
#include "control/ControllerFactory.h"
#include "report/frames/CaseFrames.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::cli {

namespace fs = std::filesystem;

namespace {

// A run's trace.csv or metrics.json: a regular file of bounded size (never a pipe or a device).
std::string readText(const fs::path& path) {
  return base::readInputFile(path, std::size_t{1} << 30);
}

sim::Trace readTrace(const fs::path& path) {
  const compare::TraceTable table = compare::parseTrace(readText(path), path.string());
  sim::Trace trace(table.names);
  std::vector<double> row(table.names.size());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = table.columns[c][r];
    trace.appendRow(row);
  }
  return trace;
}

// A run folder (trace.csv in it): its metrics.json names the controller and says whether it
// finished; `run` writes none for an open-loop case.
SourcedRun readRunFolder(const fs::path& dir, const std::string& wanted) {
  SourcedRun out;
  out.where = dir.string();
  out.controller = control::nameOf(control::ControllerKind::OpenLoop);
  if (fs::exists(dir / "metrics.json")) {
    nlohmann::json m;
    try {
      m = nlohmann::json::parse(readText(dir / "metrics.json"));
      out.controller = m.at("controller").get<std::string>();
      out.ok = m.at("ok").get<bool>();
      if (!out.ok && m.contains("failure")) out.failure = m["failure"].get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error((dir / "metrics.json").string() + ": not a metrics file (" +
                               e.what() + ")");
    }
  }
  if (!wanted.empty() && wanted != out.controller)
    throw std::runtime_error(dir.string() + ": this run is " + out.controller +
                             "'s, not --controller " + wanted + "'s");
  const fs::path toml = fs::exists(dir / "scenario.toml") ? dir / "scenario.toml"
                                                          : dir.parent_path() / "scenario.toml";
  if (!fs::exists(toml))
    throw std::runtime_error(dir.string() +
                             ": no scenario.toml in the folder or its parent (the case folders "
                             "of `spacearm run` and `spacearm report` hold one)");
  out.scenario = loadScenarioFiles({toml.string()}).front();
  out.trace = readTrace(dir / "trace.csv");
  return out;
}

// A case folder: one of its <controller>/trace.csv.
SourcedRun readCaseFolder(const fs::path& dir, const std::string& wanted) {
  if (!fs::exists(dir / "scenario.toml"))
    throw std::runtime_error(dir.string() +
                             ": neither a run folder (trace.csv) nor a case folder "
                             "(scenario.toml and a folder per controller)");
  const scenario::Scenario sc = loadScenarioFiles({(dir / "scenario.toml").string()}).front();
  std::vector<std::string> present;
  for (const control::ControllerKind c : sc.controllers)
    if (fs::exists(dir / control::nameOf(c) / "trace.csv")) present.push_back(control::nameOf(c));
  std::string chosen = wanted;
  if (chosen.empty()) {
    if (present.empty())
      throw std::runtime_error(dir.string() + ": no <controller>/trace.csv in the case folder");
    const std::string paper = control::nameOf(report::kFramedController);
    chosen =
        std::find(present.begin(), present.end(), paper) != present.end() ? paper : present.front();
  } else if (std::find(present.begin(), present.end(), chosen) == present.end()) {
    const std::string names = base::joined(present, ", ");
    throw std::runtime_error(dir.string() + ": no run of --controller " + chosen +
                             " (the folder has: " + (names.empty() ? "none" : names) + ")");
  }
  return readRunFolder(dir / chosen, chosen);
}

}  // namespace

scenario::Scenario sourceScenario(const std::string& source) {
  if (fs::exists(source) || source.find('/') != std::string::npos ||
      fs::path(source).extension() == ".toml")
    return loadScenarioFiles({source}).front();
  for (const auto& e : scenario::embeddedScenarios())
    if (e.name == source || e.name == "paper-" + source) return embeddedCase(source);
  const std::string names =
      base::joined(scenario::embeddedScenarios(), ", ", [](const auto& e) { return e.name; });
  throw std::runtime_error("'" + source +
                           "' is no file, run folder or embedded case (the cases: " + names + ")");
}

namespace {

std::optional<control::ControllerKind> wantedLaw(const std::string& controller) {
  const std::optional<control::ControllerKind> wanted = control::controllerKindNamed(controller);
  if (!controller.empty() && !wanted)
    throw std::runtime_error("--controller: no law '" + controller + "' (the laws: " +
                             control::joinedNames(control::allControllerKinds()) + ")");
  return wanted;
}

}  // namespace

SourcedRun sourceRun(const std::string& source, const std::string& controller, double max_wall) {
  wantedLaw(controller);
  const fs::path path(source);
  if (fs::is_directory(path))
    return fs::exists(path / "trace.csv") ? readRunFolder(path, controller)
                                          : readCaseFolder(path, controller);
  return runScenario(sourceScenario(source), controller, max_wall);
}

SourcedRun runScenario(scenario::Scenario scenario, const std::string& controller,
                       double max_wall) {
  const std::optional<control::ControllerKind> wanted = wantedLaw(controller);
  SourcedRun out;
  out.scenario = std::move(scenario);
  scenario::Scenario& sc = out.scenario;
  const auto& listed = sc.controllers;
  control::ControllerKind kind = listed.front();
  if (wanted)
    kind = *wanted;
  else if (std::find(listed.begin(), listed.end(), report::kFramedController) != listed.end())
    kind = report::kFramedController;
  out.controller = control::nameOf(kind);
  if (std::find(listed.begin(), listed.end(), kind) == listed.end()) sc.controllers.push_back(kind);
  sc.run.max_wall_seconds = max_wall;
  scenario::ControllerRun run = scenario::runController(sc, kind);
  out.ok = run.result.ok;
  out.failure = run.result.failure;
  out.trace = std::move(run.result.trace);
  return out;
}

}  // namespace spacearm::cli
