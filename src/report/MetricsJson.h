// metrics.json: one run's metrics, keys and definitions as in docs/metrics.md (null where not
// applicable, as every metric of an open-loop run); "ok" says the run completed. The file adds
// the format version and the program that wrote it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/FormatVersion.h"
#include "sim/RunMetrics.h"
#include "sim/RunVerdict.h"

namespace spacearm::report {

// The keys of "joints" are the joints' numbers ("2", "3", ...); a joint with a name
// (joint_names[k] for joint k + 2) has it beside its metrics as "name".
nlohmann::json metricsJson(const std::string& case_name, const std::string& controller, bool ok,
                           const std::string& failure, const std::optional<sim::RunMetrics>& m,
                           const std::vector<std::string>& joint_names = {});

// The run's verdict (docs/metrics.md, "The verdict"): {"verdict": key, "settling_time_s",
// "reasons", "torque_saturated", "limit_exceeded"}, null where unknown; what a run's JSON holds
// under "verdict".
nlohmann::json verdictJson(const sim::RunVerdict& v);

// The metrics as the file holds them: with "format_version" and "program": {"version",
// "commit"} (the summary's runs and the pages show the metrics alone).
nlohmann::json metricsFile(nlohmann::json metrics);

}  // namespace spacearm::report
