// Readers of what controls the runs: the scenario's controllers and their [control] table.
// Each throws ScenarioError, located.
#pragma once

#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// `controllers`: known kinds (or "open-loop"), each once; without the key, the open-loop run.
void readControllers(const LocatedTable& top, Scenario& sc);

// [control], after the run and the controllers are read: a sub-table that none of them reads
// is a warning in `sc.warnings`.
void readControl(const LocatedTable& t, Scenario& sc);

}  // namespace spacearm::scenario
