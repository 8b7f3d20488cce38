// A whole report as one pool of jobs: every simulation, and each part as soon as its runs are done.
#include "report/ReportRun.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>

#include "base/JobGraph.h"
#include "report/sections/ModelSection.h"
#include "scenario/VerificationCases.h"
#include "sweep/SweepRun.h"
#include "tune/FixedGainTuning.h"

namespace spacearm::report {

namespace {

using Thread = ReportWriter::ThreadResources;
using Graph = base::JobGraph<Thread>;
using Id = Graph::Id;

// The ranks of the pool's jobs: a part is written as soon as its runs are done (so that its
// traces can go), the simulations come in the order they were added (the longest first), and the
// sweep's small runs last, to even out the end.
constexpr int kWrite = 0;
constexpr int kSimulate = 1;
// The exclusive group of the parts that render: they take the pool's one set of OSMesa
// contexts in turn, and hand it on unbound.
constexpr int kRenders = 1;

// A job that renders: one at a time, its thread leaves no context current when it is done.
Graph::Job rendering(std::function<void(Thread&)> part) {
  return [part = std::move(part)](Thread& thread) {
    struct Release {
      Thread& t;
      ~Release() { t.renderers->release(); }
    } release{thread};
    part(thread);
  };
}
constexpr int kSweepRun = 2;

// Adds a simulation job of a rank after some others; returns its id.
using AddSimulation =
    std::function<Id(int rank, std::function<void()> run, const std::vector<Id>& after)>;

// What the cache knows a sweep's row by beyond its scenario: the controller, the run, the sweep's
// settings and the row's columns.
std::string sweepRowName(const study::RobustnessEvidence& out, const std::string& controller,
                         long k) {
  std::string name = "sweep row of " + controller + ", run " + std::to_string(k) + " of " +
                     std::to_string(out.sweep.runs) + ", spread " +
                     sim::formatNumber(out.sweep.spread) + ", seed " +
                     std::to_string(out.sweep.seed) + ", " + out.sweep.distribution + " over";
  for (const std::string& p : out.sweep.parameters) name += " " + p;
  name += ", columns";
  for (const auto* columns : {&out.data.columns.draws, &out.data.columns.metrics})
    for (const std::string& c : *columns) name += " " + c;
  return name;
}

// A double by its bits, for a key.
std::string bitsOf(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

// What the cache knows a case's tuning by beyond its scenario: everything asked of it (the
// limit's bound, fsmpid's peak torque, by its bits).
std::string tuningName(const tune::FixedGainTuning& t) {
  std::string name = "tuning of " + control::nameOf(t.controller) +
                     (t.per_joint ? " per joint" : "") + ", objective " + t.objective + ", limits";
  for (const tune::MetricLimit& l : t.limits)
    name += " " + l.key + (l.at_most ? "<=" : ">=") + bitsOf(l.bound);
  name += ", evaluations " + std::to_string(t.evaluations) + ", polish " + bitsOf(t.polish_share) +
          ", seed " + std::to_string(t.seed);
  for (const auto* range : {&t.alpha_range, &t.omega_range, &t.scale_range})
    name += *range ? ", range " + bitsOf((*range)->first) + " " + bitsOf((*range)->second)
                   : std::string(", no range");
  name += ", duration " + bitsOf(t.duration) + ", accuracy " + bitsOf(t.accuracy) + ", method " +
          (t.method ? std::to_string(static_cast<int>(*t.method)) : std::string("none")) +
          ", output interval " + bitsOf(t.output_interval) + ", max wall " + bitsOf(t.max_wall) +
          (t.rerun_points ? ", rerun" : ", no rerun");
  return name;
}

// A case's tuning: the cache's when it has it (the asked tuning and the tuned scenario made
// again, as runCaseTuning makes them), else tuned (and kept when it did not fail).
study::CaseTuning cachedTuning(const scenario::Scenario& sc,
                               const study::RobustnessSettings& settings, double peak,
                               RunCache* cache) {
  if (!cache) return study::runCaseTuning(sc, settings, peak);
  const tune::FixedGainTuning asked = study::caseTuning(sc, settings, peak);
  const std::string key = cache->keyOf(sc, tuningName(asked));
  study::CaseTuning kept;
  if (cache->loadTuning(key, kept)) {
    kept.tuning = asked;
    if (kept.search) kept.tuned = tune::tunedScenario(sc, asked, kept.search->x);
    return kept;
  }
  study::CaseTuning r = study::runCaseTuning(sc, settings, peak);
  cache->storeTuning(key, r);
  return r;
}

// The study's runs as jobs: each tuning after the fsmpid run of its case (its peak torque is the
// tuning's limit), then the sweep's runs. Returns every job's id.
std::vector<Id> addRobustnessJobs(const study::RobustnessSettings& settings,
                                  const std::vector<ReportCase>& cases,
                                  const std::vector<std::optional<Id>>& fsmpid_run,
                                  study::RobustnessEvidence& out, const AddSimulation& add,
                                  RunCache* cache) {
  out.sweep_case = settings.sweep_case;
  out.sweep = settings.sweep_case.sweep.value_or(scenario::SweepSettings{});
  out.data = study::sweepFrame(out.sweep_case, out.sweep);
  const auto tuned_here = [&](const scenario::Scenario& sc) {
    return study::tunedCase(sc) &&
           (!settings.tune_paper_system_only || model::sameSystem(sc.system, model::table4()));
  };
  std::size_t tuned = 0;
  for (const auto& c : cases) tuned += tuned_here(c.scenario) ? 1 : 0;
  out.tunings.resize(tuned);
  std::vector<Id> ids;
  std::size_t t = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!tuned_here(cases[ci].scenario)) continue;
    const auto& listed = cases[ci].scenario.controllers;
    const int fsmpid = static_cast<int>(
        std::find(listed.begin(), listed.end(), control::ControllerKind::Fsmpid) - listed.begin());
    std::vector<Id> after;
    if (fsmpid_run[ci]) after.push_back(*fsmpid_run[ci]);
    ids.push_back(add(
        kSimulate,
        [&, ci, fsmpid, cache, slot = t++] {
          const ReportCase& c = cases[ci];
          study::CaseTuning& r = out.tunings[slot];
          const bool has_fsmpid = fsmpid < static_cast<int>(c.runs.size());
          const scenario::ControllerRun* f = has_fsmpid ? &c.runs[fsmpid] : nullptr;
          if (!f || !f->result.ok || !f->metrics) {
            r.case_name = c.scenario.name;
            r.failure = "fsmpid's run of the case failed: no peak torque to tune under";
          } else {
            double peak = 0;
            for (const auto& j : f->metrics->joints) peak = std::max(peak, j.peak_torque);
            r = cachedTuning(c.scenario, settings, peak, cache);
          }
        },
        after));
  }
  const std::vector<std::string> controllers = sweep::sweptControllers(out.sweep_case);
  out.data.rows.resize(controllers.size() * static_cast<std::size_t>(out.sweep.runs));
  for (std::size_t ctl = 0; ctl < controllers.size(); ++ctl)
    for (long k = 0; k < out.sweep.runs; ++k)
      ids.push_back(add(
          kSweepRun,
          [&out, &settings, cache, controller = controllers[ctl],
           slot = ctl * static_cast<std::size_t>(out.sweep.runs) + static_cast<std::size_t>(k), k] {
            const std::string key =
                cache ? cache->keyOf(out.sweep_case, sweepRowName(out, controller, k)) : "";
            if (cache)
              if (std::optional<sweep::RunRow> kept = cache->loadRow(key)) {
                out.data.rows[slot] = std::move(*kept);
                return;
              }
            sweep::RunRow row =
                sweep::runSweepRun(out.sweep_case, out.sweep, out.data.columns, controller, k,
                                   settings.sweep_case.run.max_wall_seconds);
            row.wall_s = 0;  // not reproducible: the report's files are the same on every run
            if (cache) cache->storeRow(key, row);
            out.data.rows[slot] = std::move(row);
          },
          {}));
  return ids;
}

// The pool of jobs: every simulation and every part of the report; results land in fixed slots,
// so the order of completion does not change the report.
struct Jobs {
  Jobs(const Progress& p, const std::function<void(ReportStage)>& e, RunCache* c)
      : progress(p), enter(e), cache(c) {}
  Graph graph;
  std::atomic<int> finished{0};
  int total = 0;  // the simulations, counted once they are all made (the progress lines read it)
  const Progress& progress;
  const std::function<void(ReportStage)>& enter;
  RunCache* cache;

