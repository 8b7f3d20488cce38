// Readers of the inputs given per active joint (joint 2 is the first arm joint). Each throws
// ScenarioError, located.
#pragma once

#include <vector>

#include "control/Reference.h"
#include "scenario/LocatedToml.h"
#include "sim/TorqueProfile.h"

namespace spacearm::scenario {

// [[torque]] of a system of `n` active joints: each joint at most once, the others zero.
std::vector<sim::TorqueProfile> readTorques(const LocatedTable& top, int n);

// [[reference]]: each joint at most once, the others a step to 0 at time 0.
std::vector<control::Reference> readReferences(const LocatedTable& top, int n);

// [[disturbance]]: any number of torque steps per joint.
std::vector<std::vector<sim::TorqueStep>> readDisturbances(const LocatedTable& top, int n);

}  // namespace spacearm::scenario
