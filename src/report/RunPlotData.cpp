// The read-out plots' columns of a run, decimated to a fixed number of rows.
#include "report/RunPlotData.h"

#include <string>
#include <vector>

#include "base/Base64.h"

namespace spacearm::report {

namespace {

struct PlotSpec {
  const char* title;
  const char* unit;
  std::vector<const char*> prefixes;  // per-joint columns <prefix><k>, or a column itself
  bool per_joint;
};

// As the run's figures: error (Fig. 10), torque (Fig. 11), sliding surfaces (Fig. 12), Lyapunov
// function (Fig. 13) and the base's attitude.
const std::vector<PlotSpec>& specs() {
  static const std::vector<PlotSpec> s = {
      {"Joint error e", "rad", {"e"}, true},         {"Controller torque u", "N·m", {"u"}, true},
      {"Sliding surface S", "rad/s", {"S"}, true},   {"Lyapunov function V", "", {"V"}, false},
      {"Base attitude", "rad", {"base_yaw"}, false},
  };
  return s;
}

// The trace's columns <prefix><k> for k = 2, 3, ... while they are there (the paper's numbering).
std::vector<std::string> jointColumns(const sim::Trace& trace, const std::string& prefix) {
  std::vector<std::string> out;
  for (int k = 2; trace.indexOf(prefix + std::to_string(k)) >= 0; ++k)
    out.push_back(prefix + std::to_string(k));
  return out;
}

std::string packed(const std::vector<double>& column, const std::vector<std::size_t>& rows) {
  std::vector<float> v;
  v.reserve(rows.size());
  for (std::size_t r : rows) v.push_back(static_cast<float>(column[r]));
  return base::base64Floats(v);
}

}  // namespace

nlohmann::json runPlotData(const sim::Trace& trace, std::size_t max_rows) {
  const std::size_t n = trace.rowCount();
  if (n == 0 || trace.indexOf("t") < 0 || max_rows < 2) return nlohmann::json();
  const std::size_t step = (n + max_rows - 2) / (max_rows - 1);
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < n; r += step) rows.push_back(r);
  if (rows.back() != n - 1) rows.push_back(n - 1);
  nlohmann::json plots = nlohmann::json::array();
  for (const PlotSpec& p : specs()) {
    std::vector<std::string> columns;
    for (const char* prefix : p.prefixes) {
      if (p.per_joint) {
        columns = jointColumns(trace, prefix);
      } else if (trace.indexOf(prefix) >= 0) {
        columns.push_back(prefix);
      }
    }
    if (columns.empty()) continue;
    nlohmann::json series = nlohmann::json::array();
    for (const std::string& c : columns)
      series.push_back({{"name", c}, {"values", packed(trace.column(c), rows)}});
    plots.push_back({{"title", p.title}, {"unit", p.unit}, {"series", series}});
  }
  if (plots.empty()) return nlohmann::json();
  return {{"t", packed(trace.column("t"), rows)},
          {"rows", {rows.front(), step, rows.back()}},
          {"plots", plots}};
}

}  // namespace spacearm::report
