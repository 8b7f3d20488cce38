// `spacearm tune`: the best fixed gains of smpid or pid within the scenario's gain ranges, by
// the gain tuner on runs of the scenario; printed, and written as a scenario that `run` reads.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/FileOutput.h"
#include "cli/Progress.h"
#include "cli/ScenarioSource.h"
#include "cli/TuneCriteria.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/MetricCatalog.h"
#include "sim/Trace.h"
#include "tune/GainTuner.h"

namespace spacearm::cli {

namespace {

// About 40 s of paper-step under smpid on this 2-core VM (docs/tuning.md).
constexpr int kDefaultEvaluations = 200;
constexpr int kMaxEvaluations = 100000;

struct TuneOptions {
  std::string scenario;
  std::string controller = "smpid";
  std::string objective = "iae";
  std::vector<std::string> limits;
  int evaluations = kDefaultEvaluations;
  std::uint64_t seed = 1;
  std::string alpha_range;  // "MIN,MAX"; empty: the fuzzy scheduler's alpha levels
  std::string out;
  double max_wall = kDefaultMaxWall;
};

// The decision variables, in this order: K'_p, K'_d, alpha.
const char* const kGainNames[] = {"KPN", "KDN", "alpha"};

control::FixedGainParameters& lawGains(scenario::Scenario& sc, const std::string& controller) {
  return controller == "pid" ? sc.control.pid.gains : sc.control.smpid;
}

const control::FixedGainParameters& lawGains(const scenario::Scenario& sc,
                                             const std::string& controller) {
  return controller == "pid" ? sc.control.pid.gains : sc.control.smpid;
}

void setGains(scenario::Scenario& sc, const std::string& controller, const std::vector<double>& x) {
  control::NormalizedGains& g = lawGains(sc, controller).normalized;
  g.KPN = x[0];
  g.KDN = x[1];
  g.alpha = x[2];
}

// --alpha-range MIN,MAX: within the loader's range for alpha, MIN <= MAX.
std::pair<double, double> parseAlphaRange(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("--alpha-range '" + text + "': " + why +
                                " (expected MIN,MAX with 1e-3 <= MIN <= MAX <= 1e3)");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) fail("no comma");
  double v[2];
  const std::string parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int k = 0; k < 2; ++k) {
    std::size_t used = 0;
    try {
      v[k] = std::stod(parts[k], &used);
    } catch (...) {
      used = 0;
    }
    if (parts[k].empty() || used != parts[k].size() || !std::isfinite(v[k]))
      fail("'" + parts[k] + "' is not a number");
  }
  if (!(v[0] >= 1e-3 && v[1] <= 1e3 && v[0] <= v[1])) fail("out of range or MIN > MAX");
  return {v[0], v[1]};
}

// The box: K'_p and K'_d over [0, 1], held at the scenario's value when their gain range is a
// single value (they then change nothing); alpha over the fuzzy scheduler's alpha levels (what
// the paper lets alpha be), or --alpha-range.
void gainBox(const scenario::Scenario& sc, const std::string& controller,
             const std::string& alpha_range, std::vector<double>& lower,
             std::vector<double>& upper) {
  const control::FixedGainParameters& g = lawGains(sc, controller);
  lower = {0, 0, 0};
  upper = {1, 1, 0};
  if (g.ranges.KP_min == g.ranges.KP_max) lower[0] = upper[0] = g.normalized.KPN;
  if (g.ranges.KD_min == g.ranges.KD_max) lower[1] = upper[1] = g.normalized.KDN;
  if (alpha_range.empty()) {
    const auto& levels = sc.control.fuzzy.alpha_levels;
    lower[2] = *std::min_element(levels.begin(), levels.end());
    upper[2] = *std::max_element(levels.begin(), levels.end());
  } else {
    std::tie(lower[2], upper[2]) = parseAlphaRange(alpha_range);
  }
}

// What a point is judged by: the objective and the limits, each with the joints it counts.
struct Criteria {
  std::string objective;
  std::vector<bool> objective_joints;
  std::vector<MetricLimit> limits;
  std::vector<std::vector<bool>> limit_joints;
};

