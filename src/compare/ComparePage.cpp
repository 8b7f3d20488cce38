// The compare page: what moved, each moved image as baseline, new and difference side by side.
#include <cctype>
#include <cstdio>

#include "base/EmbeddedResources.h"
#include "compare/CompareOutput.h"
#include "graphics/raster/Png.h"

namespace spacearm::compare {

namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string g(double x) {
  return valueText(x, 9);
}
std::string value(const nlohmann::json& j) {
  return valueText(j, 9);
}

std::string cell(const std::string& s) {
  return "<td>" + escaped(s) + "</td>";
}

std::string head(std::initializer_list<const char*> names) {
  std::string out = "<thead><tr>";
  for (const char* n : names) out += std::string("<th>") + n + "</th>";
  return out + "</tr></thead>";
}

std::string figure(const std::string& src, const std::string& caption) {
  return "<figure><img src=\"" + escaped(src) + "\" alt=\"" + escaped(caption) + "\"><figcaption>" +
         escaped(caption) + "</figcaption></figure>\n";
}

std::string page(const Comparison& c) {
  const std::string style(base::embeddedResource("assets/style.css").value_or(""));
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>spacearm compare</title>\n<style>\n" +
      style + "</style>\n</head>\n<body>\n";
  h += "<header class=\"masthead\"><div class=\"wrap\">\n<h1>spacearm compare</h1>\n";
  h += "<p class=\"subtitle\">Baseline <code>" + escaped(c.baseline) + "</code>, new <code>" +
       escaped(c.changed) + "</code> (" + escaped(c.kind) + ")</p>\n";
  h += std::string("<p class=\"meta\">") +
       (c.moved() ? "<span class=\"badge fails\">moved</span>"
                  : "<span class=\"badge holds\">within tolerance</span>") +
       " " + countOf(c.runs_compared, "run", "runs") + ", " +
       countOf(c.metrics_compared, "metric", "metrics") + ", " +
       countOf(c.columns_compared, "trace column", "trace columns") + ", " +
       countOf(c.claims_compared, "claim", "claims") + ", " +
       countOf(c.images_compared, "image", "images") + " compared; numbers rtol " +
       g(c.tolerances.numbers.rtol) + ", atol " + g(c.tolerances.numbers.atol) +
       " (unless the metric's own); images: a pixel differs "
       "beyond a channel difference of " +
       std::to_string(c.tolerances.images.max_channel) + ", an image moves beyond " +
       g(100 * c.tolerances.images.share) +
       " % of its pixels</p>\n</div></header>\n<main class=\"wrap\">\n";
  if (!c.moved()) h += "<p class=\"none\">Nothing moved beyond tolerance.</p>\n";
  if (!c.metrics.empty()) {
    h += "<section id=\"metrics\"><h2>Metrics</h2><div class=\"table-scroll\"><table "
         "class=\"numeric\">" +
         std::string(head({"run", "metric", "baseline", "new", "difference", "rtol", "atol"})) +
         "<tbody>\n";
    for (const auto& m : c.metrics) {
      const bool numbers = m.baseline.is_number() && m.changed.is_number();
      h += "<tr>" + cell(m.run) + cell(m.metric) + cell(value(m.baseline)) +
           cell(value(m.changed)) +
           cell(numbers ? g(m.changed.get<double>() - m.baseline.get<double>()) : "") +
           cell(g(m.tolerance.rtol)) + cell(g(m.tolerance.atol)) + "</tr>\n";
    }
    h += "</tbody></table></div></section>\n";
  }
  if (!c.columns.empty() || !c.grids.empty()) {
    h += "<section id=\"traces\"><h2>Trace columns</h2><div class=\"table-scroll\"><table "
         "class=\"numeric\">" +
         std::string(head(
             {"run", "column", "max |difference|", "at t (s)", "max |baseline|", "rtol", "atol"})) +
         "<tbody>\n";
    for (const auto& k : c.columns)
      h += "<tr>" + cell(k.run) + cell(k.column) + cell(g(k.max_abs_difference)) + cell(g(k.at_t)) +
           cell(g(k.scale)) + cell(g(k.tolerance.rtol)) + cell(g(k.tolerance.atol)) + "</tr>\n";
    h += "</tbody></table></div>\n";
    for (const auto& r : c.grids)
      h += "<p class=\"note\">" + escaped(r.run) +
           ": the time grids differ: " + countOf(r.baseline_rows, "row", "rows") +
           " in the baseline, " + std::to_string(r.changed_rows) + " in the new, " +
           std::to_string(r.common_rows) + " at the same t (compared).</p>\n";
    h += "</section>\n";
  }
  if (!c.claims.empty()) {
    h += "<section id=\"claims\"><h2>Claims</h2><table class=\"plain\">" +
         std::string(head({"claim", "baseline", "new"})) + "<tbody>\n";
    for (const auto& k : c.claims)
      h += "<tr>" + cell(k.claim) + "<td>" + escaped(k.baseline_verdict) + "<br>" +
           escaped(k.baseline_evidence) + "</td><td>" + escaped(k.changed_verdict) + "<br>" +
           escaped(k.changed_evidence) + "</td></tr>\n";
    h += "</tbody></table></section>\n";
  }
  if (!c.images.empty()) {
    h += "<section id=\"images\"><h2>Images</h2>\n";
    for (std::size_t i = 0; i < c.images.size(); ++i) {
      const ImageChange& m = c.images[i];
      const ImageFiles f = imageFiles(i, m.path);
      h += "<h3><code>" + escaped(m.path) + "</code></h3>\n<p class=\"lead\">";
      if (m.resized())
        h += "size " + std::to_string(m.baseline_width) + "x" + std::to_string(m.baseline_height) +
             " &rarr; " + std::to_string(m.changed_width) + "x" + std::to_string(m.changed_height);
      else
        h += countOf(m.differing_pixels, "pixel", "pixels") + " (" + g(100 * m.differing_share) +
             " %) beyond the tolerance, largest channel difference " +
             std::to_string(m.max_channel_difference) +
             "; in the difference, red: beyond the tolerance, amber: within it";
      h += "</p>\n<div class=\"figures\">\n" + figure(f.baseline, "baseline") +
           figure(f.changed, "new");
      if (!m.resized()) h += figure(f.difference, "difference (amplified)");
      h += "</div>\n";
    }
    h += "</section>\n";
  }
  if (!c.one_sided.empty()) {
    h += "<section id=\"one-side\"><h2>On one side only</h2><table class=\"plain\">" +
         std::string(head({"only in", "what", "name"})) + "<tbody>\n";
    for (const auto& o : c.one_sided)
      h += "<tr>" + cell(o.in_baseline ? "baseline" : "new") + cell(o.what) + cell(o.name) +
           "</tr>\n";
    h += "</tbody></table></section>\n";
  }
  h += "<p class=\"table-note\">Details: <a href=\"compare.json\">compare.json</a></p>\n";
  return h + "</main>\n</body>\n</html>\n";
}

std::string fileStem(const std::string& path) {
  std::string s = path.size() > 4 ? path.substr(0, path.size() - 4) : path;  // no ".png"
  for (char& ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-'))
      ch = '-';
  return s;
}

}  // namespace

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
  files.emplace_back("index.html", page(c));
  return files;
}

}  // namespace spacearm::compare
