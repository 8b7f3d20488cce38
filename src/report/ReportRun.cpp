// The simulations of a report as jobs of one pool, then the report itself.
#include "report/ReportRun.h"

#include <atomic>
#include <cmath>
#include <functional>

#include "report/ModelSection.h"
#include "report/ParallelFor.h"
#include "scenario/VerificationCases.h"

namespace spacearm::report {

ReportRunOutcome runReport(std::vector<ReportCase> cases, const std::filesystem::path& dir,
                           const ReportRunSettings& settings) {
  const Progress progress = settings.progress ? settings.progress : [](auto&, auto&) {};
  auto enter = [&](const std::string& stage) {
    if (settings.clock) settings.clock->enter(stage);
  };
  ReportInput input;
  input.systems = otherSystems(cases);
  // The verification runs of the paper's system and of every other one.
  struct Verification {
    ModelEvidence* evidence;
    scenario::VerificationCases cases;
  };
  std::vector<Verification> checks;
  checks.push_back({&input.model, scenario::verificationCases(model::table4(), "open-loop")});
  for (SystemEvidence& s : input.systems)
    checks.push_back({&s.evidence, scenario::verificationCases(s.system, s.cases.front())});
  for (Verification& v : checks) {
    v.evidence->equivalence_case = v.cases.equivalence_name;
    v.evidence->conservation_case = v.cases.conservation_name;
  }

  // Every simulation is a job; results land in fixed slots, so the order of completion does not
  // change the report. The verification runs first: they are the longest (accuracy 1e-12 or
  // 1e-11), and a long job last would leave the other threads idle at the end.
  std::vector<std::function<void()>> jobs;
  input.parts = settings.parts;
  if (!settings.parts.model_section) checks.clear();
  for (Verification& v : checks) {
    ModelEvidence& e = *v.evidence;
    const scenario::VerificationCases& c = v.cases;
    jobs.push_back([&e, &c] { e.free_floating = scenario::runScenario(c.free_floating).trace; });
    jobs.push_back([&e, &c] { e.dem = scenario::runScenario(c.dem).trace; });
    jobs.push_back([&e, &c] { e.coast = scenario::runScenario(c.coast).trace; });
  }
  std::atomic<int> finished{0};
  const int total = static_cast<int>(jobs.size()) + [&] {
    int n = 0;
    for (const auto& c : cases) n += static_cast<int>(c.scenario.controllers.size());
    return n;
  }();
  for (auto& c : cases) {
    c.runs.assign(c.scenario.controllers.size(), {});
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      jobs.push_back([&, &c = c, i] {
        scenario::Scenario sc = c.scenario;
        const std::string label = sc.name + " / " + sc.controllers[i];
        // Inside a long run too: where it is.
        sc.run.progress = [&, label, T = sc.run.duration](double t) {
          progress("simulate " + std::to_string(finished.load()) + "/" + std::to_string(total),
                   label + ", t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                       sim::formatNumber(T) + " s");
        };
        c.runs[i] = scenario::runController(sc, sc.controllers[i]);
      });
  }
  // A thread out of work stops its clock.
  struct IdleAtExit {
    StageClock* clock;
    ~IdleAtExit() {
      if (clock) clock->enter("idle");
    }
  };
  parallelFor(
      jobs.size(), settings.jobs, [&] { return IdleAtExit{settings.clock}; },
      [&](std::size_t j, IdleAtExit&) {
        enter("simulate");
        jobs[j]();
        progress("simulate", std::to_string(++finished) + "/" + std::to_string(total));
      });
  if (settings.clock) settings.clock->stop();  // the simulations' threads are done

  ReportRunOutcome outcome;
  for (const auto& c : cases)
    for (const auto& r : c.runs) {
      ++outcome.runs;
      if (!r.result.ok)
        outcome.failures.push_back(c.scenario.name + " / " + r.controller + ": " +
                                   r.result.failure);
    }
  input.cases = std::move(cases);
  writeReport(
      input, dir,
      [&](const std::string& what, const std::string& stage) {
        enter(stage == "compare" ? "plot" : stage);
        progress(what, stage);
      },
      settings.jobs);
  return outcome;
}

}  // namespace spacearm::report
