// Readers of the tables that say what is simulated: the system, the controller's model of it,
// and its initial state. Each throws ScenarioError, located.
#pragma once

#include <optional>

#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// [system]: the base and the arm links as [[system.body]], or a URDF file (kept in `urdf`).
model::ManipulatorParameters readSystem(const LocatedTable& sys,
                                        std::optional<Scenario::SourceFile>& urdf);

// [estimate]: the controller's model of the system `p`, its URDF file (if any) kept in `urdf`.
model::ManipulatorParameters readEstimate(const LocatedTable& t,
                                          const model::ManipulatorParameters& p,
                                          std::optional<Scenario::SourceFile>& urdf);

// [initial]: the state of a system of `n` active joints at time 0.
void readInitial(const LocatedTable& init, int n, plant::InitialConditions& ic);

}  // namespace spacearm::scenario
