// What a case may be called.
#include "scenario/CaseName.h"

#include <algorithm>
#include <cctype>

namespace spacearm::scenario {

namespace {

bool allowedByte(unsigned char c) {
  return std::isalnum(c) || c == '.' || c == '_' || c == '-';
}

}  // namespace

const std::vector<std::string>& reservedCaseNames() {
  static const std::vector<std::string> names = {"index.html", "summary.json", "model",     "fuzzy",
                                                 "comparison", "systems",      "robustness"};
  return names;
}

std::string caseNameKey(const std::string& name) {
  std::string key = name;
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

std::optional<std::string> caseNameProblem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxCaseNameBytes)
    return "must be at most " + std::to_string(kMaxCaseNameBytes) + " bytes (got " +
           std::to_string(name.size()) + ")";
  for (unsigned char c : name)
    if (!allowedByte(c))
      return std::string(
                 "may hold only letters, digits, '.', '_' and '-' (it names a folder); "
                 "found ") +
             (std::isprint(c) ? std::string("'") + static_cast<char>(c) + "'"
                              : "byte " + std::to_string(c));
  if (!std::isalnum(static_cast<unsigned char>(name[0])))
    return "must start with a letter or a digit";
  const auto& reserved = reservedCaseNames();
  if (std::find(reserved.begin(), reserved.end(), caseNameKey(name)) != reserved.end())
    return "\"" + name +
           "\" is a name the report uses for itself (reserved: index.html, "
           "summary.json, model, fuzzy, comparison, systems, robustness)";
  return std::nullopt;
}

std::string caseNameFromFile(const std::string& path) {
  std::string stem = path.substr(path.find_last_of("/:") + 1);
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".toml") == 0)
    stem.resize(stem.size() - 5);
  for (char& c : stem)
    if (!allowedByte(static_cast<unsigned char>(c))) c = '-';
  if (stem.size() > kMaxCaseNameBytes - 5) stem.resize(kMaxCaseNameBytes - 5);
  if (caseNameProblem(stem)) stem = "case-" + stem;
  return stem;
}

}  // namespace spacearm::scenario
