// `spacearm report`: run the cases (in parallel), then write the reproduction report.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "base/InputFile.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/Progress.h"
#include "cli/RunVerdicts.h"
#include "cli/ScenarioSource.h"
#include "graphics/render/OffscreenContext.h"
#include "model/ManipulatorParameters.h"
#include "report/ReportRun.h"
#include "scenario/CaseName.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioError.h"
#include "scenario/ScenarioLoader.h"
#include "sweep/SweepRun.h"
#include "tune/PidStability.h"

namespace spacearm::cli {

namespace {

struct ReportOptions {
  std::vector<std::string> files;
  std::string out = "reports";
  int jobs = 0;  // 0: the number of cores
  bool timings = false;
  bool force = false;
  double max_wall = kDefaultMaxWall;
  std::vector<std::string> only;  // figures, frames, pages; empty: all of them
  bool no_animation = false;
  bool no_interactive = false;
  bool no_model_section = false;
  bool paper_sections = false;  // the paper's sections in a report of other files
  // The robustness and tuning section: the default report's sweep case, or the one named here
  // for a report of other files; --no-robustness leaves it out.
  std::string robustness;
  bool no_robustness = false;
  FailOn fail_on;
  // The run cache: its folder (default: the user's cache folder), off, and its bound in MiB.
  std::string cache;
  bool no_cache = false;
  double cache_mib = static_cast<double>(report::kDefaultCacheBytes >> 20);
};

// The sweep of the default report's robustness section (an embedded case).
constexpr const char* kRobustnessCase = "robustness-step";

// The parts to write: those --only names (all without it), less the animation and the model
// section when asked.
report::ReportParts partsOf(const ReportOptions& o) {
  report::ReportParts parts;
  if (!o.only.empty()) {
    auto named = [&](const char* part) {
      return std::find(o.only.begin(), o.only.end(), part) != o.only.end();
    };
    parts.figures = named("figures");
    parts.frames = named("frames");
    parts.pages = named("pages");
  }
  parts.animation = !o.no_animation;
  parts.interactive = !o.no_interactive;
  parts.model_section = !o.no_model_section;
  return parts;
}

// The default report: the paper's cases and their model-uncertainty variants, then the cases
// beyond the paper (a 6-joint spatial arm's step; a 7-joint arm's reach, plain and reactionless).
const char* kDefaultCases[] = {
    "paper-pulse",           "paper-step",           "paper-disturbance",
    "paper-pulse-uncertain", "paper-step-uncertain", "paper-disturbance-uncertain",
    "spatial-arm-step",      "arm7-reach",           "arm7-reach-rns"};

// The default report reproduces the paper; a report of files is a study of them, with the
// paper's sections when one of its cases simulates the paper's system (or when asked).
report::ReportFraming framingOf(const ReportOptions& o,
                                const std::vector<report::ReportCase>& cases) {
  report::ReportFraming f;
  f.reproduction = o.files.empty();
  const model::ManipulatorParameters paper = model::table4();
  f.paper_sections = f.reproduction || o.paper_sections ||
                     std::any_of(cases.begin(), cases.end(), [&](const report::ReportCase& c) {
                       return model::sameSystem(c.scenario.system, paper);
                     });
  return f;
}

std::string readText(const std::string& path) {
  return base::readInputFile(path, std::size_t{1} << 20);
}

std::string embeddedText(const std::string& name) {
  for (const auto& e : scenario::embeddedScenarios())
    if (e.name == name) return e.text;
  throw std::out_of_range("no embedded case '" + name + "'");
}

// The cases with their file texts (for the report's hashes): the files given, else the
// paper's embedded cases; names checked to be distinct.
std::vector<report::ReportCase> loadCases(const ReportOptions& o) {
  std::vector<report::ReportCase> cases;
  if (o.files.empty()) {
    for (const char* name : kDefaultCases)
      cases.push_back({scenario::embeddedScenario(name), embeddedText(name), {}});
  } else {
    std::vector<scenario::Scenario> loaded = loadScenarioFiles(o.files);
    for (std::size_t i = 0; i < loaded.size(); ++i)
      cases.push_back({std::move(loaded[i]), readText(o.files[i]), {}});
  }
  std::vector<scenario::Scenario> all;
  for (const auto& c : cases) all.push_back(c.scenario);
  checkDistinctNames(all);
  for (auto& c : cases) c.scenario.run.max_wall_seconds = o.max_wall;
  for (const auto& c : cases)
    if (const auto w = tune::pidStabilityWarning(c.scenario))
      info() << "spacearm: warning: " << c.scenario.name << ": " << *w << "\n";
  return cases;
}

// The closing lines: each failure, where the report is, and the stage timings if asked for.
void printOutcome(const ReportOptions& o, const report::ReportRunOutcome& outcome,
                  const report::StageClock& stages, double wall_seconds) {
  for (const auto& f : outcome.failures) std::cerr << "spacearm: FAILED: " << f << "\n";
  const bool pages = partsOf(o).pages;
  std::vector<sim::RunVerdict> verdicts;
  for (const auto& run : outcome.verdicts) verdicts.push_back(run.second);
  info() << "spacearm: report written to "
         << (pages ? (std::filesystem::path(o.out) / "index.html").string() : o.out) << " ("
         << verdictTally(verdicts) << ")\n";
  if (o.timings) {
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.2f", wall_seconds);  // as the stages are written
    std::cerr << "spacearm: timings (thread-seconds): " << stages.summary() << "; wall " << wall
              << " s\n";
  }
}

// The run cache the options ask for; none with --no-cache, with SPACEARM_NO_CACHE set (not
// empty) and no --cache (the tests' setting: they never write into the user's cache), or when
// there is no cache folder.
std::unique_ptr<report::RunCache> runCacheOf(const ReportOptions& o) {
  const char* off = std::getenv("SPACEARM_NO_CACHE");
  if (o.no_cache || (o.cache.empty() && off && *off)) return nullptr;
  const std::optional<std::filesystem::path> dir =
      o.cache.empty() ? report::defaultCacheDir() : std::filesystem::path(o.cache);
  if (!dir) return nullptr;
  return std::make_unique<report::RunCache>(
      *dir, static_cast<std::uint64_t>(o.cache_mib * 1024 * 1024), report::programIdentity());
}

// How many runs the cache gave, and a warning when it could not be written.
void printCacheUse(const report::RunCache* cache) {
  if (!cache) return;
  if (const std::string problem = cache->writeProblem(); !problem.empty())
    std::cerr << "spacearm: warning: the run cache could not be written (" << problem
              << "); the report does not depend on it\n";
  info() << "spacearm: run cache " << cache->dir().string() << ": " << cache->hits() << " of "
         << cache->hits() + cache->misses() << " runs read from it, " << cache->partHits() << " of "
         << cache->partHits() + cache->partMisses() << " drawings\n";
}

int makeReport(const ReportOptions& o) {
  // Load everything and check the output folder first: bad input stops the command before
  // anything is run or written.
  std::vector<report::ReportCase> cases = loadCases(o);
  std::optional<study::RobustnessSettings> robustness;
  if (!o.no_robustness && (o.files.empty() || !o.robustness.empty())) {
    robustness.emplace();
    robustness->sweep_case = o.robustness.empty() ? scenario::embeddedScenario(kRobustnessCase)
                                                  : scenarioByWord(o.robustness);
    if (sweep::sweptControllers(robustness->sweep_case).empty())
      throw scenario::ScenarioError(robustness->sweep_case.source, 0, 0, "controllers",
                                    "--robustness: a sweep needs a closed-loop controller, and "
                                    "the scenario lists none");
    robustness->sweep_case.run.max_wall_seconds = o.max_wall;
    // The default report tunes the paper's cases only (its spatial arm is not the claims').
    robustness->tune_paper_system_only = o.files.empty();
  }
  std::vector<std::string> entries = scenario::reservedCaseNames();
  for (const auto& c : cases) entries.push_back(c.scenario.name);
  OutputStaging staging(o.out, entries, o.force,
                        std::vector<std::filesystem::path>(o.files.begin(), o.files.end()));

  report::ReportRunSettings settings;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  settings.jobs = o.jobs > 0 ? o.jobs : cores;
  // The report's jobs fill the cores: llvmpipe's own rasterizer threads would only take turns
  // with them (3-case job 1.50 -> 1.46 s on 2 cores, docs/performance.md).
  if (settings.jobs >= cores) graphics::render::rasterizeOnCallingThreads();
  ProgressLine progress;
  report::StageClock stages;
  const auto started = std::chrono::steady_clock::now();
  settings.progress = std::ref(progress);
  settings.clock = &stages;
  settings.parts = partsOf(o);
  settings.framing = framingOf(o, cases);
  settings.robustness = robustness;
  const std::unique_ptr<report::RunCache> cache = runCacheOf(o);
  settings.cache = cache.get();
  const report::ReportRunOutcome outcome =
      report::runReport(std::move(cases), staging.dir(), settings);
  stages.enter(report::ReportStage::Write);
  staging.commit();
  stages.stop();
  progress.done();
  printCacheUse(cache.get());
  printOutcome(o, outcome, stages,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return reportFailOn(o.fail_on, outcome.verdicts) ? 1 : 0;
}

}  // namespace

Action addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report",
                                 "Run the cases and write the reproduction report (default: the "
                                 "paper's cases and a spatial arm)");
  auto o = std::make_shared<ReportOptions>();
  cmd->add_option("scenarios", o->files, "Scenario files (default: the paper's cases, embedded)");
  addOutputOptions(*cmd, o->out, o->force, "reports");
  addJobsOption(*cmd, o->jobs);
  addMaxWallOption(*cmd, o->max_wall);
  cmd->add_option("--only", o->only,
                  "Write only these parts, comma-separated: figures, frames, pages (the data, "
                  "summary.json and each case's scenario.toml are always written)")
      ->delimiter(',')
      ->check(CLI::IsMember({"figures", "frames", "pages"}));
  cmd->add_flag("--no-animation", o->no_animation,
                "Write the frames without their animation (the slowest part of the frames)");
  cmd->add_flag("--no-interactive", o->no_interactive,
                "Write the case pages without their interactive replay and read-out plots (and "
                "no js/ folder): the frames and figures alone");
  cmd->add_flag("--no-model-section", o->no_model_section,
                "Leave out the model section and its three verification runs (and the DEM "
                "equivalence claim)");
  cmd->add_flag("--paper-sections", o->paper_sections,
                "In a report of scenario files, show the paper's sections (claims audit, Tables 4 "
                "and 5, fuzzy scheduler, readings of the paper) even when no case simulates the "
                "paper's system");
  cmd->add_option("--robustness", o->robustness,
                  "Add the robustness and tuning section to a report of these files: sweep this "
                  "scenario (a file or an embedded case; its [sweep] table) and tune smpid in "
                  "every case that runs fsmpid beside it (the default report has it, on " +
                      std::string(kRobustnessCase) + ")");
  cmd->add_flag("--no-robustness", o->no_robustness,
                "Leave out the robustness and tuning section (its sweep and tunings)");
  auto* cache = cmd->add_option(
      "--cache", o->cache,
      "The run cache's folder: each run's result and each drawing kept under a hash of "
      "what determines it, so that the same build remakes a report writing only its pages "
      "and data (default: "
      "$XDG_CACHE_HOME/spacearm, else ~/.cache/spacearm; docs/run-cache.md)");
  cmd->add_flag("--no-cache", o->no_cache,
                "Run every simulation and draw every figure; read and write no run cache")
      ->excludes(cache);
  cmd->add_option("--cache-size", o->cache_mib,
                  "The run cache's bound in MiB: after the report, its oldest entries are dropped "
                  "until the rest fit (default 512, at most 1048576: 1 TiB)")
      ->check(CLI::Range(1.0, 1048576.0));
  addFailOnOption(*cmd, o->fail_on);
  cmd->add_flag("--timings", o->timings, "Print the wall time of each stage (also with --quiet)");
  addQuietOption(*cmd);
  return [o] { return makeReport(*o); };
}

}  // namespace spacearm::cli
