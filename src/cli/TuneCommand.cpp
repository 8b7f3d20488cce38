// `spacearm tune`: the best fixed gains of a law (smpid's and pid's normalised gains, ctc's w,
// the scales of fsmpid's gain ranges), by the gain tuner on runs of the scenario; printed, and
// written as a scenario that `run` reads.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "base/JoinedText.h"
#include "base/QuotedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/FileOutput.h"
#include "cli/Progress.h"
#include "cli/ScenarioSource.h"
#include "model/JointNames.h"
#include "scenario/ScenarioRun.h"
#include "scenario/ScenarioWriter.h"
#include "sim/MetricCatalog.h"
#include "sim/Trace.h"
#include "tune/FixedGainTuning.h"

namespace spacearm::cli {

using tune::limitedValue;
using tune::limitExcess;
using tune::MetricLimit;
using tune::objectiveValue;
using tune::TuneCriteria;

namespace {

// About 40 s of paper-step under smpid on this 2-core VM (docs/tuning.md).
constexpr int kDefaultEvaluations = 200;
constexpr int kMaxEvaluations = 100000;

struct TuneOptions {
  std::string scenario;
  std::string controller = control::nameOf(control::ControllerKind::Smpid);
  std::string objective = "iae";
  std::vector<std::string> limits;
  int evaluations = kDefaultEvaluations;
  std::uint64_t seed = 1;
  std::string alpha_range;  // "MIN,MAX"; empty: the fuzzy scheduler's alpha levels
  std::string omega_range;  // ctc's; empty: the scenario's w / 10 to x 10
  std::string scale_range;  // fsmpid's; empty: 0.1 to 10
  bool per_joint = false;
  std::string out;
  double max_wall = kDefaultMaxWall;
  double polish_share = 0.25;
  double duration = 0;         // 0: the scenario's
  double accuracy = 0;         // 0: the scenario's
  std::string method;          // "": the scenario's
  double output_interval = 0;  // 0: the scenario's
};

// " --duration T --accuracy A --method M --output-interval H" as given (empty without them).
std::string horizonOptions(const TuneOptions& o) {
  return (o.duration > 0 ? " --duration " + sim::formatNumber(o.duration) : std::string()) +
         (o.accuracy > 0 ? " --accuracy " + sim::formatNumber(o.accuracy) : std::string()) +
         (o.method.empty() ? std::string() : " --method " + base::shellQuoted(o.method)) +
         (o.output_interval > 0 ? " --output-interval " + sim::formatNumber(o.output_interval)
                                : std::string());
}

// --alpha-range MIN,MAX (and the other ranges): within [lowest, highest], MIN <= MAX.
std::pair<double, double> parseRange(const std::string& option, const std::string& text,
                                     double lowest, double highest) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(option + " '" + text + "': " + why + " (expected MIN,MAX with " +
                                sim::formatNumber(lowest) +
                                " <= MIN <= MAX <= " + sim::formatNumber(highest) + ")");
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
  if (!(v[0] >= lowest && v[1] <= highest && v[0] <= v[1])) fail("out of range or MIN > MAX");
  return {v[0], v[1]};
}

std::string unitOf(const std::string& key) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return e && *e->unit ? std::string(" ") + e->unit : "";
}

bool perJoint(const std::string& key) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return e && e->per_joint;
}

// "joint 2" or "joints 2, 3" ("joints 2 (shoulder_pan_joint), 3 (...)" when they have names):
// the joints a per-joint metric counts over.
std::string jointList(const std::vector<bool>& counted, const model::ManipulatorParameters& p) {
  std::vector<int> joints;
  for (std::size_t k = 0; k < counted.size(); ++k)
    if (counted[k]) joints.push_back(static_cast<int>(k));
  return (joints.size() == 1 ? "joint " : "joints ") +
         base::joined(joints, ", ", [&](int k) { return model::jointCell(p, k); });
}

