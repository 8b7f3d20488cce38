// From a scenario to a finished run.
#include "scenario/ScenarioRun.h"

#include <memory>

namespace spacearm::scenario {

sim::RunResult runScenario(const Scenario& sc) {
  auto drive = std::make_shared<sim::OpenLoopDrive>(sc.torques);
  const plant::Plant plant(sc.plant, sc.system, drive);
  return sim::simulate(plant, sc.initial, sc.run);
}

}  // namespace spacearm::scenario
