// Copies the embedded scripts and three.js's licence into the report's js/.
#include "report/ReportScripts.h"

#include <stdexcept>
#include <utility>

#include "base/AtomicFile.h"
#include "base/EmbeddedResources.h"

namespace spacearm::report {

namespace {

// (file in js/, embedded resource)
const std::vector<std::pair<std::string, std::string>>& sources() {
  static const std::vector<std::pair<std::string, std::string>> s = {
      {"three.min.js", "vendor/three/three.min.js"},
      {"three-LICENSE.txt", "vendor/three/copyright"},
      {"replay.js", "assets/js/replay.js"},
      {"plots.js", "assets/js/plots.js"},
  };
  return s;
}

}  // namespace

const std::vector<std::string>& reportScriptFiles() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [file, resource] : sources()) n.push_back(file);
    return n;
  }();
  return names;
}

void writeReportScripts(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "js");
  for (const auto& [file, resource] : sources()) {
    const auto bytes = base::embeddedResource(resource);
    if (!bytes) throw std::runtime_error("spacearm: built without the resource " + resource);
    base::writeFileAtomic(dir / "js" / file, *bytes);
  }
}

}  // namespace spacearm::report