// "KPN = 0.5, KDN = 0.5, alpha = 2: iae = 1.2 rad s, peak_torque = 8 N m" (every number in
// its shortest form that reads back exactly).
std::string pointLine(const std::vector<tune::TuneVariable>& v, const std::vector<double>& x,
                      const std::optional<sim::RunMetrics>& m, const TuneCriteria& c) {
  std::vector<std::string> gains;
  for (std::size_t k = 0; k < v.size(); ++k)
    gains.push_back(v[k].name + " = " + sim::formatNumber(x[k]));
  const std::string point = base::joined(gains, ", ");
  if (!m) return point + ": the run failed";
  const std::optional<double> f = objectiveValue(*m, c.objective, c.objective_joints);
  std::vector<std::string> values = {c.objective + " = " +
                                     (f ? sim::formatNumber(*f) + unitOf(c.objective) : "none")};
  for (std::size_t i = 0; i < c.limits.size(); ++i) {
    const MetricLimit& l = c.limits[i];
    const std::optional<double> v = limitedValue(*m, l, c.limit_joints[i]);
    values.push_back(l.key + " = " + (v ? sim::formatNumber(*v) + unitOf(l.key) : "none") + " (" +
                     (!v                        ? "violated"
                      : limitExcess(*v, l) <= 0 ? "holds"
                                                : "violated") +
                     ")");
  }
  return point + ": " + base::joined(values, ", ");
}

// The tuner's settings from the options, each one checked.
tune::FixedGainTuning tuningOf(const TuneOptions& o) {
  tune::FixedGainTuning t;
  t.objective = o.objective;
  for (const auto& l : o.limits) t.limits.push_back(tune::parseLimit(l));
  t.controller = tune::tunableController(o.controller);
  using control::ControllerKind;
  const auto only = [&](const std::string& option, const std::string& given,
                        std::initializer_list<ControllerKind> kinds) {
    if (given.empty() || std::find(kinds.begin(), kinds.end(), t.controller) != kinds.end()) return;
    throw std::invalid_argument(option + ": " + o.controller + " has no such variable (it is " +
                                base::joined(std::vector<ControllerKind>(kinds), " and ",
                                             [](ControllerKind k) { return control::nameOf(k); }) +
                                "'s)");
  };
  only("--alpha-range", o.alpha_range, {ControllerKind::Smpid, ControllerKind::Pid});
  only("--omega-range", o.omega_range, {ControllerKind::Ctc});
  only("--scale-range", o.scale_range, {ControllerKind::Fsmpid, ControllerKind::FsmpidLiteral});
  if (!o.alpha_range.empty()) t.alpha_range = parseRange("--alpha-range", o.alpha_range, 1e-3, 1e3);
  if (!o.omega_range.empty()) t.omega_range = parseRange("--omega-range", o.omega_range, 1e-3, 1e4);
  if (!o.scale_range.empty()) t.scale_range = parseRange("--scale-range", o.scale_range, 1e-3, 1e3);
  t.per_joint = o.per_joint;
  t.evaluations = o.evaluations;
  t.polish_share = o.polish_share;
  t.seed = o.seed;
  t.duration = o.duration;
  t.accuracy = o.accuracy;
  t.output_interval = o.output_interval;
  if (!o.method.empty()) {
    sim::IntegratorMethod m;
    if (!sim::parseIntegratorMethod(o.method, m))
      throw std::invalid_argument("--method: must be one of " + sim::integratorMethodNames() +
                                  " (got '" + o.method + "')");
    t.method = m;
  }
  t.max_wall = o.max_wall;
  tune::checkTunableMetric(o.objective, "--objective");
  return t;
}

// "peak_torque<=8 (the worst of joints 2, 3), ...": the limits as the search counts them.
std::string limitsText(const TuneCriteria& c, const model::ManipulatorParameters& p) {
  std::vector<std::string> limits;
  for (std::size_t i = 0; i < c.limits.size(); ++i)
    limits.push_back(c.limits[i].text() +
                     (perJoint(c.limits[i].key)
                          ? " (the worst of " + jointList(c.limit_joints[i], p) + ")"
                          : ""));
  return base::joined(limits, ", ");
}

// "; settled at 3.2 s": a point's verdict after its metrics ("" when it was not run again).
std::string verdictPart(const std::optional<sim::RunVerdict>& v) {
  return v ? "; " + sim::verdictSummary(*v) : "";
}

