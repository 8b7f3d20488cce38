// `spacearm report`: run the cases (in parallel), then write the reproduction report.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/Progress.h"
#include "cli/ScenarioSource.h"
#include "report/ReportBuilder.h"
#include "scenario/CaseName.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioLoader.h"

namespace spacearm::cli {

namespace {

struct ReportOptions {
  std::vector<std::string> files;
  std::string out = "reports";
  int jobs = 0;  // 0: the number of cores
  bool timings = false;
  bool force = false;
  double max_wall = kDefaultMaxWall;
};

// Time per stage, for --timings: each progress call closes the calling thread's stage before it.
// Stages that run in several threads at once add up their threads' times (thread-seconds).
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  void enter(const std::string& stage) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    auto& [current, since] = threads_[std::this_thread::get_id()];
    if (!current.empty()) add(current, now - since);
    current = stage == "idle" ? std::string() : stage;  // a thread that has run out of work
    since = now;
  }
  // Closes every thread's stage.
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    for (auto& [id, open] : threads_)
      if (!open.first.empty()) add(open.first, now - open.second), open.first.clear();
  }
  std::string summary() const {
    std::string out;
    for (const auto& [stage, seconds] : totals_) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%s %.2f s", out.empty() ? "" : ", ", stage.c_str(),
                    seconds);
      out += buf;
    }
    return out;
  }

 private:
  void add(const std::string& stage, Clock::duration d) {
    for (auto& [name, seconds] : totals_)
      if (name == stage) {
        seconds += std::chrono::duration<double>(d).count();
        return;
      }
    totals_.emplace_back(stage, std::chrono::duration<double>(d).count());
  }
  std::mutex mutex_;
  std::map<std::thread::id, std::pair<std::string, Clock::time_point>> threads_;
  std::vector<std::pair<std::string, double>> totals_;
};

// The default report: the paper's cases and their model-uncertainty variants.
const char* kDefaultCases[] = {"paper-pulse",          "paper-step",
                               "paper-disturbance",    "paper-pulse-uncertain",
                               "paper-step-uncertain", "paper-disturbance-uncertain"};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string embeddedText(const std::string& name) {
  for (const auto& e : scenario::embeddedScenarios())
    if (e.name == name) return e.text;
  throw std::out_of_range("no embedded case '" + name + "'");
}

int makeReport(const ReportOptions& o) {
  // Load everything and check the output folder first: bad input stops the command before
  // anything is run or written.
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
  std::vector<std::string> entries = scenario::reservedCaseNames();
  for (const auto& c : cases) entries.push_back(c.scenario.name);
  OutputStaging staging(o.out, entries, o.force);

  ProgressLine progress;
  for (auto& c : cases) {
    c.scenario.run.max_wall_seconds = o.max_wall;
    for (std::size_t i = 0; i < c.scenario.controllers.size(); ++i) c.runs.emplace_back();
  }

  report::ReportInput input;
  input.model.equivalence_case = "open-loop-sinusoid";
  input.model.conservation_case = "open-loop-coast";
  const scenario::Scenario eq_ff = scenario::embeddedScenario("open-loop-sinusoid-free-floating");
  const scenario::Scenario eq_dem = scenario::embeddedScenario("open-loop-sinusoid-dem");
  const scenario::Scenario coast = scenario::embeddedScenario("open-loop-coast-free-floating");

  // Every simulation is a job; results land in fixed slots, so the order of completion does not
  // change the report.
  std::vector<std::function<void()>> jobs;
  std::atomic<int> finished{0};
  int total = 0;
  // The model section's open-loop runs first: they are the longest (accuracy 1e-12), and a long
  // job last would leave the other threads idle at the end.
  jobs.push_back([&] { input.model.free_floating = scenario::runScenario(eq_ff).trace; });
  jobs.push_back([&] { input.model.dem = scenario::runScenario(eq_dem).trace; });
  jobs.push_back([&] { input.model.coast = scenario::runScenario(coast).trace; });
  total += 3;
  for (auto& c : cases)
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      jobs.push_back([&c, i, &progress, &finished, &total] {
        scenario::Scenario sc = c.scenario;
        const std::string label = sc.name + " / " + sc.controllers[i];
        // Inside a long run too, on a terminal: where it is.
        sc.run.progress = [&, label, T = sc.run.duration](double t) {
          progress("simulate " + std::to_string(finished.load()) + "/" + std::to_string(total),
                   label + ", t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                       sim::formatNumber(T) + " s");
        };
        c.runs[i] = scenario::runController(sc, sc.controllers[i]);
      });
      ++total;
    }

  const int threads =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  StageClock stages;
  const auto started = StageClock::Clock::now();
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(threads, static_cast<int>(jobs.size())); ++t)
    pool.emplace_back([&] {
      for (std::size_t j; (j = next++) < jobs.size();) {
        stages.enter("simulate");
        jobs[j]();
        progress("simulate", std::to_string(++finished) + "/" + std::to_string(total));
      }
      stages.enter("idle");
    });
  for (auto& t : pool) t.join();

  int failed = 0;
  for (auto& c : cases)
    for (const auto& r : c.runs)
      if (!r.result.ok) {
        ++failed;
        progress.done();
        std::cerr << "spacearm: " << c.scenario.name << " / " << r.controller
                  << ": FAILED: " << r.result.failure << "\n";
      }
  for (auto& c : cases) input.cases.push_back(std::move(c));

  stages.stop();  // the simulations' threads are done
  report::writeReport(
      input, staging.dir(),
      [&](const std::string& what, const std::string& stage) {
        stages.enter(stage == "compare" ? "plot" : stage);
        progress(what, stage);
      },
      threads);
  stages.enter("write");
  staging.commit();
  stages.stop();
  progress.done();
  std::cerr << "spacearm: report written to "
            << (std::filesystem::path(o.out) / "index.html").string() << " (" << total - 3
            << (total - 3 == 1 ? " run, " : " runs, ") << failed << " failed)\n";
  if (o.timings)
    std::cerr << "spacearm: timings (thread-seconds): " << stages.summary() << "; wall "
              << std::chrono::duration<double>(StageClock::Clock::now() - started).count()
              << " s\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace

Action addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "Run the cases and write the reproduction report (default: the paper's cases)");
  auto o = std::make_shared<ReportOptions>();
  cmd->add_option("scenarios", o->files, "Scenario files (default: the paper's cases, embedded)");
  addOutputOptions(*cmd, o->out, o->force, "reports");
  addJobsOption(*cmd, o->jobs);
  addMaxWallOption(*cmd, o->max_wall);
  cmd->add_flag("--timings", o->timings, "Print the wall time of each stage");
  return [o] { return makeReport(*o); };
}

}  // namespace spacearm::cli
