// One run of a sweep: the scenario with run k's drawn plant, simulated for one controller, as a
// row of the runs table.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "scenario/SweepSettings.h"

namespace spacearm::sweep {

// The columns of a sweep's runs table beyond the fixed ones (run, controller, seed, ...).
struct SweepColumns {
  std::vector<std::string> draws;  // drawColumns
  std::vector<std::string>
      metrics;  // metric keys, per joint as "iae_2", "iae_3", ..., then per run
};

struct RunRow {
  long run = 0;
  std::string controller;
  std::uint64_t seed = 0;  // run k's own seed (runSeed)
  std::vector<double> draws;
  std::vector<std::optional<double>> metrics;  // none: not applicable, or the run failed
  bool ok = true;
  std::string reason;  // why it failed ("" when ok)
  long steps = 0;      // integrator steps taken (to the end, or to where it stopped)
  double wall_s = 0;   // wall time of the run: not reproducible, left out of every comparison
};

// The controllers a sweep runs: the scenario's closed-loop ones (open loop has no metrics).
std::vector<std::string> sweptControllers(const scenario::Scenario& sc);

SweepColumns sweepColumns(const scenario::Scenario& sc, const scenario::SweepSettings& s);

// The scenario whose plant is run k's: its bodies drawn around the controller's model (the
// scenario's [estimate], else its system), which the controller keeps as its own model.
scenario::Scenario drawnScenario(const scenario::Scenario& sc, const scenario::SweepSettings& s,
                                 long k);

// Run k for `controller`, its metrics flattened into `columns.metrics`' order. Never throws: a
// run that fails is a row with ok = false and its reason. `run`, when given, receives the run
// itself (its trace, for writing it out).
RunRow runSweepRun(const scenario::Scenario& sc, const scenario::SweepSettings& s,
                   const SweepColumns& columns, const std::string& controller, long k,
                   double max_wall, scenario::ControllerRun* run = nullptr);

// The indices of the runs of shard `index` (1-based) of `count`: k with k % count == index - 1.
std::vector<long> shardRuns(long runs, long index, long count);

}  // namespace spacearm::sweep
