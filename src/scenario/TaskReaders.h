// The [[task]] of a scenario: the end effector's target, path and time law, checked against the
// arm.
#pragma once

#include <optional>

#include "control/EndEffectorTask.h"
#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"

namespace spacearm::scenario {

// The scenario's [[task]] (at most one), read after the system, the initial state and the
// controllers; nullopt when it has none. Errors (ScenarioError, located): an arm with no joints,
// no gjm-rmrc among the controllers, a target (or a point of the arc) farther from the shoulder
// at the initial pose than the arm's reach (the sum of its links' joint-to-joint lengths and the
// last one's to the end effector), rns on an arm with fewer than the task's dimension + 3
// joints. A peak path speed above what the joints' velocity limits allow is a warning in
// sc.warnings.
std::optional<control::EndEffectorTask> readTask(const LocatedTable& top, Scenario& sc);

// The arm's reach from its first joint, m: sum over the links of |L_i + R_i|.
double armReach(const model::ManipulatorParameters& p);

// The largest end-effector speed the joints' velocity limits allow, m/s (an upper bound: each
// joint's limit times the reach beyond it); nullopt unless every joint has a velocity limit.
std::optional<double> jointSpeedBound(const model::ManipulatorParameters& p);

}  // namespace spacearm::scenario
