// Runs a scenario: builds its plant and drive, simulates, and returns the trace.
#pragma once

#include "scenario/Scenario.h"
#include "sim/Simulation.h"

namespace spacearm::scenario {

sim::RunResult runScenario(const Scenario& sc);

}  // namespace spacearm::scenario
