// `spacearm sweep`: runs of a scenario on plants drawn around the controller's model, into a
// SQLite file and a page; one shard of them; or one run again.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "base/FormatVersion.h"
#include "base/JobGraph.h"
#include "base/JoinedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/Progress.h"
#include "cli/ScenarioSource.h"
#include "cli/SweepOutput.h"
#include "report/MetricsJson.h"
#include "report/TraceColumns.h"
#include "scenario/ScenarioError.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/Trace.h"
#include "sweep/PlantDraws.h"
#include "sweep/SweepDatabase.h"
#include "sweep/SweepMeta.h"

namespace spacearm::cli {

namespace {

struct SweepOptions {
  std::string scenario;
  std::string runs, spread, seed;  // empty: the scenario's [sweep], else its defaults
  std::string shard;               // "k/N"; empty: the whole sweep
  long only_run = -1;
  std::string controller;
  std::string format = "sqlite";
  std::string out;
  bool force = false;
  int jobs = 0;
  double max_wall = kDefaultMaxWall;
};

[[noreturn]] void badOption(const std::string& option, const std::string& what) {
  throw std::invalid_argument(option + ": " + what);
}

// A whole number in [lo, hi] written in full (no sign, no exponent).
long wholeNumber(const std::string& option, const std::string& s, long lo, long hi) {
  const std::string range =
      "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (s.empty() || s.size() > 16 || s.find_first_not_of("0123456789") != std::string::npos)
    badOption(option, "must be " + range + " (got '" + s + "')");
  const long x = std::stol(s);
  if (x < lo || x > hi) badOption(option, "must be " + range + " (got '" + s + "')");
  return x;
}

// The scenario's [sweep] with the command line's values over it.
scenario::SweepSettings settingsOf(const scenario::Scenario& sc, const SweepOptions& o) {
  scenario::SweepSettings s = sc.sweep.value_or(scenario::SweepSettings{});
  if (!o.runs.empty()) s.runs = wholeNumber("--runs", o.runs, 1, scenario::kMaxSweepRuns);
  if (!o.seed.empty())
    s.seed = static_cast<std::uint64_t>(
        wholeNumber("--seed", o.seed, 0, static_cast<long>(scenario::kMaxSweepSeed)));
  if (!o.spread.empty()) {
    std::size_t used = 0;
    double x = NAN;
    try {
      x = std::stod(o.spread, &used);
    } catch (...) {
      used = 0;
    }
    if (used != o.spread.size() || !(x >= 0 && x <= scenario::kMaxSweepSpread))
      badOption("--spread", "must be a number from 0 to " +
                                sim::formatNumber(scenario::kMaxSweepSpread) + " (got '" +
                                o.spread + "')");
    s.spread = x;
  }
  return s;
}

// "k/N": shard k (1 to N) of N.
std::pair<long, long> shardOf(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    badOption("--shard", "must be K/N, e.g. 2/4 (got '" + text + "')");
  const long n = wholeNumber("--shard", text.substr(slash + 1), 1, 100000);
  const long k = wholeNumber("--shard", text.substr(0, slash), 1, n);
  return {k, n};
}

sweep::SweepMeta metaOf(const scenario::Scenario& sc, const scenario::SweepSettings& s,
                        const std::vector<std::string>& controllers, const std::string& shard) {
  return sweep::sweepMeta(sc, scenarioText(sc), s, controllers, shard);
}

// The row as one JSON object: what --only-run prints, every column but the wall time.
nlohmann::ordered_json rowJson(const sweep::SweepColumns& c, const sweep::RunRow& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["run"] = r.run;
  j["controller"] = r.controller;
  char seed[24];
  std::snprintf(seed, sizeof seed, "%016llx", static_cast<unsigned long long>(r.seed));
  j["seed"] = seed;
  for (std::size_t i = 0; i < c.draws.size(); ++i) j[c.draws[i]] = r.draws[i];
  for (std::size_t i = 0; i < c.metrics.size(); ++i)
    j[c.metrics[i]] = r.metrics[i] && std::isfinite(*r.metrics[i])
                          ? nlohmann::ordered_json(*r.metrics[i])
                          : nlohmann::ordered_json(nullptr);
  j["status"] = r.ok ? "ok" : "failed";
  j["reason"] = r.reason;
  j["steps"] = r.steps;
  return j;
}

// Run K again: a JSON line per controller on stdout; with --out, each run's trace.csv and
// metrics.json and the drawn scenario, as `run` writes them (so `figure` can draw them).
int onlyRun(const scenario::Scenario& sc, const scenario::SweepSettings& s,
            const std::vector<std::string>& controllers, const SweepOptions& o) {
  if (o.only_run >= s.runs)
    badOption("--only-run", "run " + std::to_string(o.only_run) +
                                " is not in the sweep (runs 0 to " + std::to_string(s.runs - 1) +
                                ")");
  const sweep::SweepColumns columns = sweep::sweepColumns(sc, s);
  std::unique_ptr<OutputStaging> staging;
  if (!o.out.empty()) {
    std::vector<std::string> entries = controllers;
    entries.push_back("scenario.toml");
    staging = std::make_unique<OutputStaging>(o.out, entries, o.force);
    staging->write("scenario.toml",
                   scenario::resolvedScenarioToml(sweep::drawnScenario(sc, s, o.only_run)));
  }
  int failed = 0;
  for (const auto& c : controllers) {
    scenario::ControllerRun run;
    const sweep::RunRow row =
        sweep::runSweepRun(sc, s, columns, c, o.only_run, o.max_wall, staging ? &run : nullptr);
    std::cout << rowJson(columns, row).dump() << std::endl;
    if (!row.ok) {
      ++failed;
      std::cerr << "spacearm: " << sc.name << " / " << c << " run " << o.only_run
                << ": FAILED: " << row.reason << "\n";
    }
    if (staging) {
      staging->write(std::filesystem::path(c) / "trace.csv", run.result.trace.toCsv());
      if (report::hasJointNames(sc.system))
        staging->write(std::filesystem::path(c) / "trace-columns.json",
                       report::traceColumnsJson(run.result.trace.columns(), sc.system).dump(2) +
                           "\n");
      staging->write(std::filesystem::path(c) / "metrics.json",
                     report::metricsFile(report::metricsJson(sc.name, c, run.result.ok,
                                                             run.result.failure, run.metrics,
                                                             sc.system.joint_names))
                             .dump(2) +
                         "\n");
    }
  }
  if (staging) staging->commit();
  return failed == 0 ? 0 : 1;
}

int sweepCommand(const SweepOptions& o) {
  const scenario::Scenario sc = scenarioByWord(o.scenario);
  const scenario::SweepSettings s = settingsOf(sc, o);
  std::vector<std::string> controllers = sweep::sweptControllers(sc);
  if (controllers.empty())
    throw scenario::ScenarioError(sc.source, 0, 0, "controllers",
                                  "a sweep needs a closed-loop controller, and the scenario lists "
                                  "none");
  if (!o.controller.empty()) {
    if (std::find(controllers.begin(), controllers.end(), o.controller) == controllers.end())
      badOption("--controller", "'" + o.controller + "' is not one of the scenario's (" +
                                    base::joined(controllers, ",") + ")");
    controllers = {o.controller};
  }
  // Every option is checked before anything runs, those --only-run does not use too.
  const auto [shard_k, shard_n] = o.shard.empty() ? std::pair<long, long>{1, 1} : shardOf(o.shard);
  if (o.only_run >= 0) return onlyRun(sc, s, controllers, o);

  const bool whole = o.shard.empty();
  const bool csv = csvFormat(o.format);
  const std::string out = o.out.empty() ? "sweeps/" + sc.name : o.out;
  // A shard writes its database only: its page would show part of the sweep.
  OutputStaging staging(out, sweepEntries(whole, csv), o.force);

  const sweep::SweepColumns columns = sweep::sweepColumns(sc, s);
  const std::vector<long> runs = sweep::shardRuns(s.runs, shard_k, shard_n);
  struct Task {
    std::string controller;
    long k;
  };
  std::vector<Task> tasks;
  for (const auto& c : controllers)
    for (long k : runs) tasks.push_back({c, k});
  sweep::SweepData data;
  data.meta = metaOf(sc, s, controllers,
                     whole ? "all" : std::to_string(shard_k) + "/" + std::to_string(shard_n));
  data.columns = columns;
  data.rows.resize(tasks.size());
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ProgressLine progress;
  std::atomic<std::size_t> done{0};
  // The runs share nothing a thread must own: no state per thread.
  struct NoThreadState {};
  base::JobGraph<NoThreadState> pool;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    pool.add(0, [&, i](NoThreadState&) {
      data.rows[i] =
          sweep::runSweepRun(sc, s, columns, tasks[i].controller, tasks[i].k, o.max_wall);
      progress("sweep " + sc.name,
               std::to_string(++done) + " of " + std::to_string(tasks.size()) + " runs");
    });
  pool.run(jobs, [] { return std::make_unique<NoThreadState>(); });
  progress.done();
  sweep::sortRows(data);
  writeSweepOutput(staging, data, whole, csv);
  staging.commit();
  long failed = 0;
  for (const auto& r : data.rows) failed += r.ok ? 0 : 1;
  if (!quiet())
    std::cout << sc.name << ": " << data.rows.size() << " runs (" << controllers.size()
              << (controllers.size() == 1 ? " controller" : " controllers")
              << (whole ? "" : ", shard " + o.shard) << "), " << failed << " failed -> " << out
              << std::endl;
  return 0;
}

}  // namespace

Action addSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario on plants drawn around the controller's model (masses, inertias, lengths "
      "within +-spread) for each of its controllers; write sweep.sqlite, a page of the "
      "distributions and the worst and failed runs (docs/sweeps.md)");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("scenario", o->scenario, "A scenario file, or an embedded case by name")
      ->required();
  cmd->add_option("--runs", o->runs, "Runs per controller (default: [sweep] runs, else 20)");
  cmd->add_option(
      "--spread", o->spread,
      "Largest relative change of a parameter, 0 to 0.95 (default: [sweep] spread, else 0.2)");
  cmd->add_option("--seed", o->seed, "The sweep's seed, 0 to 2^53 (default: [sweep] seed, else 1)");
  cmd->add_option(
      "--shard", o->shard,
      "K/N: only the runs k with k % N == K - 1, into a database of their own (no page); "
      "`spacearm merge` joins the N parts");
  cmd->add_option(
         "--only-run", o->only_run,
         "Run K again alone (for every controller, or --controller) and print its row as JSON")
      ->check(CLI::Range(0L, scenario::kMaxSweepRuns - 1));
  cmd->add_option("--controller", o->controller, "Only this controller of the scenario's");
  cmd->add_option("--format", o->format, "sqlite (default), or csv: runs.csv beside the database")
      ->check(CLI::IsMember({"sqlite", "csv"}));
  addOutputOptions(*cmd, o->out, o->force, "sweeps/<case>");
  addJobsOption(*cmd, o->jobs);
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return sweepCommand(*o); };
}

}  // namespace spacearm::cli
