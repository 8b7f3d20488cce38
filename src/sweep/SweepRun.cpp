// A sweep's run: draw, simulate, flatten the metrics.
#include "sweep/SweepRun.h"

#include <chrono>
#include <stdexcept>

#include "model/JointNumbering.h"
#include "scenario/ScenarioRun.h"
#include "sim/MetricCatalog.h"
#include "sweep/PlantDraws.h"

namespace spacearm::sweep {

namespace {

const model::ManipulatorParameters& controllerModel(const scenario::Scenario& sc) {
  return sc.estimate ? *sc.estimate : sc.system;
}

}  // namespace

std::vector<std::string> sweptControllers(const scenario::Scenario& sc) {
  std::vector<std::string> out;
  for (const control::ControllerKind c : sc.controllers)
    if (!control::traitsOf(c).open_loop) out.push_back(control::nameOf(c));
  return out;
}

SweepColumns sweepColumns(const scenario::Scenario& sc, const scenario::SweepSettings& s) {
  SweepColumns c;
  c.draws = drawColumns(controllerModel(sc).bodies.size(), s.parameters);
  const int joints = sc.system.armLinkCount();
  for (const auto& e : sim::metricCatalog()) {
    if (e.per_joint)
      for (int j = 0; j < joints; ++j)
        c.metrics.push_back(std::string(e.key) + "_" + model::jointLabel(j));
    else
      c.metrics.push_back(e.key);
  }
  return c;
}

scenario::Scenario drawnScenario(const scenario::Scenario& sc, const scenario::SweepSettings& s,
                                 long k) {
  scenario::Scenario d = sc;
  const model::ManipulatorParameters& model = controllerModel(sc);
  d.estimate = model;
  d.system = drawnPlant(model, drawFactors(runSeed(s.seed, k), model.bodies.size(), s.spread, s.distribution),
                        s.parameters);
  return d;
}

RunRow runSweepRun(const scenario::Scenario& sc, const scenario::SweepSettings& s,
                   const SweepColumns& columns, const std::string& controller, long k,
                   double max_wall, scenario::ControllerRun* run_out) {
  RunRow row;
  row.run = k;
  row.controller = controller;
  row.seed = runSeed(s.seed, k);
  scenario::Scenario d = drawnScenario(sc, s, k);
  d.run.max_wall_seconds = max_wall;
  row.draws = drawValues(d.system, s.parameters);
  const auto start = std::chrono::steady_clock::now();
  // The name is one of sweptControllers(sc) (the sweep's files carry names).
  const scenario::ControllerRun run =
      scenario::runController(d, control::controllerKindNamed(controller).value());
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.ok = run.result.ok && run.metrics.has_value();
  row.steps = run.result.steps;
  if (!run.result.ok)
    row.reason = run.result.failure;
  else if (!run.metrics)
    row.reason = "the run gave no metrics (fewer than two samples)";
  // The metrics' keys come from the catalogue: "iae_2" is key "iae" of joint 2.
  const int joints = sc.system.armLinkCount();
  row.metrics.assign(columns.metrics.size(), std::nullopt);
  if (row.ok) {
    std::size_t i = 0;
    for (const auto& e : sim::metricCatalog()) {
      if (e.per_joint)
        for (int j = 0; j < joints; ++j)
          row.metrics[i++] = sim::jointMetricValue(run.metrics->joints[j], e.key);
      else
        row.metrics[i++] = sim::runMetricValue(*run.metrics, e.key);
    }
  }
  if (run_out) *run_out = run;
  return row;
}

std::vector<long> shardRuns(long runs, long index, long count) {
  std::vector<long> out;
  for (long k = index - 1; k < runs; k += count) out.push_back(k);
  return out;
}

}  // namespace spacearm::sweep
