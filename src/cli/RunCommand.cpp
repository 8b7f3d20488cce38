// `spacearm run`: simulate a scenario file, an embedded case, or every embedded case.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "base/JoinedText.h"
#include "base/Provenance.h"
#include "base/Sha256.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/Progress.h"
#include "cli/RunVerdicts.h"
#include "cli/ScenarioSource.h"
#include "report/MetricsJson.h"
#include "report/TraceColumns.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/MetricCatalog.h"
#include "tune/PidStability.h"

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
  FailOn fail_on;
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
  return sc.controllers == std::vector<control::ControllerKind>{control::ControllerKind::OpenLoop};
}

// The entries a case writes at the top of its folder: trace.csv, or a folder per controller;
// and the resolved scenario (what `figure` and `frame` read a run folder's case from).
std::vector<std::string> caseEntries(const scenario::Scenario& sc) {
  std::vector<std::string> entries;
  for (const control::ControllerKind c : sc.controllers) entries.push_back(control::nameOf(c));
  if (openLoopOnly(sc)) entries = {"trace.csv"};
  entries.push_back("scenario.toml");
  return entries;
}

std::string shortNumber(double x) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// A metric with its catalogue unit, e.g. "0.0312 rad s".
std::string withUnit(const std::string& key, const std::string& value) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return value + (e && *e->unit ? std::string(" ") + e->unit : "");
}

// The run's line: its verdict (open loop, settled at a time, ...), the key metrics (IAE and
// overshoot per joint, the steady-state error and peak torque of the worst joint, the effort) and
// where it went.
std::string summaryLine(const std::string& label, const scenario::ControllerRun& run,
                        const std::string& where) {
  const sim::RunResult& r = run.result;
  const std::optional<sim::RunMetrics>& m = run.metrics;
  std::string line = label + ": " + sim::verdictSummary(run.verdict);
  if (m && !m->joints.empty()) {
    const std::string iae =
        base::joined(m->joints, " ", [](const auto& j) { return shortNumber(j.iae); });
    const std::string overshoot = base::joined(m->joints, " ", [](const auto& j) {
      return j.overshoot_pct ? shortNumber(*j.overshoot_pct) : std::string("-");
    });
    double sse = NAN, peak = NAN;  // fmax: the largest of the joints that have one
    for (const auto& j : m->joints) {
      sse = std::fmax(sse, j.steady_state_error_tail.value_or(NAN));
      peak = std::fmax(peak, j.peak_torque);
    }
    line += ", iae " + withUnit("iae", iae) + ", overshoot_pct " +
            withUnit("overshoot_pct", overshoot) + ", steady_state_error_tail max " +
            withUnit("steady_state_error_tail", shortNumber(sse)) + ", peak_torque max " +
            withUnit("peak_torque", shortNumber(peak)) + ", effort " +
            withUnit("effort", shortNumber(m->effort));
  } else if (r.ok) {
    line += ", " + std::to_string(r.trace.rowCount()) + " rows (no metrics)";
  }
  return line + " -> " + where;
}

// What summary.json gathers: the scenarios (name, source, hash) and each run's metrics.
struct Summary {
  nlohmann::json scenarios = nlohmann::json::array();
  nlohmann::json runs = nlohmann::json::array();
};

// Every run's label and verdict, over all the cases of the command.
using Verdicts = std::vector<std::pair<std::string, sim::RunVerdict>>;

// summary.json with the report's schema where it applies: no claims and no model section.
std::string summaryFile(const Summary& s) {
  nlohmann::json j;
  j["format_version"] = base::kFormatVersion;
  j["program"] = base::provenance();
  j["scenarios"] = s.scenarios;
  j["runs"] = s.runs;
  return j.dump(2) + "\n";
}

