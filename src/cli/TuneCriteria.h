// What `spacearm tune` minimises and bounds: catalogue metrics of a run, summed over the active
// joints (the objective) or taken at the worst joint (a limit).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/RunMetrics.h"

namespace spacearm::cli {

// The catalogue keys tune takes: lower is better and the value is a performance of the run
// (not base_rotation_final, signed, nor the Lyapunov diagnostics dV_rising_share and
// dVM_rising_share).
const std::vector<std::string>& tunableMetrics();

// Throws std::invalid_argument naming `option` (--objective, --limit) for a key tune does not take.
void checkTunableMetric(const std::string& key, const std::string& option);

// --limit KEY<=X or KEY>=X.
struct MetricLimit {
  std::string key;
  bool at_most = true;  // <=; else >=
  double bound = 0;
  std::string text() const;  // "KEY<=X" as parsed
};

// Throws std::invalid_argument naming --limit and the text for anything else.
MetricLimit parseLimit(const std::string& text);

// The objective: a per-joint metric summed over the joints, a per-run one as it is; none when
// the run does not define it (an overshoot without a reference edge, a settling that never comes).
std::optional<double> objectiveValue(const sim::RunMetrics& m, const std::string& key);

// The value a limit bounds: a per-joint metric at its worst joint (the largest for <=, the
// smallest for >=); none when a joint lacks it.
std::optional<double> limitedValue(const sim::RunMetrics& m, const MetricLimit& limit);

// The constraint of NLopt's convention, <= 0 when the limit holds: value - X, or X - value.
double limitExcess(double value, const MetricLimit& limit);

}  // namespace spacearm::cli
