// The [[disturbance]] tables: torques on joints and external wrenches on the end effector or the
// base, each a step or a sinusoid between a start and an end.
#pragma once

#include "model/ManipulatorParameters.h"
#include "plant/PlantKind.h"
#include "scenario/LocatedToml.h"
#include "sim/Disturbance.h"

namespace spacearm::scenario {

// Every [[disturbance]] of the system `p`: a joint's (`joint`) or a wrench (`on = "end-effector"`
// or `"base"`), any number of each; a wrench only on the free-floating plant (the DEM's pivot is
// the centre of mass an external force moves). Throws ScenarioError, located.
sim::Disturbances readDisturbances(const LocatedTable& top, const model::ManipulatorParameters& p,
                                   plant::PlantKind plant);

}  // namespace spacearm::scenario
