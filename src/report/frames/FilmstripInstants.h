// Where a filmstrip's tiles are taken: the instants where the motion says something (reference
// edges, the disturbance onset, the peak overshoot or error, settling), not an even grid.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/Trace.h"

namespace spacearm::report {

struct FilmstripInstant {
  double t = 0;
  std::string what;  // "start", "reference edge", "peak overshoot", "settled", ... ("" if none)
};

// Up to `count` instants of a trace, in time order, each a different row: the start; each
// reference edge and the disturbance onset inside the run; after each of them, when the trace
// has e<k> columns, the peak overshoot (largest error of the sign opposite to the one the edge
// left) or, after the onset, the peak error, and the settling instant (after which max_k |e_k|
// stays below 2 % of its value at the segment's start, or of its peak after the onset); the end.
// With more than `count`, the start, the edges, the onset, the peaks, the settling instants and
// the end are kept in that order of precedence. With fewer, the largest gaps before the last
// instant that is not the end are halved (untitled tiles), so that no two tiles show the same
// settled pose; with nothing known but the start and the end (open loop), the gaps of the whole
// run. Times are those of the trace's rows. `settles` is whether the run's verdict is settled
// (sim/RunVerdict.h): without it no tile is called settled, whatever the segments' errors do.
std::vector<FilmstripInstant> filmstripInstants(const sim::Trace& trace,
                                                const std::vector<double>& reference_edges,
                                                std::optional<double> disturbance_onset,
                                                bool settles, int count = 6);

// "t = 1.24 s\npeak overshoot": the time, and on a second line what happens (the time alone for
// an untitled instant).
std::string filmstripLabel(const FilmstripInstant& instant);

}  // namespace spacearm::report
