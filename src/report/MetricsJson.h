// metrics.json: one run's metrics, keys and definitions as in docs/metrics.md (null where not
// applicable, as every metric of an open-loop run); "ok" says the run completed.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sim/RunMetrics.h"

namespace spacearm::report {

nlohmann::json metricsJson(const std::string& case_name, const std::string& controller, bool ok,
                           const std::string& failure, const std::optional<sim::RunMetrics>& m);

}  // namespace spacearm::report
