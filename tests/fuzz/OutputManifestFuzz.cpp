// libFuzzer target: the output manifest's reader (.spacearm-output) on arbitrary bytes.
//
// Its one answer to a bad manifest is an OutputError naming the file and line; a manifest it
// accepts must hold only plain relative paths (no '..', no '/' at either end, nothing hidden)
// and must read back the same from its own text. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/OutputManifest.h"
#include "cli/OutputStaging.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using spacearm::cli::OutputManifest;
  OutputManifest m;
  try {
    m = spacearm::cli::parseManifest(text, "fuzz/.spacearm-output");
  } catch (const spacearm::cli::OutputError&) {
    return 0;  // refused with a location: the expected outcome for most inputs
  }
  for (const auto& [path, item] : m.items) {
    std::size_t start = 0;
    while (true) {
      const std::size_t slash = path.find('/', start);
      if (!spacearm::cli::plainNameProblem(path.substr(start, slash - start)).empty())
        std::abort();  // a name the reader should have refused
      if (slash == std::string::npos) break;
      start = slash + 1;
    }
  }
  if (spacearm::cli::parseManifest(spacearm::cli::manifestText(m), "again").items.size() !=
      m.items.size())
    std::abort();
  return 0;
}
