// Writing the runs table as CSV.
#include "sweep/SweepCsv.h"

#include <cstdio>

#include "base/QuotedText.h"
#include "sim/Trace.h"

namespace spacearm::sweep {

namespace {

// A text cell: never a formula to a spreadsheet (a reason may quote a file's text), then quoted.
std::string field(const std::string& text) {
  const std::string s = base::spreadsheetSafe(text);
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(const std::optional<double>& x) {
  return x ? sim::formatNumber(*x) : std::string();
}

}  // namespace

std::string runsCsv(const SweepData& data, bool with_wall_times) {
  std::string out = "run,controller,seed";
  for (const auto& c : data.columns.draws) out += "," + field(c);
  for (const auto& c : data.columns.metrics) out += "," + field(c);
  out += std::string(",status,reason,steps") + (with_wall_times ? ",wall_s" : "") + "\n";
  for (const RunRow& r : data.rows) {
    char seed[24];
    std::snprintf(seed, sizeof seed, "%016llx", static_cast<unsigned long long>(r.seed));
    out += std::to_string(r.run) + "," + field(r.controller) + "," + seed;
    for (double x : r.draws) out += "," + number(x);
    for (const auto& x : r.metrics) out += "," + number(x);
    out += std::string(",") + (r.ok ? "ok" : "failed") + "," + field(r.reason) + "," +
           std::to_string(r.steps) +
           (with_wall_times ? "," + sim::formatNumber(r.wall_s) : std::string()) + "\n";
  }
  return out;
}

}  // namespace spacearm::sweep
