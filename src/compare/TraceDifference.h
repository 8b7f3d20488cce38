// Two trace.csv files column by column on their common time grid (the rows whose t match).
#pragma once

#include <string>
#include <vector>

#include "compare/Comparison.h"
#include "compare/Tolerances.h"

namespace spacearm::compare {

// A trace.csv as columns (the header's names) of numbers ("nan", "inf" as written).
struct TraceTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// The most columns a trace may have: spacearm writes about 20 plus 12 a joint (a 6-joint arm
// has under 100); a header of millions of empty names would otherwise cost a vector each.
inline constexpr std::size_t kMaxTraceColumns = 4096;

// Throws CompareError "FILE:LINE: ..." for a row of another width, a cell that is no number, a t
// that is not finite, a header of more than kMaxTraceColumns or with a name twice, and a table
// without a t column.
TraceTable parseTrace(const std::string& csv, const std::string& file);

// Appends to `out` what moved in `run` between the two traces: columns beyond their tolerance
// (max |difference| over the common rows > atol + rtol * max |baseline|), a grid change when a
// row's t is on one side only (rows at the same t, both sides of an input jump, are matched in
// order) and the columns on one side only. Returns how many columns were compared.
std::size_t compareTraces(const std::string& run, const TraceTable& baseline,
                          const TraceTable& changed, const ToleranceSettings& tolerances,
                          Comparison& out);

}  // namespace spacearm::compare
