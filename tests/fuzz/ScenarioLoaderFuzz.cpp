// libFuzzer target: the scenario loader on arbitrary bytes (docs/sanitizers.md).
//
// The loader's one answer to bad input is a located ScenarioError. Anything else is a finding:
// another exception (uncaught here: std::terminate, a crash to libFuzzer), a sanitizer report
// (ASan, UBSan; leaks through LeakSanitizer), a time-out or running out of memory.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/ScenarioLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string source_name = "fuzz.toml";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)spacearm::scenario::parseScenario(text, source_name);
  } catch (const spacearm::scenario::ScenarioError&) {
    // Rejected with a location: the expected outcome for most inputs.
  }
  return 0;
}
