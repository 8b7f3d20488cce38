// The claims audit: each claim of the paper, the evidence measured here, and a verdict.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace spacearm::report {

struct Claim {
  std::string claim;          // what the paper says, and where
  std::string evidence;       // what this reproduction measured
  std::string verdict;        // "holds", "holds with caveat", "does not hold"
  std::string verdict_class;  // "holds", "caveat", "fails" (for the page's badge)
};

// From summary.json's "runs" (metrics.json objects) and "model" (equivalence, conservation).
std::vector<Claim> auditClaims(const nlohmann::json& runs, const nlohmann::json& model);

}  // namespace spacearm::report
