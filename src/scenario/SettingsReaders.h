// Readers of a scenario's settings: the run and its integrator, the report, the sweep. Each
// throws ScenarioError, located.
#pragma once

#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// duration, output_interval and [integrator], at the top of the file.
void readRun(const LocatedTable& top, sim::RunSettings& run);

// [report], after the controllers are read (figures_for names some of them).
void readReportSettings(const LocatedTable& t, Scenario& sc);

// [sweep].
SweepSettings readSweepSettings(const LocatedTable& t);

}  // namespace spacearm::scenario
