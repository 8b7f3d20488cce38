// metrics.json: one closed-loop run's metrics, keys and definitions as in docs/metrics.md (null
// where not applicable), with the format version and the program that wrote them.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "report/FormatVersion.h"
#include "sim/RunMetrics.h"

namespace spacearm::report {

nlohmann::json metricsJson(const std::string& case_name, const std::string& controller, bool ok,
                           const std::string& failure, const std::optional<sim::RunMetrics>& m);

}  // namespace spacearm::report
