// Readers of a joint's actuator and stop limits: [control] torque_limit and saturate, and the
// effort, lower, upper and velocity keys of an arm link's [[system.body]]. Each throws
// ScenarioError, located.
#pragma once

#include "model/ManipulatorParameters.h"
#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// The limits of the joint into the arm link `b` (its effort, lower, upper and velocity keys).
model::JointLimits readJointLimits(const LocatedTable& b);

// [control] torque_limit (one number for every joint, a list of one per joint, or a table by
// joint number or name, `{ 2 = 50, elbow = 20 }`) and saturate, into sc.torque_limits and
// sc.saturate; after the system is read.
void readTorqueLimits(const LocatedTable& control, Scenario& sc);

}  // namespace spacearm::scenario
