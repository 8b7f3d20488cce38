// A run as bytes and back, exactly: what the run cache keeps of a controller run (its traces, the
// doubles by their bits, its metrics and verdict).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scenario/ScenarioRun.h"
#include "study/RobustnessStudy.h"
#include "sweep/SweepRun.h"

namespace spacearm::report {

// The run as bytes: little-endian integers, each double's 64 bits, strings by their length.
std::string encodeRun(const scenario::ControllerRun& run);

// The run back from encodeRun's bytes; none when the bytes are not such a run (short, long, a
// count past what is left, an unknown controller or verdict). Every count is checked against the
// bytes left before anything is allocated for it.
std::optional<scenario::ControllerRun> decodeRun(std::string_view bytes);

// A sweep's row (run, controller, seed, draws, metrics, outcome, steps; its wall time is not
// kept: the report zeroes it) as bytes, and back.
std::string encodeSweepRow(const sweep::RunRow& row);
std::optional<sweep::RunRow> decodeSweepRow(std::string_view bytes);

// What the cache keeps of a case's tuning: its name, judged duration, search (point, evaluation,
// counts), the box's centre, the tuned gains' metrics and the failure. The asked tuning and the
// tuned scenario are not kept: they are made again from the case (ReportRun).
std::string encodeTuning(const study::CaseTuning& t);
// Those fields back into `t`; false when the bytes are not such a record.
bool decodeTuning(std::string_view bytes, study::CaseTuning& t);

}  // namespace spacearm::report
