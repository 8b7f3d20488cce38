// The simulations of a report as jobs of one pool, then the report itself.
#include "report/ReportRun.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <future>

#include "report/ModelSection.h"
#include "report/ParallelFor.h"
#include "scenario/VerificationCases.h"
#include "sim/ControlledDrive.h"
#include "sweep/SweepRun.h"

namespace spacearm::report {

namespace {

// Whether the case's figures are drawn from the runs' full-rate records (ReportBuilder.cpp).
bool drawsFromFullRate(const scenario::Scenario& sc) {
  return sc.sample_rate && sim::sampledOutputWarning(sc.run.output_interval, *sc.sample_rate);
}

// The study's runs as jobs: each tuning (after the fsmpid run of its case), then the sweep's
// runs, small ones that even out the end of the pool.
void addRobustnessJobs(const RobustnessSettings& settings, const std::vector<ReportCase>& cases,
                       const std::vector<int>& fsmpid_of,
                       std::vector<std::promise<void>>& fsmpid_done, RobustnessEvidence& out,
                       std::vector<std::function<void()>>& jobs) {
  out.sweep_case = settings.sweep_case;
  out.sweep = settings.sweep_case.sweep.value_or(scenario::SweepSettings{});
  out.data = sweepFrame(out.sweep_case, out.sweep);
  const auto tuned_here = [&](const scenario::Scenario& sc) {
    return tunedCase(sc) &&
           (!settings.tune_paper_system_only || model::sameSystem(sc.system, model::table4()));
  };
  std::size_t tuned = 0;
  for (const auto& c : cases) tuned += tuned_here(c.scenario) ? 1 : 0;
  out.tunings.resize(tuned);
  std::size_t t = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!tuned_here(cases[ci].scenario)) continue;
    jobs.push_back([&, ci, slot = t++] {
      fsmpid_done[ci].get_future().wait();
      const ReportCase& c = cases[ci];
      const scenario::ControllerRun& f = c.runs[static_cast<std::size_t>(fsmpid_of[ci])];
      CaseTuning& r = out.tunings[slot];
      if (!f.result.ok || !f.metrics) {
        r.case_name = c.scenario.name;
        r.failure = "fsmpid's run of the case failed: no peak torque to tune under";
        return;
      }
      double peak = 0;
      for (const auto& j : f.metrics->joints) peak = std::max(peak, j.peak_torque);
      r = runCaseTuning(c.scenario, settings, peak);
    });
  }
  const std::vector<std::string> controllers = sweep::sweptControllers(out.sweep_case);
  out.data.rows.resize(controllers.size() * static_cast<std::size_t>(out.sweep.runs));
  for (std::size_t ctl = 0; ctl < controllers.size(); ++ctl)
    for (long k = 0; k < out.sweep.runs; ++k)
      jobs.push_back(
          [&out, &settings, controller = controllers[ctl],
           slot = ctl * static_cast<std::size_t>(out.sweep.runs) + static_cast<std::size_t>(k), k] {
            sweep::RunRow row =
                sweep::runSweepRun(out.sweep_case, out.sweep, out.data.columns, controller, k,
                                   settings.sweep_case.run.max_wall_seconds);
            row.wall_s = 0;  // not reproducible: the report's files are the same on every run
            out.data.rows[slot] = std::move(row);
          });
}

}  // namespace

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
  int total = 0;  // every job, counted once they are all made (the progress lines read it)
  // The study's tunings wait for fsmpid's run of their case (its peak torque is their limit):
  // that run's job comes earlier in the pool, so it has been taken by the time one waits.
  std::vector<std::promise<void>> fsmpid_done(cases.size());
  std::vector<int> fsmpid_of(cases.size(), -1);
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const auto& list = cases[ci].scenario.controllers;
    const auto at = std::find(list.begin(), list.end(), "fsmpid");
    if (at != list.end()) fsmpid_of[ci] = static_cast<int>(at - list.begin());
  }
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    ReportCase& c = cases[ci];
    c.runs.assign(c.scenario.controllers.size(), {});
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      jobs.push_back([&, &c = c, ci, i] {
        struct Signal {  // set however the job ends
          std::promise<void>* p;
          ~Signal() {
            if (p) p->set_value();
          }
        } signal{fsmpid_of[ci] == static_cast<int>(i) ? &fsmpid_done[ci] : nullptr};
        scenario::Scenario sc = c.scenario;
        const std::string label = sc.name + " / " + sc.controllers[i];
        // Inside a long run too: where it is.
        sc.run.progress = [&, label, T = sc.run.duration](double t) {
          progress("simulate " + std::to_string(finished.load()) + "/" + std::to_string(total),
                   label + ", t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                       sim::formatNumber(T) + " s");
        };
        c.runs[i] = scenario::runController(sc, sc.controllers[i]);
        // The metrics are made from the full-rate record; the pages draw from it only for a
        // sampled law whose trace rows are further apart than its period (writeCase).
        if (!drawsFromFullRate(sc)) c.runs[i].result.full_rate = sim::Trace();
      });
  }
  if (settings.robustness)
    addRobustnessJobs(*settings.robustness, cases, fsmpid_of, fsmpid_done,
                      input.robustness.emplace(), jobs);
  total = static_cast<int>(jobs.size());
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
