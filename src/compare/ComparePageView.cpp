// A Comparison as the compare page shows it: its numbers in nine significant digits, its counts
// in words.
#include "compare/ComparePageView.h"

#include "compare/CompareOutput.h"

namespace spacearm::compare {

namespace {

std::string g(double x) {
  return valueText(x, 9);
}

DifferenceTable metricTable(const Comparison& c) {
  DifferenceTable t{"metrics", "Metrics", {"baseline", "new", "difference", "rtol", "atol"}, {}};
  for (const auto& m : c.metrics) {
    const bool numbers = m.baseline.is_number() && m.changed.is_number();
    t.rows.push_back({m.run,
                      m.metric,
                      {valueText(m.baseline, 9), valueText(m.changed, 9),
                       numbers ? g(m.changed.get<double>() - m.baseline.get<double>()) : "",
                       g(m.tolerance.rtol), g(m.tolerance.atol)},
                      numbers ? DifferenceStatus::beyond_tolerance : DifferenceStatus::changed});
  }
  return t;
}

DifferenceTable columnTable(const Comparison& c) {
  DifferenceTable t{"traces",
                    "Trace columns",
                    {"max |difference|", "at t (s)", "max |baseline|", "rtol", "atol"},
                    {}};
  for (const auto& k : c.columns)
    t.rows.push_back(
        {k.run,
         k.column,
         {g(k.max_abs_difference), g(k.at_t), g(k.scale), g(k.tolerance.rtol), g(k.tolerance.atol)},
         DifferenceStatus::beyond_tolerance});
  return t;
}

TextTable gridTable(const Comparison& c) {
  TextTable t{"Time grids that differ", {"run", "baseline rows", "new rows", "at the same t"}, {}};
  for (const auto& r : c.grids)
    t.rows.push_back({r.run, std::to_string(r.baseline_rows), std::to_string(r.changed_rows),
                      std::to_string(r.common_rows) + " (compared)"});
  return t;
}

TextTable oneSidedTable(const Comparison& c) {
  TextTable t{"Added or removed: counted as moved", {"only in", "what", "name"}, {}};
  for (const auto& o : c.one_sided)
    t.rows.push_back({o.in_baseline ? "baseline" : "new", o.what, o.name});
  return t;
}

MovedImage movedImage(std::size_t index, const ImageChange& m) {
  MovedImage out;
  out.path = m.path;
  const ImageFiles f = imageFiles(index, m.path);
  out.pictures = {{f.baseline, "baseline"}, {f.changed, "new"}};
  if (m.resized()) {
    out.status = DifferenceStatus::resized;
    out.summary = "size " + std::to_string(m.baseline_width) + " x " +
                  std::to_string(m.baseline_height) + " \u2192 " + std::to_string(m.changed_width) +
                  " x " + std::to_string(m.changed_height);
    return out;
  }
  out.summary = countOf(m.differing_pixels, "pixel", "pixels") + " (" + g(100 * m.differing_share) +
                " %) beyond the tolerance, largest channel difference " +
                std::to_string(m.max_channel_difference) +
                "; in the difference, red: beyond the tolerance, amber: within it";
  out.pictures.push_back({f.difference, "difference (amplified)"});
  return out;
}

std::string toleranceText(const ToleranceSettings& t) {
  return "numbers rtol " + g(t.numbers.rtol) + ", atol " + g(t.numbers.atol) +
         " (unless the metric's own); images: a pixel differs beyond a channel difference of " +
         std::to_string(t.images.max_channel) + ", an image moves beyond " +
         g(100 * t.images.share) + " % of its pixels";
}

}  // namespace

ComparePageView comparePageView(const Comparison& c) {
  ComparePageView v;
  v.baseline = c.baseline;
  v.changed = c.changed;
  v.kind = c.kind;
  v.moved = c.moved();
  v.compared = comparedText(c);
  v.tolerances = toleranceText(c.tolerances);
  v.metrics = metricTable(c);
  v.columns = columnTable(c);
  v.grids = gridTable(c);
  v.one_sided = oneSidedTable(c);
  for (const auto& k : c.claims)
    v.claims.push_back({k.claim,
                        {k.baseline_verdict, k.baseline_evidence},
                        {k.changed_verdict, k.changed_evidence}});
  for (std::size_t i = 0; i < c.images.size(); ++i) v.images.push_back(movedImage(i, c.images[i]));
  return v;
}

}  // namespace spacearm::compare
