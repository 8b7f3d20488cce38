// Where a command's scenarios come from: files, embedded cases, or the built-in default.
#pragma once

#include <string>
#include <vector>

#include "scenario/Scenario.h"

namespace spacearm::cli {

// A file path wins; else the embedded case; else the Table 4 defaults.
scenario::Scenario resolveScenario(const std::string& file, const std::string& embedded_case);

// An embedded case by its name; the paper's cases answer to their short names too (`step` is
// `paper-step`). Throws ScenarioError naming the known cases.
scenario::Scenario embeddedCase(const std::string& name);

// Every scenario file, loaded before anything runs (their warnings printed to stderr).
std::vector<scenario::Scenario> loadScenarioFiles(const std::vector<std::string>& files);

// The scenario's text as read (the file's bytes, or the embedded text), for its SHA-256.
std::string scenarioText(const scenario::Scenario& sc);

// A command's one scenario, as `sweep` takes it: a file when one exists there (or the word looks
// like a path: "/" or ".toml" in it), else an embedded case by name.
scenario::Scenario scenarioByWord(const std::string& word);

// Two cases whose names are one folder (letter case aside) are an error at the later one's name.
void checkDistinctNames(const std::vector<scenario::Scenario>& cases);

}  // namespace spacearm::cli
