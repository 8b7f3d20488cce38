// Case names: each is a folder of the report and of `run`'s output, so it must be a safe name.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spacearm::scenario {

constexpr std::size_t kMaxCaseNameBytes = 100;

// The names a report uses for its own top-level entries; no case may take one of them.
const std::vector<std::string>& reservedCaseNames();

// Why `name` cannot name a case (nullopt when it can): a case name is 1 to 100 bytes of
// [A-Za-z0-9._-], starts with a letter or digit, and is not reserved (in any letter case).
std::optional<std::string> caseNameProblem(const std::string& name);

// The case name a file gives when it sets none: its stem, with every other byte made '-' (and
// "case-" in front when it would start with something else, or be reserved).
std::string caseNameFromFile(const std::string& path);

// The form two names are compared in: names equal here would be one folder on a file system
// that ignores letter case.
std::string caseNameKey(const std::string& name);

}  // namespace spacearm::scenario
