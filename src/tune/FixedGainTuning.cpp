// The tuning of a scenario's fixed gains: the box from the law's variables, each point a run.
#include "tune/FixedGainTuning.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenario/ScenarioRun.h"

namespace spacearm::tune {

namespace {

// Search coordinates: a logarithmic variable's logarithm, the others as they are.
std::vector<double> toSearch(const std::vector<TuneVariable>& v, std::vector<double> x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].logarithmic) x[i] = std::log(x[i]);
  return x;
}

std::vector<double> toValues(const std::vector<TuneVariable>& v, std::vector<double> x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    // At a bound, the bound itself: exp(log(10)) is 10 and a rounding over.
    if (v[i].logarithmic)
      x[i] = x[i] <= std::log(v[i].lower) + 1e-12   ? v[i].lower
             : x[i] >= std::log(v[i].upper) - 1e-12 ? v[i].upper
                                                    : std::exp(x[i]);
  return x;
}

// One point's run and what the tuner needs of it; `metrics` and `verdict` receive the run's.
Evaluation evaluateGains(scenario::Scenario sc, const TuneSpaceSettings& space,
                         const std::vector<double>& x, const TuneCriteria& c,
                         std::optional<sim::RunMetrics>* metrics = nullptr,
                         std::optional<sim::RunVerdict>* verdict = nullptr) {
  applyPoint(sc, space, x);
  const scenario::ControllerRun run = scenario::runController(sc, space.controller);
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

control::ControllerKind tunableController(const std::string& name) {
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(name);
  if (!kind || !isTunable(*kind))
    throw std::invalid_argument("--controller: '" + name +
                                "' has nothing tune searches (tune takes " + tunableList() + ")");
  return *kind;
}

TuneSpaceSettings spaceOf(const FixedGainTuning& t) {
  TuneSpaceSettings s;
  s.controller = t.controller;
  s.per_joint = t.per_joint;
  s.alpha_range = t.alpha_range;
  s.omega_range = t.omega_range;
  s.scale_range = t.scale_range;
  return s;
}

control::FixedGainParameters& lawGains(scenario::Scenario& sc, control::ControllerKind controller) {
  return controller == control::ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
}

const control::FixedGainParameters& lawGains(const scenario::Scenario& sc,
                                             control::ControllerKind controller) {
  return controller == control::ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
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

  const TuneSpaceSettings space = spaceOf(t);
  const std::vector<TuneVariable>& v = out.variables = tuneVariables(sc, space);
  TuneProblem p;
  for (const TuneVariable& var : v) {
    p.lower.push_back(var.logarithmic ? std::log(var.lower) : var.lower);
    p.upper.push_back(var.logarithmic ? std::log(var.upper) : var.upper);
  }
  // From the scenario's own gains: the tuned ones are never worse by the tuner's order.
  out.own = ownPoint(sc, space);
  p.start = toSearch(v, out.own);
  p.constraint_count = t.limits.size();
  p.evaluations = t.evaluations;
  p.polish_share = t.polish_share;
  p.seed = t.seed;
  int made = 0;
  p.evaluate = [&](const std::vector<double>& x) {
    if (progress) progress(++made);
    return evaluateGains(judged, space, toValues(v, x), out.criteria);
  };
  out.search = tune(p);
  out.search.x = toValues(v, out.search.x);

  // The centre of the box (the geometric mean for a logarithmic variable), for comparison
  // (outside the budget).
  out.centre.resize(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    out.centre[k] =
        v[k].logarithmic ? std::sqrt(v[k].lower * v[k].upper) : (v[k].lower + v[k].upper) / 2;
  if (t.rerun_points) {
    evaluateGains(judged, space, out.centre, out.criteria, &out.centre_metrics,
                  &out.centre_verdict);
    evaluateGains(judged, space, out.search.x, out.criteria, &out.tuned_metrics,
                  &out.tuned_verdict);
    // The scenario's own gains too, when they are not the centre (pid's defaults are not).
    if (out.own != out.centre)
      evaluateGains(judged, space, out.own, out.criteria, &out.own_metrics, &out.own_verdict);
  }

  out.tuned = tunedScenario(sc, t, out.search.x);
  return out;
}

scenario::Scenario tunedScenario(const scenario::Scenario& sc, const FixedGainTuning& t,
                                 const std::vector<double>& x) {
  scenario::Scenario tuned = sc;
  tuned.controllers = {t.controller};
  tuned.report.figures_for.reset();
  applyPoint(tuned, spaceOf(t), x);
  return tuned;
}

}  // namespace spacearm::tune
