// How far a number may move before `spacearm compare` calls it changed: the per-metric table,
// the defaults of the command line and the overrides of a tolerance file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace spacearm::compare {

// |new - baseline| <= atol + rtol * |baseline|.
struct Tolerance {
  double rtol = 1e-6;
  double atol = 1e-9;
  bool admits(double baseline, double changed) const;
};

// A pixel differs when one of its channels moves by more than `max_channel`; an image moved
// when the share of differing pixels is above `share`.
struct ImageTolerance {
  int max_channel = 0;
  double share = 0;
};

// A metric whose tolerance is looser than the command line's by nature, and why.
struct MetricToleranceEntry {
  std::string metric;  // a key of metrics.json, as in docs/metrics.md
  Tolerance at_least;
  std::string why;
};

// Every metric key of metrics.json (the leaf names: "iae", not "joints.2.iae").
const std::vector<std::string>& metricNames();
// The metrics whose tolerance the code widens.
const std::vector<MetricToleranceEntry>& metricToleranceTable();
// The stems of the trace columns ("tau" for tau2, tau3, ...; "base_yaw", "ke", ...).
const std::vector<std::string>& traceColumnStems();

struct ToleranceSettings {
  Tolerance numbers;  // --rtol / --atol: metrics outside the table, and trace columns
  ImageTolerance images;
  // From a tolerance file: by leaf name ("iae") or full path ("joints.2.iae"); by column name
  // ("tau2") or stem ("tau").
  std::map<std::string, Tolerance> metrics, trace;

  // A file's entry for the path or its leaf name, else the table's entry widened by the
  // command line's (the larger of each), else the command line's.
  Tolerance forMetric(const std::string& path) const;
  Tolerance forColumn(const std::string& column) const;
};

// The bound on a tolerance file: a few lines are all it needs.
inline constexpr std::size_t kMaxToleranceFileBytes = std::size_t{1} << 20;

// The command line's tolerances, each checked: rtol and atol finite and >= 0, max_channel 0 to
// 255, share in [0, 1]. Throws CompareError naming the option ("--rtol: must be a finite number
// >= 0, not nan"); NaN would admit every change, since no comparison with it holds.
ToleranceSettings commandLineTolerances(double rtol, double atol, int image_tolerance,
                                        double image_share);

// The same checks on settings however they were made (compareReports calls it), naming the
// entry ("numbers.rtol", "metrics.iae.atol", "images.share").
void checkTolerances(const ToleranceSettings& settings);

// Reads a tolerance file into `settings` (its entries replace the defaults):
//   [metrics]  NAME = { rtol = R, atol = A }   (either or both)
//   [trace]    COLUMN = { rtol = R, atol = A }
//   [images]   max_channel = T, share = S
// Throws CompareError "FILE:LINE:COLUMN: KEY: what is wrong" for an unknown table, metric,
// column or key, a wrong type, a value that is negative or not finite; "FILE: REASON" when it
// cannot be read (not a regular file, over kMaxToleranceFileBytes, no such file).
void readToleranceFile(const std::filesystem::path& file, ToleranceSettings& settings);

}  // namespace spacearm::compare
