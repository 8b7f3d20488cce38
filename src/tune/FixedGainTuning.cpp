// The tuning of a scenario's fixed gains: the box from its gain ranges, each point a run.
#include "tune/FixedGainTuning.h"

#include <algorithm>
#include <stdexcept>

#include "scenario/ScenarioRun.h"

namespace spacearm::tune {

namespace {

// The box: K'_p and K'_d over [0, 1], held at the scenario's value when their gain range is a
// single value (they then change nothing); alpha over the fuzzy scheduler's alpha levels, or
// the range asked for.
void gainBox(const scenario::Scenario& sc, const FixedGainTuning& t, std::vector<double>& lower,
             std::vector<double>& upper) {
  const control::FixedGainParameters& g = lawGains(sc, t.controller);
  lower = {0, 0, 0};
  upper = {1, 1, 0};
  if (g.ranges.KP_min == g.ranges.KP_max) lower[0] = upper[0] = g.normalized.KPN;
  if (g.ranges.KD_min == g.ranges.KD_max) lower[1] = upper[1] = g.normalized.KDN;
  if (t.alpha_range) {
    lower[2] = t.alpha_range->first;
    upper[2] = t.alpha_range->second;
  } else {
    const auto& levels = sc.control.fuzzy.alpha_levels;
    lower[2] = *std::min_element(levels.begin(), levels.end());
    upper[2] = *std::max_element(levels.begin(), levels.end());
  }
}

// One point's run and what the tuner needs of it; `metrics` and `verdict` receive the run's.
Evaluation evaluateGains(scenario::Scenario sc, control::ControllerKind controller,
                         const std::vector<double>& x, const TuneCriteria& c,
                         std::optional<sim::RunMetrics>* metrics = nullptr,
                         std::optional<sim::RunVerdict>* verdict = nullptr) {
  setGains(sc, controller, x);
  const scenario::ControllerRun run = scenario::runController(sc, controller);
  if (metrics) *metrics = run.metrics;
  if (verdict) *verdict = run.verdict;
  Evaluation e;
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

}  // namespace

// "tune takes smpid or pid": the kinds whose traits say their gains can be tuned.
std::string tunableList() {
  std::vector<control::ControllerKind> kinds;
  for (control::ControllerKind k : control::allControllerKinds())
    if (control::traitsOf(k).tunable_gains) kinds.push_back(k);
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += (i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + control::nameOf(kinds[i]);
  return out;
}

control::ControllerKind tunableController(const std::string& name) {
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(name);
  if (!kind || !control::traitsOf(*kind).tunable_gains)
    throw std::invalid_argument("--controller: '" + name +
                                "' has no fixed gains to tune (tune takes " + tunableList() + ")");
  return *kind;
}

control::FixedGainParameters& lawGains(scenario::Scenario& sc, control::ControllerKind controller) {
  return controller == control::ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
}

const control::FixedGainParameters& lawGains(const scenario::Scenario& sc,
                                             control::ControllerKind controller) {
  return controller == control::ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
}

void setGains(scenario::Scenario& sc, control::ControllerKind controller,
              const std::vector<double>& x) {
  // One K'_p, K'_d, alpha for every joint: per-joint ones the scenario gave are replaced (its
  // per-joint ranges and scale stay, so each joint keeps its own K_P, K_D span).
  control::FixedGainParameters& law = lawGains(sc, controller);
  law.joint_normalized.clear();
  control::NormalizedGains& g = law.normalized;
  g.KPN = x.at(0);
  g.KDN = x.at(1);
  g.alpha = x.at(2);
}

std::vector<double> gainsOf(const scenario::Scenario& sc, control::ControllerKind controller) {
  const control::NormalizedGains& g = lawGains(sc, controller).normalized;
  return {g.KPN, g.KDN, g.alpha};
}

TuneCriteria checkedCriteria(const scenario::Scenario& sc, const FixedGainTuning& t) {
  tunableController(control::nameOf(t.controller));
  checkTunableMetric(t.objective, "--objective");
  if (sc.controllers == std::vector<control::ControllerKind>{control::ControllerKind::OpenLoop})
    throw std::invalid_argument(sc.source +
                                ": is open loop (controllers = [\"open-loop\"]): no gains to tune");
  TuneCriteria c;
  c.objective = t.objective;
  c.limits = t.limits;
  c.objective_joints = countedJoints(sc, c.objective, "--objective");
  for (const auto& l : c.limits)
    c.limit_joints.push_back(countedJoints(sc, l.key, "--limit '" + l.text() + "'"));
  return c;
}

FixedGainOutcome tuneFixedGains(const scenario::Scenario& sc, const FixedGainTuning& t,
                                const std::function<void(int)>& progress) {
  FixedGainOutcome out;
  out.criteria = checkedCriteria(sc, t);
  scenario::Scenario& judged = out.judged;
  judged = sc;
  judged.controllers = {t.controller};
  // The report's figures are then this law's (a list naming others would not load).
  judged.report.figures_for.reset();
  judged.run.max_wall_seconds = t.max_wall;
  if (t.duration > 0) judged.run.duration = std::min(t.duration, judged.run.duration);
  if (t.accuracy > 0) judged.run.integrator.accuracy = t.accuracy;
  if (t.method) judged.run.integrator.method = *t.method;
  if (t.output_interval > 0) judged.run.output_interval = t.output_interval;
  if (judged.run.duration / judged.run.output_interval > 1e6)
    throw std::invalid_argument("--output-interval " +
                                sim::formatNumber(judged.run.output_interval) +
                                " s: more than a million rows over the judged " +
                                sim::formatNumber(judged.run.duration) + " s");

  TuneProblem p;
  gainBox(sc, t, p.lower, p.upper);
  // From the scenario's own gains: the tuned ones are never worse by the tuner's order.
  out.own = gainsOf(sc, t.controller);
  p.start = out.own;
  p.constraint_count = t.limits.size();
  p.evaluations = t.evaluations;
  p.polish_share = t.polish_share;
  p.seed = t.seed;
  int made = 0;
  p.evaluate = [&](const std::vector<double>& x) {
    if (progress) progress(++made);
    return evaluateGains(judged, t.controller, x, out.criteria);
  };
  out.search = tune(p);

  // The centre of the box, for comparison (outside the budget).
  out.centre.resize(3);
  for (int k = 0; k < 3; ++k) out.centre[k] = (p.lower[k] + p.upper[k]) / 2;
  if (t.rerun_points) {
    evaluateGains(judged, t.controller, out.centre, out.criteria, &out.centre_metrics,
                  &out.centre_verdict);
    evaluateGains(judged, t.controller, out.search.x, out.criteria, &out.tuned_metrics,
                  &out.tuned_verdict);
    // The scenario's own gains too, when they are not the centre (pid's defaults are not).
    if (out.own != out.centre)
      evaluateGains(judged, t.controller, out.own, out.criteria, &out.own_metrics,
                    &out.own_verdict);
  }

  out.tuned = sc;
  out.tuned.controllers = {t.controller};
  out.tuned.report.figures_for.reset();
  setGains(out.tuned, t.controller, out.search.x);
  return out;
}

}  // namespace spacearm::tune
