// The compare page and its files: the view turned into the template's context, the moved images.
#include <cctype>

#include "base/BuildInfo.h"
#include "base/PageTemplate.h"
#include "compare/CompareOutput.h"
#include "compare/ComparePageView.h"
#include "graphics/raster/Png.h"

namespace spacearm::compare {

namespace {

using nlohmann::json;

json statusJson(DifferenceStatus s) {
  switch (s) {
    case DifferenceStatus::beyond_tolerance:
      return {{"text", "moved"}, {"class", "fails"}};
    case DifferenceStatus::changed:
      return {{"text", "changed"}, {"class", "fails"}};
    case DifferenceStatus::resized:
      return {{"text", "resized"}, {"class", "fails"}};
  }
  return nullptr;
}

// A section that has rows, or null: the template leaves it out. The rows of one run in a row
// group under the run's name, so that a row names only its metric or column.
json tableJson(const DifferenceTable& t) {
  if (t.rows.empty()) return nullptr;
  json groups = json::array();
  for (const auto& r : t.rows) {
    if (groups.empty() || groups.back()["run"] != r.run)
      groups.push_back({{"run", r.run}, {"rows", json::array()}});
    groups.back()["rows"].push_back(
        {{"name", r.name}, {"values", r.values}, {"status", statusJson(r.status)}});
  }
  return {{"id", t.id},
          {"title", t.title},
          {"headers", t.headers},
          {"span", t.headers.size() + 2},
          {"groups", groups}};
}

// The partial "table"'s context: {"title", "headers", "rows": [{"cells"}]}.
json textTableJson(const TextTable& t) {
  if (t.rows.empty()) return nullptr;
  json rows = json::array();
  for (const auto& cells : t.rows) rows.push_back({{"cells", cells}});
  return {{"title", t.title}, {"headers", t.headers}, {"rows", rows}};
}

// A claims-audit verdict as the report's badges show it.
json verdictJson(const SideVerdict& v) {
  if (v.verdict.empty()) return nullptr;
  const char* badge = v.verdict == "holds"               ? "holds"
                      : v.verdict == "holds with caveat" ? "caveat"
                      : v.verdict == "does not hold"     ? "fails"
                                                         : "";
  return {{"verdict", v.verdict}, {"evidence", v.evidence}, {"class", badge}};
}

json imageJson(const MovedImage& m) {
  json pictures = json::array();
  for (const auto& p : m.pictures) pictures.push_back({{"src", p.src}, {"caption", p.caption}});
  return {{"path", m.path},
          {"status", statusJson(m.status)},
          {"summary", m.summary},
          {"pictures", pictures}};
}

// The template's context: the view's strings, the sections it has, nothing computed here.
json pageContext(const ComparePageView& v) {
  json claims = json::array();
  for (const auto& k : v.claims)
    claims.push_back({{"claim", k.claim},
                      {"baseline", verdictJson(k.baseline)},
                      {"changed", verdictJson(k.changed)}});
  json images = json::array();
  for (const auto& m : v.images) images.push_back(imageJson(m));
  json context = {{"title", "spacearm compare"},
                  {"version", base::kBuildVersion},
                  {"baseline", v.baseline},
                  {"changed", v.changed},
                  {"kind", v.kind},
                  {"moved", v.moved},
                  {"compared", v.compared},
                  {"tolerances", v.tolerances},
                  {"metrics", tableJson(v.metrics)},
                  {"columns", tableJson(v.columns)},
                  {"grids", textTableJson(v.grids)},
                  {"traces", !v.columns.rows.empty() || !v.grids.rows.empty()},
                  {"claims", v.claims.empty() ? json(nullptr) : json{{"rows", claims}}},
                  {"images", v.images.empty() ? json(nullptr) : json{{"list", images}}},
                  {"one_sided", textTableJson(v.one_sided)}};
  return context;
}

std::string fileStem(const std::string& path) {
  std::string s = path.size() > 4 ? path.substr(0, path.size() - 4) : path;  // no ".png"
  for (char& ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-'))
      ch = '-';
  return s;
}

}  // namespace

std::string comparePage(const ComparePageView& view) {
  return base::PageTemplate("compare.html.mustache").render(pageContext(view));
}

ImageFiles imageFiles(std::size_t index, const std::string& path) {
  const std::string base = "images/" + std::to_string(index + 1) + "-" + fileStem(path);
  return {base + "-baseline.png", base + "-new.png", base + "-difference.png"};
}

std::vector<std::string> comparisonEntries() {
  return {"index.html", "compare.json", "images"};
}

std::vector<std::pair<std::string, std::string>> comparisonFiles(const Comparison& c) {
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t i = 0; i < c.images.size(); ++i) {
    const ImageChange& m = c.images[i];
    const ImageFiles f = imageFiles(i, m.path);
    files.emplace_back(f.baseline, m.baseline_png);
    files.emplace_back(f.changed, m.changed_png);
    if (!m.resized()) files.emplace_back(f.difference, graphics::raster::encodePng(m.difference));
  }
  files.emplace_back("compare.json", comparisonJson(c).dump(2) + "\n");
  files.emplace_back("index.html", comparePage(comparePageView(c)));
  return files;
}

}  // namespace spacearm::compare
