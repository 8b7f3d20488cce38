// Readers of a scenario's settings: the run and its integrator, the report, the sweep. Each
// throws ScenarioError, located.
#pragma once

#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// duration, output_interval and [integrator], at the top of the file.
void readRun(const LocatedTable& top, sim::RunSettings& run);

// The accuracy a closed loop gets when its file gives neither method nor accuracy (CPodes
// continuous, RK-Merson sampled).
constexpr double kClosedLoopAccuracy = 1e-10;

// The integrator the runs get when [integrator] gives neither method nor accuracy, and cpodes
// replaced under sampled control (with a warning); after the controllers and [control] are read.
void chooseIntegrator(const LocatedTable& top, Scenario& sc);

// [report], after the controllers are read (figures_for names some of them).
void readReportSettings(const LocatedTable& t, Scenario& sc);

// [sweep].
SweepSettings readSweepSettings(const LocatedTable& t);

}  // namespace spacearm::scenario
