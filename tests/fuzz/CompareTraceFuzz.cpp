// libFuzzer target: compare's trace.csv parser on arbitrary bytes, then the trace compared with
// itself (docs/sanitizers.md). A CompareError is the answer to bad input; anything else, or a
// trace that moves against itself, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compare/CompareError.h"
#include "compare/TraceDifference.h"

namespace cmp = spacearm::compare;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string csv(reinterpret_cast<const char*>(data), size);
  cmp::TraceTable t;
  try {
    t = cmp::parseTrace(csv, "trace.csv");
  } catch (const cmp::CompareError&) {
    return 0;
  }
  cmp::Comparison out;
  (void)cmp::compareTraces("run", t, t, cmp::ToleranceSettings{}, out);
  if (!out.columns.empty() || !out.grids.empty()) __builtin_trap();
  return 0;
}
