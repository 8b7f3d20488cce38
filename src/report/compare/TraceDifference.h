// Two trace.csv files column by column on their common time grid (the rows whose t match).
#pragma once

#include <string>
#include <vector>

#include "report/compare/Comparison.h"
#include "report/compare/Tolerances.h"

namespace spacearm::report::compare {

// A trace.csv as columns (the header's names) of numbers ("nan", "inf" as written).
struct TraceTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// Throws CompareError "FILE:LINE: ..." for a row of another width or a cell that is no number,
// and for a table without a t column.
TraceTable parseTrace(const std::string& csv, const std::string& file);

// Appends to `out` what moved in `run` between the two traces: columns beyond their tolerance
// (max |difference| over the common rows > atol + rtol * max |baseline|), a grid change when a
// row's t is on one side only (rows at the same t, both sides of an input jump, are matched in
// order) and the columns on one side only. Returns how many columns were compared.
std::size_t compareTraces(const std::string& run, const TraceTable& baseline,
                          const TraceTable& changed, const ToleranceSettings& tolerances,
                          Comparison& out);

}  // namespace spacearm::report::compare
