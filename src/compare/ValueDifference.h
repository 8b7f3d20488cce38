// The JSON side of a comparison: the metrics of a run (metrics.json) and the claims verdicts
// (summary.json "claims").
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "compare/Comparison.h"
#include "compare/Tolerances.h"

namespace spacearm::compare {

// metrics.json as "joints.2.iae" -> value, leaving out what says who wrote it (format_version,
// program): a new commit is not a change.
std::map<std::string, nlohmann::json> flattenMetrics(const nlohmann::json& metrics);

// Appends the metrics of `run` that moved: numbers beyond their tolerance, strings, bools and
// null-ness that differ, keys on one side only. Returns how many were compared.
std::size_t compareMetrics(const std::string& run, const nlohmann::json& baseline,
                           const nlohmann::json& changed, const ToleranceSettings& tolerances,
                           Comparison& out);

// Appends the claims whose verdict differs, or that one side lacks (by the claim's text).
// Returns how many were compared.
std::size_t compareClaims(const nlohmann::json& baseline_summary,
                          const nlohmann::json& changed_summary, Comparison& out);

}  // namespace spacearm::compare