// What the search judged and found: its criteria, its horizon where not the scenario's, the
// centre of the ranges, the scenario's own gains, the tuned ones and the evaluations made.
std::string outcomeText(const TuneOptions& o, const std::string& label,
                        const scenario::Scenario& sc, const tune::FixedGainOutcome& out) {
  const tune::TuneResult& r = out.search;
  const TuneCriteria& c = out.criteria;
  const std::vector<double>& centre = out.centre;
  const std::vector<double>& own = out.own;
  std::ostringstream text;
  text << label << ": objective " << o.objective
       << (perJoint(o.objective) ? " (summed over " + jointList(c.objective_joints, sc.system) + ")"
                                 : "");
  if (!c.limits.empty()) text << ", limits " << limitsText(c, sc.system);
  if (out.judged.run.duration != sc.run.duration ||
      out.judged.run.integrator.accuracy != sc.run.integrator.accuracy ||
      out.judged.run.integrator.method != sc.run.integrator.method ||
      out.judged.run.output_interval != sc.run.output_interval)
    text << "; judged on the first " << sim::formatNumber(out.judged.run.duration)
         << " s at accuracy " << sim::formatNumber(out.judged.run.integrator.accuracy) << " ("
         << sim::toString(out.judged.run.integrator.method) << "), rows every "
         << sim::formatNumber(out.judged.run.output_interval) << " s";
  text << "\n  centre: " << pointLine(out.variables, centre, out.centre_metrics, c)
       << verdictPart(out.centre_verdict) << "\n";
  if (own != centre)
    text << "  scenario's: " << pointLine(out.variables, own, out.own_metrics, c)
         << verdictPart(out.own_verdict) << "\n";
  text << "  tuned:  " << pointLine(out.variables, r.x, out.tuned_metrics, c)
       << verdictPart(out.tuned_verdict) << "\n";
  text << "  evaluations: " << r.evaluations << " (" << r.global_evaluations << " global, "
       << r.polish_evaluations << " polish), " << r.failed_evaluations
       << " failed or undefined; seed " << o.seed << "\n";
  return text.str();
}

// The tuned scenario's description: the command that tuned it, as one could paste it (each
// value one shell word), then the scenario's own description.
std::string tunedDescription(const TuneOptions& o, const scenario::Scenario& sc,
                             const std::vector<MetricLimit>& limits) {
  auto word = [](const std::string& v) { return " " + base::shellQuoted(v); };
  std::string limits_text;
  for (const auto& l : limits) limits_text += " --limit" + word(l.text());
  return "The gains of spacearm tune" + word(sc.name) + " --controller" + word(o.controller) +
         " --objective" + word(o.objective) + limits_text +
         (o.alpha_range.empty() ? "" : " --alpha-range" + word(o.alpha_range)) +
         (o.omega_range.empty() ? "" : " --omega-range" + word(o.omega_range)) +
         (o.scale_range.empty() ? "" : " --scale-range" + word(o.scale_range)) +
         (o.per_joint ? " --per-joint" : "") + horizonOptions(o) + " --evaluations " +
         std::to_string(o.evaluations) +
         (o.polish_share != 0.25 ? " --polish-share " + sim::formatNumber(o.polish_share) : "") +
         " --seed " + std::to_string(o.seed) +
         (sc.description.empty() ? "" : ". " + sc.description);
}

// The best gains are what the user takes away: say so when their run does not settle.
void warnUnsettled(const tune::FixedGainOutcome& out) {
  if (!out.tuned_verdict || out.tuned_verdict->verdict == sim::Verdict::Settled) return;
  const sim::RunVerdict& v = *out.tuned_verdict;
  std::cerr << "spacearm: tune: warning: the tuned gains' run is " << sim::verdictSummary(v)
            << (v.reasons.empty() ? "" : " (" + base::joined(v.reasons, "; ") + ")")
            << ": the objective ranks them best, but they do not settle\n";
}

