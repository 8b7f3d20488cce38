// trace-columns.json: which joint each per-joint column of a trace.csv is, by name (the columns
// keep the paper's numbers, q2, e3, ..., so every reader of trace.csv reads it as before).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"

namespace spacearm::report {

// Whether the system names any joint: only then does a run folder get trace-columns.json.
bool hasJointNames(const model::ManipulatorParameters& p);

// {"format_version", "robot", "joints": [{"number": 2, "name": "...", "columns": ["q2", ...]}]}:
// a column is a joint's when it ends in the joint's number after a letter (q2, dq2, Kp2).
nlohmann::json traceColumnsJson(const std::vector<std::string>& columns,
                                const model::ManipulatorParameters& p);

}  // namespace spacearm::report
