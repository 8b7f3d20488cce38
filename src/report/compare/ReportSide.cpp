// Finding a side's runs and images, and refusing what is not a report of this format.
#include "report/compare/ReportSide.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "report/FormatVersion.h"
#include "report/compare/CompareError.h"

namespace spacearm::report::compare {

namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& file) {
  try {
    return nlohmann::json::parse(readText(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw CompareError(file.string() + ": not JSON: " + e.what());
  }
}

void checkFormatVersion(const nlohmann::json& j, const fs::path& file) {
  const auto it = j.is_object() ? j.find("format_version") : j.end();
  if (!j.is_object() || it == j.end())
    throw CompareError(file.string() +
                       ": no format_version (written by a spacearm before format versions, or "
                       "not spacearm's): make it again with this spacearm");
  if (*it != kFormatVersion)
    throw CompareError(file.string() + ": format version " + it->dump() +
                       ", this spacearm compares format version " + std::to_string(kFormatVersion) +
                       ": make both with the same spacearm");
}

bool hidden(const fs::path& p) {
  const std::string name = p.filename().string();
  return !name.empty() && name[0] == '.';
}

}  // namespace

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CompareError(file.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ReportSide readReportSide(const fs::path& root) {
  std::error_code ec;
  const fs::file_status st = fs::status(root, ec);
  if (!fs::exists(st)) throw CompareError(root.string() + ": no such folder");
  if (!fs::is_directory(st)) throw CompareError(root.string() + ": not a folder");
  ReportSide side;
  side.root = root;
  const fs::path summary = root / "summary.json";
  // `run` writes a summary.json too, without the report's claims audit: a run output.
  if (fs::is_regular_file(summary, ec)) {
    nlohmann::json s = readJson(summary);
    checkFormatVersion(s, summary);
    side.report = s.contains("claims");
    if (side.report) side.summary = std::move(s);
  }
  // Staging folders and markers (dot names) are spacearm's bookkeeping, not output; a compare
  // output kept inside a report (--out new/compare) is not part of it.
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    std::error_code ignored;
    const bool is_folder = it->is_directory(ignored);
    if (hidden(it->path()) || (is_folder && fs::exists(it->path() / "compare.json", ignored))) {
      if (is_folder) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const fs::path rel = fs::relative(it->path(), root);
    const std::string name = rel.filename().string();
    const std::string folder = rel.has_parent_path() ? rel.parent_path().string() : ".";
    if (name == "trace.csv") {
      side.runs[folder].trace_csv = it->path();
    } else if (name == "metrics.json") {
      checkFormatVersion(readJson(it->path()), it->path());
      side.runs[folder].metrics_json = it->path();
    } else if (rel.extension() == ".png") {
      side.images.push_back(rel.string());
    }
  }
  if (ec) throw CompareError(root.string() + ": cannot be read: " + ec.message());
  if (!side.report && side.runs.empty())
    throw CompareError(root.string() +
                       ": neither a spacearm report (no summary.json) nor the output of spacearm "
                       "run (no trace.csv or metrics.json)");
  std::sort(side.images.begin(), side.images.end());
  return side;
}

}  // namespace spacearm::report::compare
