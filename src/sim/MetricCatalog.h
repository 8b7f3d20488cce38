// The metrics of metrics.json in one table: key, name, unit and definition of each
// (docs/metrics.md has the full definitions), for `spacearm list` and the run summary line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/RunMetrics.h"

namespace spacearm::sim {

struct MetricEntry {
  const char* key;         // as in metrics.json (per joint: under "joints" -> "2", "3", ...)
  const char* name;        // human name
  const char* unit;        // SI; "" for a pure number
  const char* definition;  // one line
  bool per_joint;          // one value per active joint
};

// Every metric metrics.json holds, in its order: the per-joint ones, then the per-run ones.
const std::vector<MetricEntry>& metricCatalog();

// The per-joint metrics against a joint's limits, which metrics.json and the pages hold only for
// a run with limits (RunMetrics::has_limits): saturated_share, lower_excess, upper_excess,
// velocity_excess. Not in metricCatalog(), so that runs without limits keep their columns.
const std::vector<MetricEntry>& limitMetricCatalog();

// The per-joint metrics along a moving reference, which metrics.json and the pages hold only for
// a run with one (RunMetrics::has_motions): tracking_error_max, tracking_error_rms.
const std::vector<MetricEntry>& trackingMetricCatalog();

// The per-run metrics of a run that follows an end-effector task, which metrics.json and the
// pages hold only for such a run (RunMetrics::task): ee_error_final, ee_error_max, ee_error_rms,
// ee_rotation_error_final, ee_rotation_error_max (null for a position task), base_rate_max.
const std::vector<MetricEntry>& taskMetricCatalog();

// The entry of `key` in any of the catalogues above (nullptr when there is none).
const MetricEntry* findMetric(const std::string& key);

// The value of a per-joint / per-run metric by its catalogue key. Throws std::logic_error for a
// key that is not one of that kind.
std::optional<double> jointMetricValue(const JointMetrics& j, const std::string& key);
std::optional<double> runMetricValue(const RunMetrics& m, const std::string& key);

}  // namespace spacearm::sim
