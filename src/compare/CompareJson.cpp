// compare.json.
#include "base/FormatVersion.h"
#include "compare/CompareOutput.h"

namespace spacearm::compare {

namespace {

nlohmann::json tolerance(const Tolerance& t) {
  return {{"rtol", t.rtol}, {"atol", t.atol}};
}

}  // namespace

nlohmann::json comparisonJson(const Comparison& c) {
  nlohmann::json j;
  j["format_version"] = base::kFormatVersion;
  j["baseline"] = c.baseline;
  j["new"] = c.changed;
  j["kind"] = c.kind;
  j["moved"] = c.moved();
  j["compared"] = {{"runs", c.runs_compared},
                   {"metrics", c.metrics_compared},
                   {"trace_columns", c.columns_compared},
                   {"claims", c.claims_compared},
                   {"images", c.images_compared}};
  j["tolerances"] = {
      {"numbers", tolerance(c.tolerances.numbers)},
      {"images",
       {{"max_channel", c.tolerances.images.max_channel}, {"share", c.tolerances.images.share}}}};
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : c.metrics)
    metrics.push_back({{"run", m.run},
                       {"metric", m.metric},
                       {"baseline", m.baseline},
                       {"new", m.changed},
                       {"tolerance", tolerance(m.tolerance)}});
  j["metrics"] = metrics;
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& k : c.columns)
    columns.push_back({{"run", k.run},
                       {"column", k.column},
                       {"max_abs_difference", k.max_abs_difference},
                       {"at_t", k.at_t},
                       {"max_abs_baseline", k.scale},
                       {"tolerance", tolerance(k.tolerance)}});
  j["trace_columns"] = columns;
  nlohmann::json grids = nlohmann::json::array();
  for (const auto& r : c.grids)
    grids.push_back({{"run", r.run},
                     {"baseline_rows", r.baseline_rows},
                     {"new_rows", r.changed_rows},
                     {"common_rows", r.common_rows}});
  j["time_grids"] = grids;
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& k : c.claims)
    claims.push_back({{"claim", k.claim},
                      {"baseline_verdict", k.baseline_verdict},
                      {"new_verdict", k.changed_verdict},
                      {"baseline_evidence", k.baseline_evidence},
                      {"new_evidence", k.changed_evidence}});
  j["claims"] = claims;
  nlohmann::json images = nlohmann::json::array();
  for (std::size_t i = 0; i < c.images.size(); ++i) {
    const ImageChange& m = c.images[i];
    nlohmann::json e = {{"path", m.path},
                        {"baseline_size", {m.baseline_width, m.baseline_height}},
                        {"new_size", {m.changed_width, m.changed_height}}};
    const ImageFiles f = imageFiles(i, m.path);
    e["baseline_copy"] = f.baseline;
    e["new_copy"] = f.changed;
    if (!m.resized()) {
      e["max_channel_difference"] = m.max_channel_difference;
      e["differing_pixels"] = m.differing_pixels;
      e["differing_share"] = m.differing_share;
      e["difference"] = f.difference;
    }
    images.push_back(e);
  }
  j["images"] = images;
  nlohmann::json one_sided = nlohmann::json::array();
  for (const auto& o : c.one_sided)
    one_sided.push_back(
        {{"what", o.what}, {"name", o.name}, {"only_in", o.in_baseline ? "baseline" : "new"}});
  j["one_side_only"] = one_sided;
  return j;
}

}  // namespace spacearm::compare
