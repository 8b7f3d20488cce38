// The data of a run's interactive read-out plots: the trace columns of its error, torque,
// sliding-surface, Lyapunov and base-attitude figures, at every row or every k-th (docs/replay.md).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

#include "sim/Trace.h"

namespace spacearm::report {

// Rows kept at most: every k-th row of the trace (k the least that keeps no more), and the last.
inline constexpr std::size_t kPlotRows = 600;

// {"t": base64 float32, "rows": [the trace rows kept, as first, step, last], "plots": [{"title",
// "unit", "series": [{"name", "values": base64 float32}]}]}: the plots whose columns the trace
// has, in the figures' order. Empty plots (none of their columns) are left out.
nlohmann::json runPlotData(const sim::Trace& trace, std::size_t max_rows = kPlotRows);

}  // namespace spacearm::report