  Id simulation(int rank, std::function<void()> run, const std::vector<Id>& after) {
    ++total;
    return graph.add(
        rank,
        [this, run = std::move(run)](auto&) {
          enter(ReportStage::Simulate);
          run();
          progress("simulate", std::to_string(++finished) + "/" + std::to_string(total));
        },
        after);
  }
  AddSimulation adder() {
    return [this](int rank, std::function<void()> run, const std::vector<Id>& after) {
      return simulation(rank, std::move(run), after);
    };
  }
};

// The verification runs of one system, and the evidence they fill.
struct Verification {
  ModelEvidence* evidence;
  scenario::VerificationCases cases;
};

// Those of the paper's system and of every other one (named, but none run, without the model
// section).
std::vector<Verification> verificationChecks(ReportInput& input) {
  std::vector<Verification> checks;
  // The paper's system's embedded cases are named open-loop-sinusoid-* (a case name's prefix).
  checks.push_back({&input.model, scenario::verificationCases(model::table4(), "open-loop")});
  for (SystemEvidence& s : input.systems)
    checks.push_back({&s.evidence, scenario::verificationCases(s.system, s.cases.front())});
  for (Verification& v : checks) {
    v.evidence->equivalence_case = v.cases.equivalence_name;
    v.evidence->conservation_case = v.cases.conservation_name;
  }
  if (!input.parts.model_section) checks.clear();
  return checks;
}

// What the cache knows a verification run by: an open-loop run's record alone.
constexpr const char* kVerificationRun = "open-loop verification";

// A verification run's record: the cache's when it has it, else run (and kept).
sim::Trace verificationTrace(const scenario::Scenario& sc, RunCache* cache) {
  const std::string key = cache ? cache->keyOf(sc, kVerificationRun) : "";
  if (cache)
    if (std::optional<scenario::ControllerRun> kept = cache->load(key))
      return std::move(kept->result.trace);
  scenario::ControllerRun run;
  run.result = scenario::runScenario(sc);
  run.result.full_rate = sim::Trace();
  if (cache) cache->store(key, run);
  return std::move(run.result.trace);
}

// The verification runs, each system's section after its three.
void addVerificationJobs(std::vector<Verification>& checks, ReportWriter& writer, Jobs& jobs) {
  for (std::size_t k = 0; k < checks.size(); ++k) {
    ModelEvidence& e = *checks[k].evidence;
    const scenario::VerificationCases& c = checks[k].cases;
    RunCache* cache = jobs.cache;
    const std::vector<Id> runs = {
        jobs.simulation(
            kSimulate,
            [&e, &c, cache] { e.free_floating = verificationTrace(c.free_floating, cache); }, {}),
        jobs.simulation(kSimulate, [&e, &c, cache] { e.dem = verificationTrace(c.dem, cache); },
                        {}),
        jobs.simulation(kSimulate, [&e, &c, cache] { e.coast = verificationTrace(c.coast, cache); },
                        {})};
    if (k == 0)
      jobs.graph.add(
          kWrite, [&](Thread& thread) { writer.writeModelSection(thread); }, runs);
    else
      jobs.graph.add(
          kWrite, [&, k](Thread& thread) { writer.writeSystemSection(k - 1, thread); }, runs);
  }
}

// The run of the case's i-th controller.
Id addControllerRun(ReportCase& c, std::size_t i, Jobs& jobs) {
  return jobs.simulation(
      kSimulate,
      [&c, &jobs, i] {
        scenario::Scenario sc = c.scenario;
        const std::string what = control::nameOf(sc.controllers[i]);
        const std::string key = jobs.cache ? jobs.cache->keyOf(sc, what) : "";
        if (jobs.cache)
          if (std::optional<scenario::ControllerRun> kept = jobs.cache->load(key)) {
            c.runs[i] = std::move(*kept);
            return;
          }
        const std::string label = sc.name + " / " + control::nameOf(sc.controllers[i]);
        // Inside a long run too: where it is.
        sc.run.progress = [&jobs, label, T = sc.run.duration](double t) {
          jobs.progress(
              "simulate " + std::to_string(jobs.finished.load()) + "/" + std::to_string(jobs.total),
              label + ", t = " + sim::formatNumber(std::round(t * 10) / 10) + " of " +
                  sim::formatNumber(T) + " s");
        };
        c.runs[i] = scenario::runController(sc, sc.controllers[i]);
        // The metrics are made from the full-rate record; the figures draw from it only when
        // fullRateDrawingReason says so.
        if (!fullRateDrawingReason(sc)) c.runs[i].result.full_rate = sim::Trace();
        if (jobs.cache) jobs.cache->store(key, c.runs[i]);
      },
      {});
}

// The cases' runs, and which of them the study waits for.
struct CaseRunIds {
  std::vector<Id> all;
  std::vector<std::optional<Id>> fsmpid;  // per case: its fsmpid run's
};

// Every case's runs, then its data and its frames (on another thread when one is free), then
// its page.
CaseRunIds addCaseJobs(ReportInput& input, ReportWriter& writer, Jobs& jobs) {
  CaseRunIds ids;
  ids.fsmpid.resize(input.cases.size());
  for (std::size_t ci = 0; ci < input.cases.size(); ++ci) {
    ReportCase& c = input.cases[ci];
    c.runs.assign(c.scenario.controllers.size(), {});
    std::vector<Id> runs;
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      runs.push_back(addControllerRun(c, i, jobs));
      if (c.scenario.controllers[i] == control::ControllerKind::Fsmpid)
        ids.fsmpid[ci] = runs.back();
    }
    ids.all.insert(ids.all.end(), runs.begin(), runs.end());
    const Id data = jobs.graph.add(
        kWrite, [&, ci](Thread& thread) { writer.writeCaseData(ci, thread); }, runs);
    const Id frames = jobs.graph.add(
        kWrite, rendering([&, ci](Thread& thread) { writer.writeCaseFrames(ci, thread); }), runs,
        kRenders);
    jobs.graph.add(kWrite, [&, ci](Thread&) { writer.writeCasePage(ci); }, {data, frames});
  }
  return ids;
}