// One point's run and what the tuner needs of it; `metrics` receives the run's metrics.
tune::Evaluation evaluateGains(scenario::Scenario sc, const std::string& controller,
                               const std::vector<double>& x, const Criteria& c,
                               std::optional<sim::RunMetrics>* metrics = nullptr) {
  setGains(sc, controller, x);
  const scenario::ControllerRun run = scenario::runController(sc, controller);
  if (metrics) *metrics = run.metrics;
  tune::Evaluation e;
  if (!run.result.ok || !run.metrics) return e;
  const std::optional<double> f = objectiveValue(*run.metrics, c.objective, c.objective_joints);
  if (!f) return e;
  for (std::size_t i = 0; i < c.limits.size(); ++i) {
    const std::optional<double> v = limitedValue(*run.metrics, c.limits[i], c.limit_joints[i]);
    if (!v) return e;
    e.constraints.push_back(limitExcess(*v, c.limits[i]));
  }
  e.ok = true;
  e.objective = *f;
  return e;
}

std::string unitOf(const std::string& key) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return e && *e->unit ? std::string(" ") + e->unit : "";
}

bool perJoint(const std::string& key) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return e && e->per_joint;
}

// "joint 2" or "joints 2, 3": the joints a per-joint metric counts over.
std::string jointList(const std::vector<bool>& counted) {
  std::string list;
  int count = 0;
  for (std::size_t k = 0; k < counted.size(); ++k)
    if (counted[k]) list += (count++ ? ", " : "") + std::to_string(k + 2);
  return (count == 1 ? "joint " : "joints ") + list;
}

// "KPN = 0.5, KDN = 0.5, alpha = 2: iae = 1.2 rad s, peak_torque = 8 N m" (every number in
// its shortest form that reads back exactly).
std::string pointLine(const std::vector<double>& x, const std::optional<sim::RunMetrics>& m,
                      const Criteria& c) {
  std::string line;
  for (int k = 0; k < 3; ++k)
    line += std::string(k ? ", " : "") + kGainNames[k] + " = " + sim::formatNumber(x[k]);
  if (!m) return line + ": the run failed";
  const std::optional<double> f = objectiveValue(*m, c.objective, c.objective_joints);
  line += ": " + c.objective + " = " + (f ? sim::formatNumber(*f) + unitOf(c.objective) : "none");
  for (std::size_t i = 0; i < c.limits.size(); ++i) {
    const MetricLimit& l = c.limits[i];
    const std::optional<double> v = limitedValue(*m, l, c.limit_joints[i]);
    line += ", " + l.key + " = " + (v ? sim::formatNumber(*v) + unitOf(l.key) : "none") + " (" +
            (!v                        ? "violated"
             : limitExcess(*v, l) <= 0 ? "holds"
                                       : "violated") +
            ")";
  }
  return line;
}

