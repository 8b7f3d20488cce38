// One side of a comparison: a report folder or a `spacearm run` output folder, its runs, its
// images and its summary, with the format version checked.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spacearm::report::compare {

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

// Reads a side. Throws CompareError naming the path: no such folder, not a folder, neither a
// report nor a run output, a JSON file that does not parse, or another format version (or none:
// written before spacearm had format versions).
ReportSide readReportSide(const std::filesystem::path& root);

// The text of a file; CompareError naming it when it cannot be read.
std::string readText(const std::filesystem::path& file);

}  // namespace spacearm::report::compare
