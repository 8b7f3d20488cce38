// What made a report: program version and commit, dependency versions, scenario hashes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace spacearm::base {

// {"version", "commit", "build", "dependencies": [{"name", "version"}]} (no dates: a report made
// twice from the same inputs is byte-identical).
nlohmann::json provenance();

// "spacearm VERSION (commit COMMIT)": what --version prints.
std::string versionLine();

}  // namespace spacearm::base
