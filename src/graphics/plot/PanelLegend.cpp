// A panel's legend entries from its series' names, and its data sampled along lines and bars.
#include "graphics/plot/PanelLegend.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "graphics/plot/Bars.h"

namespace spacearm::graphics::plot {

namespace {

LegendEntry fillEntry(const std::string& name, const Color& color) {
  LegendEntry e;
  e.kind = LegendEntry::Kind::Fill;
  e.name = name;
  e.color = color;
  return e;
}

}  // namespace

std::vector<LegendEntry> legendEntries(const Panel& p, const PanelLayout& pl) {
  std::vector<LegendEntry> out;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const auto& s = p.lines[i];
    if (!s.name.empty())
      out.push_back({LegendEntry::Kind::Line, s.name, pl.line_colors[i], s.dash, s.width,
                     MarkerShape::Circle, 5.0});
  }
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const auto& s = p.points[i];
    if (!s.name.empty())
      out.push_back({LegendEntry::Kind::Points, s.name, pl.point_colors[i], Dash::Solid, 1.0,
                     s.shape, s.size});
  }
  for (const auto& b : p.bands)
    if (!b.name.empty()) out.push_back(fillEntry(b.name, b.color));
  std::vector<std::string> seen;
  for (const auto& s : p.spans) {
    if (s.name.empty() || std::find(seen.begin(), seen.end(), s.name) != seen.end()) continue;
    seen.push_back(s.name);
    out.push_back(fillEntry(s.name, s.color));
  }
  if (p.bars)
    for (std::size_t i = 0; i < p.bars->series.size(); ++i)
      if (!p.bars->series[i].name.empty())
        out.push_back(fillEntry(p.bars->series[i].name, pl.bar_colors[i]));
  return out;
}

std::vector<Point> occupiedSamples(const Panel& p, const PanelLayout& pl) {
  std::vector<Point> out;
  const Rect clip = pl.plot;
  std::vector<Point> pts;
  for (const auto& s : p.lines) {
    pts.clear();
    for (std::size_t i = 0; i < s.x.size(); ++i) pts.push_back({pl.x(s.x[i]), pl.y(s.y[i])});
    samplePolyline(pts, 2.0, clip, out);
  }
  for (const auto& s : p.points)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const Point q{pl.x(s.x[i]), pl.y(s.y[i])};
      if (std::isfinite(q.x) && std::isfinite(q.y) && clip.contains(q)) out.push_back(q);
    }
  for (const auto& m : p.markers) {
    const double px = pl.x(m.x);
    const std::vector<Point> line = {{px, pl.plot.y}, {px, pl.plot.bottom()}};
    samplePolyline(line, 2.0, clip, out);
  }
  if (p.bars)  // a grid of samples 3 pt apart over each bar
    forEachBar(*p.bars, pl.x, pl.y, [&](const Rect& bar, std::size_t) {
      for (double yy = bar.y; yy <= bar.bottom(); yy += 3.0)
        for (double xx = bar.x; xx <= bar.right(); xx += 3.0)
          if (clip.contains({xx, yy})) out.push_back({xx, yy});
    });
  return out;
}

}  // namespace spacearm::graphics::plot
