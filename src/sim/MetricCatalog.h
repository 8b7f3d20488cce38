// The metrics of metrics.json in one table: key, name, unit and definition of each
// (docs/metrics.md has the full definitions), for `spacearm list` and the run summary line.
#pragma once

#include <string>
#include <vector>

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

// The entry of `key` (nullptr when there is none).
const MetricEntry* findMetric(const std::string& key);

}  // namespace spacearm::sim
