// One side of a comparison: a report folder or a `spacearm run` output folder, its runs, its
// images and its summary, with the format version checked.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spacearm::compare {

struct RunFiles {
  std::filesystem::path trace_csv, metrics_json;  // empty when the run has none
};

struct ReportSide {
  std::filesystem::path root;
  bool report = false;     // a report (summary.json with "claims" at the top), else a run output
  nlohmann::json summary;  // null for a run output
  // By the run's folder relative to the root ("paper-step/fsmpid", "fsmpid"; "." for the trace
  // of an open-loop case at the top).
  std::map<std::string, RunFiles> runs;
  std::vector<std::string> images;  // the PNG files, relative to the root, sorted
};

// What one file of a side may hold before it is parsed: spacearm's own files are far smaller
// (a summary.json of the full report is under 1 MiB, a metrics.json a few KiB, the longest
// trace.csv some tens of MiB), so these only stop a hostile or mistaken file early.
inline constexpr std::size_t kMaxSummaryBytes = std::size_t{32} << 20;
inline constexpr std::size_t kMaxMetricsBytes = std::size_t{8} << 20;
inline constexpr std::size_t kMaxTraceBytes = std::size_t{512} << 20;
inline constexpr std::size_t kMaxPngBytes = std::size_t{64} << 20;
// Arrays and objects inside one another: spacearm writes at most 6 levels; beyond this a file is
// refused before it is parsed (deeper nesting would exhaust the stack of a recursive walk).
inline constexpr int kMaxJsonDepth = 64;

// Reads a side. Throws CompareError naming the path: no such folder, not a folder, neither a
// report nor a run output, a file that is no regular file or over its size bound, a JSON file
// that does not parse or nests too deep, a value of the wrong type (named by its JSON path), or
// another format version (or none: written before spacearm had format versions).
ReportSide readReportSide(const std::filesystem::path& root);

// JSON text of `file` parsed, its nesting checked first (CompareError "FILE: ...").
nlohmann::json parseJson(const std::string& text, const std::string& file);

// The checks a side's summary.json and metrics.json pass (format version; the claims' types,
// "FILE: /claims/2/claim: expected a string, got a number"); CompareError when one fails.
void checkSummary(const nlohmann::json& summary, const std::string& file);
void checkMetrics(const nlohmann::json& metrics, const std::string& file);

// The bytes of a file of at most `cap` bytes (base::readInputFile: a regular file, never a pipe
// or a device); CompareError naming it when it cannot be read or is too large.
std::string readText(const std::filesystem::path& file, std::size_t cap);

}  // namespace spacearm::compare
