// libFuzzer target: compare's reading of summary.json and metrics.json on arbitrary bytes
// (docs/sanitizers.md): the nesting bound, the parse, the type checks, then what compare does
// with a side that passed them (flattened metrics and claims, compared with themselves).
//
// The one answer to bad input is a CompareError naming the file; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compare/CompareError.h"
#include "compare/ReportSide.h"
#include "compare/ValueDifference.h"

namespace cmp = spacearm::compare;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  try {
    j = cmp::parseJson(text, "fuzz.json");
  } catch (const cmp::CompareError&) {
    return 0;
  }
  for (const bool summary : {true, false}) {
    try {
      if (summary)
        cmp::checkSummary(j, "summary.json");
      else
        cmp::checkMetrics(j, "metrics.json");
    } catch (const cmp::CompareError&) {
      continue;
    }
    cmp::Comparison out;
    if (summary)
      (void)cmp::compareClaims(j, j, out);
    else
      (void)cmp::compareMetrics("run", j, j, cmp::ToleranceSettings{}, out);
    // A side compared with itself moves nothing.
    if (!out.metrics.empty() || !out.claims.empty() || !out.one_sided.empty()) __builtin_trap();
  }
  return 0;
}