// Runs the pool on `threads` threads; a thread out of work stops its clock when its resources go.
void runPool(Graph& graph, int threads, const Progress& progress,
             const std::function<void(ReportStage)>& enter) {
  struct Resources : ReportWriter::ThreadResources {
    std::function<void()> idle;
    ~Resources() { idle(); }
  };
  graphics::render::RendererCache renderers;  // outlives the threads' resources
  graph.run(threads, [&] {
    auto r = std::make_unique<Resources>();
    r->renderers = &renderers;
    r->idle = [&] {
      enter(ReportStage::Idle);
      progress("", stageName(ReportStage::Idle));
    };
    return r;
  });
}

ReportRunOutcome outcomeOf(const std::vector<ReportCase>& cases) {
  ReportRunOutcome outcome;
  for (const auto& c : cases)
    for (const auto& r : c.runs) {
      ++outcome.runs;
      outcome.verdicts.emplace_back(c.scenario.name + " / " + control::nameOf(r.controller),
                                    r.verdict);
      if (!r.result.ok)
        outcome.failures.push_back(c.scenario.name + " / " + control::nameOf(r.controller) + ": " +
                                   r.result.failure);
    }
  return outcome;
}

}  // namespace

ReportRunOutcome runReport(std::vector<ReportCase> cases, const std::filesystem::path& dir,
                           const ReportRunSettings& settings) {
  const Progress progress = settings.progress ? settings.progress : [](auto&, auto&) {};
  const std::function<void(ReportStage)> enter = [&](ReportStage stage) {
    if (settings.clock) settings.clock->enter(stage);
  };
  ReportInput input;
  input.parts = settings.parts;
  input.framing = settings.framing;
  input.cache = settings.cache;
  input.systems = otherSystems(cases);
  input.cases = std::move(cases);
  ReportWriter writer(input, dir, [&](const std::string& what, ReportStage stage) {
    enter(stage);
    progress(what, stageName(stage));
  });
  std::vector<Verification> checks = verificationChecks(input);

  Jobs jobs(progress, enter, settings.cache);
  jobs.graph.add(kWrite, [&](Thread& thread) { writer.writeFuzzySection(thread); });
  // The verification runs first: they are the longest (accuracy 1e-12 or 1e-11).
  addVerificationJobs(checks, writer, jobs);
  // A study's systems at their initial poses: no run to wait for.
  if (!input.framing.reproduction && input.parts.frames)
    for (std::size_t k = 0; k < input.systems.size(); ++k)
      jobs.graph.add(kWrite,
                     rendering([&, k](Thread& thread) { writer.writeSystemPicture(k, thread); }),
                     {}, kRenders);
  const CaseRunIds case_runs = addCaseJobs(input, writer, jobs);
  // The comparison's bars read only the metrics: drawn once every case's runs are done, beside
  // the last cases' pages rather than after them.
  jobs.graph.add(
      kWrite, [&](Thread& thread) { writer.writeComparison(thread); }, case_runs.all);
  if (settings.robustness) {
    std::vector<Id> study =
        addRobustnessJobs(*settings.robustness, input.cases, case_runs.fsmpid,
                          input.robustness.emplace(), jobs.adder(), settings.cache);
    // The section compares with the cases' own runs (their metrics).
    study.insert(study.end(), case_runs.all.begin(), case_runs.all.end());
    jobs.graph.add(
        kWrite, [&](Thread& thread) { writer.writeRobustnessSection(thread); }, study);
  }
  runPool(jobs.graph, settings.jobs, progress, enter);
  if (settings.clock) settings.clock->stop();
  if (settings.cache) settings.cache->trim();
  ReportRunOutcome outcome = outcomeOf(input.cases);
  writer.finish();
  return outcome;
}

}  // namespace spacearm::report
