// The terminal's table of what moved.
#include <cstdio>
#include <vector>

#include "base/JoinedText.h"
#include "compare/CompareOutput.h"

namespace spacearm::compare {

std::string valueText(const nlohmann::json& j, int digits) {
  if (j.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, j.get<double>());
    return buf;
  }
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

namespace {

std::string g(double x) {
  return valueText(x, 6);
}
std::string value(const nlohmann::json& j) {
  return valueText(j, 6);
}

void row(std::string& out, const std::string& what, const std::string& name,
         const std::string& detail) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "  %-13s ", what.c_str());
  out += buf + name + "  " + detail + "\n";
}

}  // namespace

std::string countOf(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string comparedText(const Comparison& c) {
  const std::vector<std::string> counts{
      countOf(c.runs_compared, "run", "runs"), countOf(c.metrics_compared, "metric", "metrics"),
      countOf(c.columns_compared, "trace column", "trace columns"),
      countOf(c.claims_compared, "claim", "claims"), countOf(c.images_compared, "image", "images")};
  return base::joined(counts, ", ") + " compared";
}

std::string comparisonText(const Comparison& c) {
  std::string out = "spacearm compare: " + c.baseline + " -> " + c.changed + ": ";
  const std::string compared = comparedText(c);
  if (!c.moved()) return out + "nothing moved beyond tolerance (" + compared + ")\n";
  out +=
      "moved: " + countOf(c.metrics.size(), "metric", "metrics") + ", " +
      countOf(c.columns.size() + c.grids.size(), "trace column or grid", "trace columns or grids") +
      ", " + countOf(c.claims.size(), "claim", "claims") + ", " +
      countOf(c.images.size(), "image", "images") + "; " +
      countOf(c.one_sided.size(), "entry", "entries") + " on one side only (" + compared + ")\n";
  for (const auto& m : c.metrics)
    row(out, "metric", m.run + ": " + m.metric, value(m.baseline) + " -> " + value(m.changed));
  for (const auto& k : c.columns)
    row(out, "trace column", k.run + ": " + k.column,
        "max |difference| " + g(k.max_abs_difference) + " at t = " + g(k.at_t) + " (tolerance " +
            g(k.tolerance.atol + k.tolerance.rtol * k.scale) + ")");
  for (const auto& r : c.grids)
    row(out, "time grid", r.run,
        std::to_string(r.baseline_rows) + " -> " + countOf(r.changed_rows, "row", "rows") + ", " +
            std::to_string(r.common_rows) + " at the same t");
  for (const auto& k : c.claims)
    row(out, "claim", "\"" + k.claim + "\"",
        (k.baseline_verdict.empty() ? "-" : k.baseline_verdict) + " -> " +
            (k.changed_verdict.empty() ? "-" : k.changed_verdict));
  for (const auto& i : c.images)
    row(out, "image", i.path,
        i.resized()
            ? std::to_string(i.baseline_width) + "x" + std::to_string(i.baseline_height) + " -> " +
                  std::to_string(i.changed_width) + "x" + std::to_string(i.changed_height)
            : countOf(i.differing_pixels, "pixel", "pixels") + " (" + g(100 * i.differing_share) +
                  " %) beyond " + std::to_string(c.tolerances.images.max_channel) +
                  ", max channel difference " + std::to_string(i.max_channel_difference));
  for (const auto& o : c.one_sided)
    row(out, o.in_baseline ? "only baseline" : "only new", o.what + " " + o.name, "");
  return out;
}

}  // namespace spacearm::compare