int tuneGains(const TuneOptions& o) {
  // Everything is checked before the first run.
  if (o.controller != "smpid" && o.controller != "pid")
    throw std::invalid_argument("--controller: '" + o.controller +
                                "' has no fixed gains to tune (tune takes smpid or pid)");
  checkTunableMetric(o.objective, "--objective");
  Criteria c;
  c.objective = o.objective;
  for (const auto& t : o.limits) c.limits.push_back(parseLimit(t));
  const std::vector<MetricLimit>& limits = c.limits;
  if (!o.alpha_range.empty()) parseAlphaRange(o.alpha_range);
  scenario::Scenario sc = scenarioByWord(o.scenario);
  if (sc.controllers == std::vector<std::string>{"open-loop"})
    throw std::invalid_argument(sc.source +
                                ": is open loop (controllers = [\"open-loop\"]): no gains to tune");
  c.objective_joints = countedJoints(sc, c.objective, "--objective");
  for (const auto& l : c.limits)
    c.limit_joints.push_back(countedJoints(sc, l.key, "--limit '" + l.text() + "'"));
  sc.controllers = {o.controller};
  // The report's figures are then this law's (a list naming others would not load).
  sc.report.figures_for.reset();
  sc.run.max_wall_seconds = o.max_wall;
  const std::filesystem::path file =
      outputFile(o.out, "tuned-" + sc.name + "-" + o.controller + ".toml");

  tune::TuneProblem p;
  gainBox(sc, o.controller, o.alpha_range, p.lower, p.upper);
  // From the scenario's own gains: the tuned ones are never worse by the tuner's order.
  const control::NormalizedGains& own_gains = lawGains(sc, o.controller).normalized;
  const std::vector<double> own = {own_gains.KPN, own_gains.KDN, own_gains.alpha};
  p.start = own;
  p.constraint_count = limits.size();
  p.evaluations = o.evaluations;
  p.seed = o.seed;
  ProgressLine progress;
  const std::string label = sc.name + " / " + o.controller;
  int made = 0;
  p.evaluate = [&](const std::vector<double>& x) {
    progress(label, "evaluation " + std::to_string(++made) + " of at most " +
                        std::to_string(o.evaluations));
    return evaluateGains(sc, o.controller, x, c);
  };
  const tune::TuneResult r = tune::tune(p);
  progress.done();

  // The centre of the box, for comparison (outside the budget).
  std::vector<double> centre(3);
  for (int k = 0; k < 3; ++k) centre[k] = (p.lower[k] + p.upper[k]) / 2;
  std::optional<sim::RunMetrics> centre_metrics, own_metrics, tuned_metrics;
  evaluateGains(sc, o.controller, centre, c, &centre_metrics);
  evaluateGains(sc, o.controller, r.x, c, &tuned_metrics);
  // The scenario's own gains too, when they are not the centre (pid's defaults are not).
  if (own != centre) evaluateGains(sc, o.controller, own, c, &own_metrics);

  std::ostringstream text;
  text << label << ": objective " << o.objective
       << (perJoint(o.objective) ? " (summed over " + jointList(c.objective_joints) + ")" : "");
  if (!limits.empty()) {
    text << ", limits ";
    for (std::size_t i = 0; i < limits.size(); ++i)
      text << (i ? ", " : "") << limits[i].text()
           << (perJoint(limits[i].key) ? " (the worst of " + jointList(c.limit_joints[i]) + ")"
                                       : "");
  }
  text << "\n  centre: " << pointLine(centre, centre_metrics, c) << "\n";
  if (own != centre) text << "  scenario's: " << pointLine(own, own_metrics, c) << "\n";
  text << "  tuned:  " << pointLine(r.x, tuned_metrics, c) << "\n";
  text << "  evaluations: " << r.evaluations << " (" << r.global_evaluations << " global, "
       << r.polish_evaluations << " polish), " << r.failed_evaluations
       << " failed or undefined; seed " << o.seed << "\n";
  if (!r.feasible) {
    std::cout << text.str();
    std::cerr << "spacearm: tune: no point within the limits in " << r.evaluations
              << " evaluations (the tuned line is the least violating); nothing written\n";
    return 1;
  }
  scenario::Scenario tuned = sc;
  setGains(tuned, o.controller, r.x);
  std::string limits_text;
  for (const auto& l : limits) limits_text += " --limit " + l.text();
  tuned.description =
      "The gains of spacearm tune " + sc.name + " --controller " + o.controller + " --objective " +
      o.objective + limits_text + (o.alpha_range.empty() ? "" : " --alpha-range " + o.alpha_range) +
      " --evaluations " + std::to_string(o.evaluations) + " --seed " + std::to_string(o.seed) +
      (sc.description.empty() ? "" : ". " + sc.description);
  writeOutputFile(file, scenario::resolvedScenarioToml(tuned));
  text << "  -> " << file.string() << "\n";
  std::cout << text.str();
  return 0;
}

}  // namespace

Action addTuneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tune",
      "Tune smpid's or pid's fixed gains (K'_p, K'_d, alpha) within the scenario's gain ranges: "
      "NLopt's ISRES, then COBYLA from its best point, seeded; write the tuned scenario");
  auto o = std::make_shared<TuneOptions>();
  cmd->add_option("scenario", o->scenario, "A scenario file, or an embedded case by name")
      ->required();
  cmd->add_option("--controller", o->controller, "smpid (default) or pid");
  cmd->add_option("--objective", o->objective,
                  "The metric to minimise (default iae; per-joint metrics summed over the joints)");
  cmd->add_option("--limit", o->limits,
                  "KEY<=X or KEY>=X on a metric (per-joint metrics: the worst joint); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--evaluations", o->evaluations,
                  "Runs in all, global search and polish (default " +
                      std::to_string(kDefaultEvaluations) + ")")
      ->check(CLI::Range(2, kMaxEvaluations));
  cmd->add_option("--seed", o->seed, "The global search's seed (default 1)");
  cmd->add_option("--alpha-range", o->alpha_range,
                  "MIN,MAX of alpha (default: the fuzzy scheduler's alpha levels, 1 to 3)");
  cmd->add_option("--out", o->out,
                  "The tuned scenario (default tuned-<case>-<controller>.toml here)");
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return tuneGains(*o); };
}

}  // namespace spacearm::cli
