// A number of [control] given for every active joint or per joint: a number, an array of one
// number per joint, or a table of joints (by name or number) to numbers.
#pragma once

#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "scenario/LocatedToml.h"

namespace spacearm::scenario {

// `key` of `t` for the active joints of `p`:
// - absent: `all` is kept and nothing per joint is returned (empty);
// - a number: it is `all`, nothing per joint (empty);
// - an array: one number per active joint, in their order (joint 2 first);
// - a table (`KPN = { elbow_pitch = 0.8, "3" = 0.6 }`): the joints it names (by name or by their
//   number), the others `all` (given before in `t` or the default).
// Each number must be in `range`; a wrong length, type or joint fails at its file:line:column.
std::vector<double> readJointValues(const LocatedTable& t, const std::string& key,
                                    const model::ManipulatorParameters& p, double& all,
                                    const NumberRange& range);

}  // namespace spacearm::scenario