// Runs one case into `staging` under `base` ("" or the case's name).
void runCase(scenario::Scenario sc, OutputStaging& staging, const std::filesystem::path& base,
             const std::string& shown_root, double max_wall, ProgressLine& progress,
             Summary& summary, Verdicts& verdicts) {
  summary.scenarios.push_back(
      {{"name", sc.name}, {"source", sc.source}, {"sha256", base::sha256Hex(scenarioText(sc))}});
  staging.write(base / "scenario.toml", scenario::resolvedScenarioToml(sc));
  sc.run.max_wall_seconds = max_wall;
  if (const auto w = tune::pidStabilityWarning(sc))
    info() << "spacearm: warning: " << sc.name << ": " << *w << "\n";
  for (const control::ControllerKind kind : sc.controllers) {
    const std::string controller = control::nameOf(kind);
    const std::string label = sc.name + (openLoopOnly(sc) ? "" : " / " + controller);
    sc.run.progress = [&, T = sc.run.duration](double t) {
      progress(label, "t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                          sim::formatNumber(T) + " s");
    };
    const scenario::ControllerRun run = scenario::runController(sc, kind);
    progress.done();
    const sim::RunResult& r = run.result;
    // An open-loop scenario writes its trace.csv; a closed-loop one a folder per controller.
    const std::filesystem::path dir = openLoopOnly(sc) ? base : base / controller;
    staging.write(dir / "trace.csv", r.trace.toCsv());
    if (report::hasJointNames(sc.system))
      staging.write(dir / "trace-columns.json",
                    report::traceColumnsJson(r.trace.columns(), sc.system).dump(2) + "\n");
    nlohmann::json m = report::metricsJson(sc.name, controller, r.ok, r.failure, run.metrics,
                                           sc.system.joint_names);
    m["verdict"] = report::verdictJson(run.verdict);
    verdicts.emplace_back(label, run.verdict);
    if (!openLoopOnly(sc))
      staging.write(dir / "metrics.json", report::metricsFile(m).dump(2) + "\n");
    summary.runs.push_back(m);
    const std::string where =
        dir.empty() ? shown_root : (std::filesystem::path(shown_root) / dir).string();
    if (!quiet()) std::cout << summaryLine(label, run, where) << std::endl;
    if (!r.ok) {
      std::cerr << "spacearm: " << label << ": FAILED: " << r.failure << "\n";
    }
  }
}

int run(const RunOptions& o) {
  const std::vector<scenario::Scenario> scenarios = scenariosToRun(o);
  const bool one_case = !o.file.empty() || !o.embedded_case.empty();
  checkDistinctNames(scenarios);
  ProgressLine progress;
  Verdicts verdicts;
  if (!o.out.empty()) {
    // One folder: the case's entries at its top, or (every embedded case) a folder per case.
    std::vector<std::string> entries;
    if (one_case)
      entries = caseEntries(scenarios.front());
    else
      for (const auto& sc : scenarios) entries.push_back(sc.name);
    entries.push_back("summary.json");
    OutputStaging staging(o.out, entries, o.force, {std::filesystem::path(o.file)});
    Summary summary;
    for (const auto& sc : scenarios)
      runCase(sc, staging, one_case ? "" : sc.name, o.out, o.max_wall, progress, summary, verdicts);
    staging.write("summary.json", summaryFile(summary));
    staging.commit();
  } else {
    // runs/<case>, each replaced on its own: every output folder is checked before any runs.
    std::vector<std::unique_ptr<OutputStaging>> stagings;
    for (const auto& sc : scenarios) {
      std::vector<std::string> entries = caseEntries(sc);
      entries.push_back("summary.json");
      stagings.push_back(std::make_unique<OutputStaging>(
          std::filesystem::path(kDefaultRunRoot) / sc.name, entries, o.force));
    }
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const std::string root =
          (std::filesystem::path(kDefaultRunRoot) / scenarios[i].name).string();
      Summary summary;
      runCase(scenarios[i], *stagings[i], "", root, o.max_wall, progress, summary, verdicts);
      stagings[i]->write("summary.json", summaryFile(summary));
      stagings[i]->commit();
    }
  }
  std::vector<sim::RunVerdict> all;
  for (const auto& v : verdicts) all.push_back(v.second);
  if (!quiet()) std::cout << verdictTally(all) << std::endl;
  return reportFailOn(o.fail_on, verdicts) ? 1 : 0;
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Simulate a scenario and write its trace.csv (and metrics.json per controller), its "
      "resolved scenario.toml and a summary.json; print a line per run; default: every "
      "embedded case");
  auto o = std::make_shared<RunOptions>();
  addScenarioOptions(*cmd, o->file, o->embedded_case);
  addOutputOptions(*cmd, o->out, o->force, std::string(kDefaultRunRoot) + "/<case>");
  addMaxWallOption(*cmd, o->max_wall);
  addFailOnOption(*cmd, o->fail_on);
  addQuietOption(*cmd);
  return [o] { return run(*o); };
}

}  // namespace spacearm::cli
