// How a joint and a body are called in labels, tables and messages: by name when the system's
// description has one, by the paper's number (JointNumbering.h) always.
#pragma once

#include <optional>
#include <string>

#include "model/ManipulatorParameters.h"

namespace spacearm::model {

// The name of active joint k (from 0), or "" when it has none.
std::string jointName(const ManipulatorParameters& p, int k);

// "3 (shoulder_lift_joint)", or "3" without a name: a table's joint cell.
std::string jointCell(const ManipulatorParameters& p, int k);

// "joint 3 (shoulder_lift_joint)", or "joint 3": a panel's title, a message.
std::string jointTitle(const ManipulatorParameters& p, int k);

// The active joint (from 0) named `name`, if one is.
std::optional<int> jointByName(const ManipulatorParameters& p, const std::string& name);

// Every joint as `name (number)` ("shoulder_pan_joint (2), ..."), for a message that lists them.
std::string jointNameList(const ManipulatorParameters& p);

// "base (bus)", "link 2 (upper_arm_link)", or without a name "base", "link 2": a body's label,
// bodies[0] being the base and bodies[i] the paper's link i + 1.
std::string bodyTitle(const ManipulatorParameters& p, int i);

}  // namespace spacearm::model
