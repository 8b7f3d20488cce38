// The trace comparison: rows matched by t, then the largest difference of each column.
#include "compare/TraceDifference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>

#include "compare/CompareError.h"

namespace spacearm::compare {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

double difference(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INFINITY;
  if (a == b) return 0;  // also equal infinities
  return std::fabs(a - b);
}

int indexOf(const TraceTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TraceTable parseTrace(const std::string& csv, const std::string& file) {
  TraceTable t;
  std::size_t start = 0, line_no = 0;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    const std::string line = csv.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (line.empty()) continue;
    // Counted before the line is split, so that a line of a million commas is not a million
    // strings.
    const std::size_t width =
        static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (t.names.empty()) {
      if (width > kMaxTraceColumns)
        throw CompareError(file + ":" + std::to_string(line_no) + ": " + std::to_string(width) +
                           " columns, over the " + std::to_string(kMaxTraceColumns) +
                           " a trace may have");
      t.names = split(line);
      // Columns are matched by name: a name twice would be compared with the wrong column.
      std::set<std::string> seen;
      for (const auto& name : t.names)
        if (!seen.insert(name).second)
          throw CompareError(file + ":" + std::to_string(line_no) + ": column '" + name +
                             "' is there twice");
      t.columns.resize(t.names.size());
      continue;
    }
    if (width != t.names.size())
      throw CompareError(file + ":" + std::to_string(line_no) + ": " + std::to_string(width) +
                         " cells, the header has " + std::to_string(t.names.size()));
    const std::vector<std::string> cells = split(line);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* stop = nullptr;
      const double x = std::strtod(cells[i].c_str(), &stop);
      if (cells[i].empty() || *stop != '\0')
        throw CompareError(file + ":" + std::to_string(line_no) + ": " + t.names[i] + ": '" +
                           cells[i] + "' is not a number");
      // Rows are matched by t: a NaN would break the ordering they are matched in.
      if (i == 0 && !std::isfinite(x))
        throw CompareError(file + ":" + std::to_string(line_no) + ": t: '" + cells[i] +
                           "' is not a finite time");
      t.columns[i].push_back(x);
    }
  }
  if (t.names.empty() || t.names.front() != "t")
    throw CompareError(file + ": not a trace (its first column is not t)");
  return t;
}

std::size_t compareTraces(const std::string& run, const TraceTable& baseline,
                          const TraceTable& changed, const ToleranceSettings& tolerances,
                          Comparison& out) {
  // (t, its occurrence) -> baseline row.
  std::map<std::pair<double, int>, std::size_t> baseline_rows;
  {
    std::map<double, int> seen;
    for (std::size_t r = 0; r < baseline.rows(); ++r) {
      const double t = baseline.columns[0][r];
      baseline_rows[{t, seen[t]++}] = r;
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> common;  // (baseline row, new row)
  {
    std::map<double, int> seen;
    for (std::size_t r = 0; r < changed.rows(); ++r) {
      const double t = changed.columns[0][r];
      const auto it = baseline_rows.find({t, seen[t]++});
      if (it != baseline_rows.end()) common.push_back({it->second, r});
    }
  }
  if (common.size() != baseline.rows() || common.size() != changed.rows())
    out.grids.push_back({run, baseline.rows(), changed.rows(), common.size()});

  std::size_t compared = 0;
  for (std::size_t i = 1; i < baseline.names.size(); ++i) {
    const std::string& name = baseline.names[i];
    const int j = indexOf(changed, name);
    if (j < 0) {
      out.one_sided.push_back({"trace column", run + ": " + name, true});
      continue;
    }
    ++compared;
    ColumnChange c;
    c.run = run;
    c.column = name;
    c.tolerance = tolerances.forColumn(name);
    bool first = true;
    for (const auto& [rb, rn] : common) {
      const double a = baseline.columns[i][rb];
      const double d = difference(a, changed.columns[j][rn]);
      if (std::isfinite(a)) c.scale = std::max(c.scale, std::fabs(a));
      if (first || d > c.max_abs_difference) {
        c.max_abs_difference = d;
        c.at_t = baseline.columns[0][rb];
        first = false;
      }
    }
    if (c.max_abs_difference > c.tolerance.atol + c.tolerance.rtol * c.scale)
      out.columns.push_back(c);
  }
  for (const std::string& name : changed.names)
    if (indexOf(baseline, name) < 0)
      out.one_sided.push_back({"trace column", run + ": " + name, false});
  return compared;
}

}  // namespace spacearm::compare
