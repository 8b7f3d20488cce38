// Metrics by tolerance, verdicts exactly.
#include "compare/ValueDifference.h"

#include <utility>
#include <vector>

namespace spacearm::compare {

namespace {

// Iterative (a stack of what is left to walk), so that no nesting can exhaust the call stack.
void flatten(const nlohmann::json& root, std::map<std::string, nlohmann::json>& out) {
  std::vector<std::pair<const nlohmann::json*, std::string>> todo = {{&root, ""}};
  while (!todo.empty()) {
    auto [j, prefix] = std::move(todo.back());
    todo.pop_back();
    if (j->is_object()) {
      for (const auto& [k, v] : j->items()) {
        if (prefix.empty() && (k == "format_version" || k == "program")) continue;
        todo.emplace_back(&v, prefix.empty() ? k : prefix + "." + k);
      }
    } else if (j->is_array()) {
      for (std::size_t i = 0; i < j->size(); ++i)
        todo.emplace_back(&(*j)[i], prefix + "." + std::to_string(i));
    } else {
      out[prefix] = *j;
    }
  }
}

bool same(const nlohmann::json& a, const nlohmann::json& b, const Tolerance& t) {
  if (a.is_number() && b.is_number()) return t.admits(a.get<double>(), b.get<double>());
  return a == b;
}

std::map<std::string, nlohmann::json> claimsByText(const nlohmann::json& summary) {
  std::map<std::string, nlohmann::json> claims;
  if (summary.contains("claims") && summary["claims"].is_array())
    for (const auto& c : summary["claims"])
      if (c.is_object() && c.contains("claim") && c["claim"].is_string())
        claims[c["claim"].get<std::string>()] = c;
  return claims;
}

std::string field(const nlohmann::json& claim, const char* key) {
  return claim.is_object() && claim.contains(key) && claim[key].is_string()
             ? claim[key].get<std::string>()
             : "";
}

}  // namespace

std::map<std::string, nlohmann::json> flattenMetrics(const nlohmann::json& metrics) {
  std::map<std::string, nlohmann::json> out;
  flatten(metrics, out);
  return out;
}

std::size_t compareMetrics(const std::string& run, const nlohmann::json& baseline,
                           const nlohmann::json& changed, const ToleranceSettings& tolerances,
                           Comparison& out) {
  const auto a = flattenMetrics(baseline), b = flattenMetrics(changed);
  std::size_t compared = 0;
  for (const auto& [path, va] : a) {
    const auto it = b.find(path);
    if (it == b.end()) {
      out.one_sided.push_back({"metric", run + ": " + path, true});
      continue;
    }
    ++compared;
    const Tolerance t = tolerances.forMetric(path);
    if (!same(va, it->second, t)) out.metrics.push_back({run, path, va, it->second, t});
  }
  for (const auto& [path, vb] : b)
    if (!a.count(path)) out.one_sided.push_back({"metric", run + ": " + path, false});
  return compared;
}

std::size_t compareClaims(const nlohmann::json& baseline_summary,
                          const nlohmann::json& changed_summary, Comparison& out) {
  const auto a = claimsByText(baseline_summary), b = claimsByText(changed_summary);
  std::size_t compared = 0;
  for (const auto& [text, ca] : a) {
    const auto it = b.find(text);
    if (it == b.end()) {
      out.one_sided.push_back({"claim", text, true});
      continue;
    }
    ++compared;
    if (field(ca, "verdict") != field(it->second, "verdict"))
      out.claims.push_back({text, field(ca, "verdict"), field(it->second, "verdict"),
                            field(ca, "evidence"), field(it->second, "evidence")});
  }
  for (const auto& [text, cb] : b)
    if (!a.count(text)) out.one_sided.push_back({"claim", text, false});
  return compared;
}

}  // namespace spacearm::compare
