// The report's js/ folder: three.js r111 (Debian's libjs-three, built into the program) with its
// licence, and the case pages' replay and plot scripts (assets/js/), written once per report.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace spacearm::report {

// The files of js/, in the order they are written.
const std::vector<std::string>& reportScriptFiles();

// Writes dir/js/ (each file atomically). Throws std::runtime_error naming a resource the program
// was built without.
void writeReportScripts(const std::filesystem::path& dir);

}  // namespace spacearm::report
