// The study's runs: which cases are tuned, over which horizon, under which limit.
#include "study/RobustnessStudy.h"

#include <algorithm>

#include "scenario/EmbeddedScenarios.h"
#include "sweep/SweepMeta.h"
#include "sweep/SweepRun.h"

namespace spacearm::study {

double judgedDuration(const scenario::Scenario& sc, double tail) {
  double last = 0;
  for (const auto& r : sc.references)
    for (const auto& e : r.motions())
      if (e.time < sc.run.duration) last = std::max(last, e.end());
  for (const double t : sc.disturbances.switchTimes())
    if (t < sc.run.duration) last = std::max(last, t);
  return std::min(sc.run.duration, last + tail);
}

bool tunedCase(const scenario::Scenario& sc) {
  const auto has = [&](control::ControllerKind c) {
    return std::find(sc.controllers.begin(), sc.controllers.end(), c) != sc.controllers.end();
  };
  bool edge = false;
  for (const auto& r : sc.references) edge = edge || !r.motions().empty();
  return has(control::ControllerKind::Fsmpid) && has(control::ControllerKind::Smpid) &&
         !sc.estimate && edge;
}

tune::FixedGainTuning caseTuning(const scenario::Scenario& sc, const RobustnessSettings& s,
                                 double fsmpid_peak) {
  tune::FixedGainTuning t;
  t.controller = control::ControllerKind::Smpid;
  t.objective = "iae";
  t.limits = {tune::MetricLimit{"peak_torque", true, fsmpid_peak}};
  t.evaluations = s.tune_evaluations;
  // Half the budget for the polish: on so few runs the global search only finds the region (on
  // paper-step, 10 s judged, IAE 0.569 in 16 runs against 0.706 with a quarter; 0.552 in 64).
  t.polish_share = 0.5;
  t.seed = s.tune_seed;
  t.duration = judgedDuration(sc, s.tune_tail);
  t.accuracy = s.tune_accuracy;
  // Implicit: smpid's closed loop is stiff (RK-Merson's steps are set by stability, about 50 per
  // second at any accuracy); CPodes takes a quarter of them for the same IAE to 1e-5.
  t.method = s.tune_method;
  // Rows 0.2 s apart, where the cases' own are 0.02 s: the metrics come from every step and the
  // rows, and the steps are closer than 0.2 s where anything happens (IAE of smpid and pid on
  // the three cases within 2e-5 relative, peak torque equal, at 0.92 of the default report's
  // CPU; docs/robustness.md).
  t.output_interval = s.tune_output_interval;
  t.max_wall = sc.run.max_wall_seconds;
  // The report reruns the tuned gains on the whole case; the judged reruns would be spent twice.
  t.rerun_points = false;
  return t;
}

CaseTuning runCaseTuning(const scenario::Scenario& sc, const RobustnessSettings& s,
                         double fsmpid_peak) {
  CaseTuning out;
  out.case_name = sc.name;
  out.tuning = caseTuning(sc, s, fsmpid_peak);
  out.judged_duration = out.tuning.duration;
  try {
    const tune::FixedGainOutcome o = tune::tuneFixedGains(sc, out.tuning);
    out.search = o.search;
    out.centre = o.centre;
    out.tuned = o.tuned;
    const scenario::ControllerRun run =
        scenario::runController(out.tuned, control::ControllerKind::Smpid);
    if (run.result.ok && run.metrics)
      out.tuned_metrics = run.metrics;
    else
      out.failure = "the tuned gains' run of the case failed: " + run.result.failure;
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  return out;
}

sweep::SweepData sweepFrame(const scenario::Scenario& sc, const scenario::SweepSettings& s) {
  sweep::SweepData data;
  std::string text;
  const std::string embedded = "embedded:";
  if (sc.source.rfind(embedded, 0) == 0)
    for (const auto& e : scenario::embeddedScenarios())
      if (e.name == sc.source.substr(embedded.size())) text = e.text;
  data.meta = sweep::sweepMeta(sc, text, s, sweep::sweptControllers(sc), "all");
  data.columns = sweep::sweepColumns(sc, s);
  return data;
}

}  // namespace spacearm::study
