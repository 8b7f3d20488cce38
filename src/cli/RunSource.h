// The one run `figure` and `frame` draw: a scenario run here, or a run folder already written.
#pragma once

#include <string>

#include "scenario/Scenario.h"
#include "sim/Trace.h"

namespace spacearm::cli {

struct SourcedRun {
  scenario::Scenario scenario;  // as resolved (from a folder: its scenario.toml)
  std::string controller;       // "fsmpid", ..., "open-loop"
  sim::Trace trace;             // at the output instants, as trace.csv holds it
  bool ok = true;
  std::string failure;  // why the run stopped early, when !ok
  std::string where;    // the run folder read, or "" when run here
};

// `source` is, in this order: a folder holding trace.csv (a run of `run` or `report`; read, not
// rerun), a case folder holding <controller>/trace.csv (the controller: `controller`, else
// fsmpid when there, else the scenario's first that is there), a scenario file, or an embedded
// case name. A run folder's scenario is the scenario.toml beside it (in the folder or its
// parent). A scenario is run for `controller` (any law, added to its list when not there; default:
// fsmpid when listed, else its first). Throws ScenarioError / std::runtime_error naming the path.
SourcedRun sourceRun(const std::string& source, const std::string& controller, double max_wall);

// The scenario a source word that is no folder names: a scenario file, or an embedded case name.
scenario::Scenario sourceScenario(const std::string& source);

// A scenario run for `controller`, as sourceRun runs the scenario it finds.
SourcedRun runScenario(scenario::Scenario scenario, const std::string& controller, double max_wall);

}  // namespace spacearm::cli