int tuneGains(const TuneOptions& o) {
  // Everything is checked before the first run.
  const tune::FixedGainTuning t = tuningOf(o);
  const scenario::Scenario sc = scenarioByWord(o.scenario);
  tune::checkedCriteria(sc, t);
  const std::filesystem::path file =
      outputFile(o.out, "tuned-" + sc.name + "-" + o.controller + ".toml");

  ProgressLine progress;
  const std::string label = sc.name + " / " + o.controller;
  const tune::FixedGainOutcome out = tune::tuneFixedGains(sc, t, [&](int made) {
    progress(label,
             "evaluation " + std::to_string(made) + " of at most " + std::to_string(o.evaluations));
  });
  progress.done();
  const std::string text = outcomeText(o, label, sc, out);
  warnUnsettled(out);
  if (!out.search.feasible) {
    std::cout << text;
    std::cerr << "spacearm: tune: no point within the limits in " << out.search.evaluations
              << " evaluations (the tuned line is the least violating); nothing written\n";
    return 1;
  }
  scenario::Scenario tuned = out.tuned;
  tuned.run.max_wall_seconds = o.max_wall;
  tuned.description = tunedDescription(o, sc, out.criteria.limits);
  writeOutputFile(file, scenario::resolvedScenarioToml(tuned));
  std::cout << text << "  -> " << file.string() << "\n";
  return 0;
}

}  // namespace

Action addTuneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tune",
      "Tune a law's constants (smpid's and pid's K'_p, K'_d, alpha; ctc's w; the scales of "
      "fsmpid's gain ranges), for all joints or each: NLopt's ISRES, then COBYLA from its best "
      "point, seeded; write the tuned scenario");
  auto o = std::make_shared<TuneOptions>();
  cmd->add_option("scenario", o->scenario, "A scenario file, or an embedded case by name")
      ->required();
  cmd->add_option("--controller", o->controller,
                  "smpid (default), pid, ctc, fsmpid or fsmpid-literal");
  cmd->add_flag("--per-joint", o->per_joint,
                "One value of each variable per joint (default: one for every joint)");
  cmd->add_option("--objective", o->objective,
                  "The metric to minimise (default iae; per-joint metrics summed over the joints)");
  cmd->add_option("--limit", o->limits,
                  "KEY<=X or KEY>=X on a metric (per-joint metrics: the worst joint); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--evaluations", o->evaluations,
                  "Runs in all, global search and polish (default " +
                      std::to_string(kDefaultEvaluations) + ")")
      ->check(CLI::Range(2, kMaxEvaluations));
  cmd->add_option("--polish-share", o->polish_share,
                  "The share of the evaluations left for the local polish, 0 to 0.95 (default "
                  "0.25; small budgets do better with about half)")
      ->check(CLI::Range(0.0, 0.95));
  cmd->add_option("--seed", o->seed, "The global search's seed (default 1)");
  cmd->add_option("--alpha-range", o->alpha_range,
                  "MIN,MAX of alpha (default: the fuzzy scheduler's alpha levels, 1 to 3)");
  cmd->add_option("--omega-range", o->omega_range,
                  "MIN,MAX of ctc's w, rad/s (default: the scenario's w / 10 to x 10)");
  cmd->add_option("--scale-range", o->scale_range,
                  "MIN,MAX of the factors on fsmpid's K_P and K_D ranges (default 0.1,10)");
  cmd->add_option("--out", o->out,
                  "The tuned scenario (default tuned-<case>-<controller>.toml here)");
  cmd->add_option("--duration", o->duration,
                  "Judge each point on the scenario's first T seconds (default: all of it); the "
                  "tuned scenario keeps its own duration")
      ->check(CLI::Range(1e-3, 1e7));
  cmd->add_option("--accuracy", o->accuracy,
                  "Judge each point at this integrator accuracy (default: the scenario's); the "
                  "tuned scenario keeps its own")
      ->check(CLI::Range(1e-14, 1e-2));
  cmd->add_option("--method", o->method,
                  "Judge each point with this integrator: " + sim::integratorMethodNames() +
                      " (default: the scenario's); the tuned scenario keeps its own");
  cmd->add_option("--output-interval", o->output_interval,
                  "Judge each point with trace rows this many seconds apart (default: the "
                  "scenario's; the metrics come from every integrator step and these rows); the "
                  "tuned scenario keeps its own")
      ->check(CLI::Range(1e-6, 1e6));
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return tuneGains(*o); };
}

}  // namespace spacearm::cli
