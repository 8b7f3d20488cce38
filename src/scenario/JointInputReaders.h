// Readers of the inputs given per active joint, each called by its number (joint 2 is the first
// arm joint) or its name. Each throws ScenarioError, located.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "control/Reference.h"
#include "model/ManipulatorParameters.h"
#include "scenario/LocatedToml.h"
#include "scenario/Scenario.h"
#include "sim/TorqueProfile.h"

namespace spacearm::scenario {

// [[torque]] of the system `p`: each joint at most once, the others zero.
std::vector<sim::TorqueProfile> readTorques(const LocatedTable& top,
                                            const model::ManipulatorParameters& p);

// [[reference]] of a system that starts at angles `q0` (empty: zeros): each joint at most once;
// a joint no reference names holds q0 (a step from q0 to q0), and a step's or a piecewise
// reference's `initial` and a sinusoid's `offset` default to q0. `origins` says which per joint.
std::vector<control::Reference> readReferences(const LocatedTable& top,
                                               const model::ManipulatorParameters& p,
                                               const Eigen::VectorXd& q0,
                                               std::vector<ReferenceOrigin>& origins);

// Which active joint a per-joint table is for (index from 0): its `joint`, a number (2 for the
// first arm joint) or a name.
int readJoint(const LocatedTable& t, const model::ManipulatorParameters& p);

}  // namespace spacearm::scenario
