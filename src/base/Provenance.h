// What made a report: program version and commit, dependency versions, scenario hashes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace spacearm::base {

// {"version", "commit", "build", "dependencies": [{"name", "version"}]} (no dates: a report made
// twice from the same inputs is byte-identical).
nlohmann::json provenance();

// The built-in three.js as a dependency: {"name": "three.js", "version", "licence": "MIT (Expat)"}.
// A report lists it when it writes the replay's scripts (docs/replay.md), not otherwise.
nlohmann::json threeJsDependency();

// "spacearm VERSION (commit COMMIT)": what --version prints.
std::string versionLine();

}  // namespace spacearm::base
