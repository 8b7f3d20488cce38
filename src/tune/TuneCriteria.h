// What `spacearm tune` minimises and bounds: catalogue metrics of a run, summed over the active
// joints (the objective) or taken at the worst joint (a limit).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "sim/RunMetrics.h"

namespace spacearm::tune {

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

// The joints a per-joint metric counts over: every one, but for overshoot_pct and
// settling_time_s those whose reference has an edge before the disturbance (the others have
// none to measure). Throws std::invalid_argument naming `option` when the scenario defines the
// metric nowhere: an edge metric without an edge, disturbance_peak and recovery_time_s without
// a disturbance.
std::vector<bool> countedJoints(const scenario::Scenario& sc, const std::string& key,
                                const std::string& option);

// The objective: a per-joint metric summed over the counted joints, a per-run one as it is; none
// when the run does not define it (a settling that never comes: the point is then infeasible).
std::optional<double> objectiveValue(const sim::RunMetrics& m, const std::string& key,
                                     const std::vector<bool>& counted);

// The value a limit bounds: a per-joint metric at its worst counted joint (the largest for <=,
// the smallest for >=); none when a counted joint lacks it.
std::optional<double> limitedValue(const sim::RunMetrics& m, const MetricLimit& limit,
                                   const std::vector<bool>& counted);

// The constraint of NLopt's convention, <= 0 when the limit holds: value - X, or X - value.
double limitExcess(double value, const MetricLimit& limit);

}  // namespace spacearm::tune
