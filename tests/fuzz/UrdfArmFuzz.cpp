// libFuzzer target: the URDF reader on arbitrary bytes (docs/sanitizers.md).
//
// Its one answer to bad input is a located ScenarioError. Anything else is a finding: another
// exception (uncaught here: std::terminate, a crash to libFuzzer), a sanitizer report, a
// time-out (a cycle walked for ever, a quadratic parse) or running out of memory.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/UrdfArm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string source_name = "fuzz.urdf";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)spacearm::scenario::parseUrdfArm(text, source_name);
  } catch (const spacearm::scenario::ScenarioError&) {
    // Refused with a location: the expected outcome for most inputs.
  }
  return 0;
}
