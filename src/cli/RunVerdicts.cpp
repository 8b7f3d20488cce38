// The verdicts' tally line and the --fail-on conditions.
#include "cli/RunVerdicts.h"

#include <algorithm>
#include <iostream>

#include "base/JoinedText.h"

namespace spacearm::cli {

void addFailOnOption(CLI::App& cmd, FailOn& fail_on) {
  cmd.add_option("--fail-on", fail_on.conditions,
                 "Exit 1 (after writing everything) when a run is one of these, comma-separated: "
                 "failed, diverging, not-settled, saturated, limit (default: failed)")
      ->delimiter(',')
      ->check(CLI::IsMember({"failed", "diverging", "not-settled", "saturated", "limit"}))
      ->capture_default_str();
}

std::vector<std::string> failingConditions(const FailOn& fail_on, const sim::RunVerdict& v) {
  std::vector<std::string> met;
  for (const std::string& c : fail_on.conditions) {
    const bool hit = (c == "failed" && v.verdict == sim::Verdict::Failed) ||
                     (c == "diverging" && v.verdict == sim::Verdict::Diverging) ||
                     (c == "not-settled" && v.verdict == sim::Verdict::NotSettled) ||
                     (c == "saturated" && v.torque_saturated.value_or(false)) ||
                     (c == "limit" && v.limit_exceeded.value_or(false));
    if (hit && std::find(met.begin(), met.end(), c) == met.end()) met.push_back(c);
  }
  return met;
}

std::string verdictTally(const std::vector<sim::RunVerdict>& verdicts) {
  auto count = [&](sim::Verdict k) {
    return std::count_if(verdicts.begin(), verdicts.end(),
                         [&](const sim::RunVerdict& v) { return v.verdict == k; });
  };
  const auto flagged = [&](auto field) {
    return std::count_if(verdicts.begin(), verdicts.end(),
                         [&](const sim::RunVerdict& v) { return (v.*field).value_or(false); });
  };
  std::string line =
      std::to_string(verdicts.size()) + (verdicts.size() == 1 ? " run: " : " runs: ");
  line += std::to_string(count(sim::Verdict::Settled)) + " settled, " +
          std::to_string(count(sim::Verdict::NotSettled)) + " not settled, " +
          std::to_string(count(sim::Verdict::Diverging)) + " diverging, " +
          std::to_string(count(sim::Verdict::Failed)) + " failed";
  for (const sim::Verdict k : {sim::Verdict::Bounded, sim::Verdict::OpenLoop})
    if (const auto n = count(k)) line += ", " + std::to_string(n) + " " + sim::verdictText(k);
  if (const auto n = flagged(&sim::RunVerdict::torque_saturated))
    line += "; " + std::to_string(n) + " saturated";
  if (const auto n = flagged(&sim::RunVerdict::limit_exceeded))
    line += "; " + std::to_string(n) + " with limits exceeded";
  return line;
}

bool reportFailOn(const FailOn& fail_on,
                  const std::vector<std::pair<std::string, sim::RunVerdict>>& runs) {
  bool any = false;
  for (const auto& [label, v] : runs) {
    const std::vector<std::string> met = failingConditions(fail_on, v);
    if (met.empty()) continue;
    any = true;
    std::cerr << "spacearm: --fail-on " << base::joined(met, ",") << ": " << label << ": "
              << sim::verdictSummary(v) << "\n";
  }
  return any;
}

}  // namespace spacearm::cli
