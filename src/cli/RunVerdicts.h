// The verdicts of a command's runs on the terminal, and --fail-on: which of them make it exit 1.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sim/RunVerdict.h"

namespace spacearm::cli {

// The --fail-on values: failed, diverging, not-settled, saturated, limit.
struct FailOn {
  std::vector<std::string> conditions{"failed"};
};

// --fail-on LIST (comma-separated; default: failed).
void addFailOnOption(CLI::App& cmd, FailOn& fail_on);

// The conditions of `fail_on` a verdict meets, e.g. {"diverging"}.
std::vector<std::string> failingConditions(const FailOn& fail_on, const sim::RunVerdict& v);

// "18 runs: 12 settled, 4 not settled, 2 diverging, 0 failed", with the open-loop, bounded,
// saturated and past-a-limit runs when there are any.
std::string verdictTally(const std::vector<sim::RunVerdict>& verdicts);

// Prints a line on stderr for each labelled run that meets a --fail-on condition; true if any.
bool reportFailOn(const FailOn& fail_on,
                  const std::vector<std::pair<std::string, sim::RunVerdict>>& runs);

}  // namespace spacearm::cli
