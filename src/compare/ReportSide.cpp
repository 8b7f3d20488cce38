// Finding a side's runs and images, and refusing what is not a report of this format.
#include "compare/ReportSide.h"

#include <algorithm>

#include "base/FormatVersion.h"
#include "base/InputFile.h"
#include "compare/CompareError.h"

namespace spacearm::compare {

namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& file, std::size_t cap) {
  return parseJson(readText(file, cap), file.string());
}

const char* typeName(const nlohmann::json& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  return "an object";
}

[[noreturn]] void wrongType(const std::string& file, const std::string& pointer,
                            const char* expected, const nlohmann::json& got) {
  throw CompareError(file + ": " + pointer + ": expected " + expected + ", got " + typeName(got));
}

void checkFormatVersion(const nlohmann::json& j, const std::string& file) {
  const auto it = j.is_object() ? j.find("format_version") : j.end();
  if (!j.is_object() || it == j.end())
    throw CompareError(file +
                       ": no format_version (written by a spacearm before format versions, or "
                       "not spacearm's): make it again with this spacearm");
  if (!it->is_number_integer()) wrongType(file, "/format_version", "an integer", *it);
  if (*it != base::kFormatVersion)
    throw CompareError(file + ": format version " + it->dump() +
                       ", this spacearm compares format version " +
                       std::to_string(base::kFormatVersion) + ": make both with the same spacearm");
}

bool hidden(const fs::path& p) {
  const std::string name = p.filename().string();
  return !name.empty() && name[0] == '.';
}

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& file) {
  // Brackets outside strings, counted before nlohmann builds (and a walk recurses into) a tree.
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw CompareError(file + ": arrays and objects nested deeper than " +
                           std::to_string(kMaxJsonDepth) + " levels (at byte " + std::to_string(i) +
                           "); not a file spacearm wrote");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e999).
    throw CompareError(file + ": not JSON: " + e.what());
  }
}

void checkSummary(const nlohmann::json& summary, const std::string& file) {
  checkFormatVersion(summary, file);
  const auto claims = summary.find("claims");
  if (claims == summary.end()) return;
  if (!claims->is_array()) wrongType(file, "/claims", "an array", *claims);
  for (std::size_t i = 0; i < claims->size(); ++i) {
    const nlohmann::json& c = (*claims)[i];
    const std::string at = "/claims/" + std::to_string(i);
    if (!c.is_object()) wrongType(file, at, "an object", c);
    const auto text = c.find("claim");
    if (text == c.end()) throw CompareError(file + ": " + at + ": no \"claim\"");
    if (!text->is_string()) wrongType(file, at + "/claim", "a string", *text);
    for (const char* key : {"verdict", "evidence"}) {
      const auto it = c.find(key);
      if (it != c.end() && !it->is_string()) wrongType(file, at + "/" + key, "a string", *it);
    }
  }
}

void checkMetrics(const nlohmann::json& metrics, const std::string& file) {
  checkFormatVersion(metrics, file);
}

std::string readText(const fs::path& file, std::size_t cap) {
  try {
    return base::readInputFile(file, cap);
  } catch (const base::InputFileError& e) {
    throw CompareError(e.what());
  }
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
  // Anything by that name is read (a pipe or a device so named is refused, not passed over).
  if (fs::exists(fs::symlink_status(summary, ec))) {
    nlohmann::json s = readJson(summary, kMaxSummaryBytes);
    checkSummary(s, summary.string());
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
    if (is_folder) continue;
    const fs::path rel = fs::relative(it->path(), root);
    const std::string name = rel.filename().string();
    const std::string folder = rel.has_parent_path() ? rel.parent_path().string() : ".";
    const bool ours = name == "trace.csv" || name == "metrics.json" || rel.extension() == ".png";
    if (!ours) continue;
    // A pipe, a device or a dangling link under one of the names compare reads: refused now.
    if (!it->is_regular_file(ignored)) readText(it->path(), 0);
    if (name == "trace.csv") {
      side.runs[folder].trace_csv = it->path();
    } else if (name == "metrics.json") {
      checkMetrics(readJson(it->path(), kMaxMetricsBytes), it->path().string());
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

}  // namespace spacearm::compare
