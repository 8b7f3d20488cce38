// Layout: ranges, ticks that fit, aligned plot areas, colour bars, marker labels and legends.
#include "report/plot/Layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "report/plot/Style.h"
#include "report/plot/Text.h"
#include "report/plot/TextFormat.h"

namespace spacearm::plot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const Range& r) {
    if (r.empty()) return;
    add(r.lo);
    add(r.hi);
  }
  bool empty() const { return !(lo <= hi); }
};

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("figure: " + what);
}

void validate(const Figure& f) {
  check(!f.panels.empty(), "a figure needs at least one panel");
  check(std::isfinite(f.width) && f.width >= 120.0, "width must be at least 120 pt");
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    const std::string at = "panel " + std::to_string(i) + ": ";
    check(std::isfinite(p.height) && p.height >= 60.0, at + "height must be at least 60 pt");
    for (const auto& s : p.lines) check(s.x.size() == s.y.size(), at + "line x and y sizes differ");
    for (const auto& s : p.points)
      check(s.x.size() == s.y.size(), at + "points x and y sizes differ");
    check(!(p.heatmap && p.bars), at + "a panel is a heat map or a bar chart, not both");
    if (p.heatmap) {
      const HeatMap& h = *p.heatmap;
      check(h.nx > 0 && h.ny > 0 && h.values.size() == h.nx * h.ny,
            at + "heat map values must be nx * ny");
      check(std::isfinite(h.x0) && std::isfinite(h.x1) && std::isfinite(h.y0) &&
                std::isfinite(h.y1) && h.x1 > h.x0 && h.y1 > h.y0,
            at + "heat map extent must be finite with x1 > x0, y1 > y0");
    }
    if (p.bars) {
      check(!p.bars->categories.empty(), at + "a bar chart needs categories");
      for (const auto& s : p.bars->series)
        check(s.values.size() == p.bars->categories.size(),
              at + "each bar series needs one value per category");
    }
    for (const auto& m : {p.x.min, p.x.max, p.y.min, p.y.max})
      check(!m || std::isfinite(*m), at + "axis limits must be finite");
  }
}

Range dataX(const Panel& p) {
  Range r;
  if (p.bars) {
    r.add(-0.5);
    r.add(static_cast<double>(p.bars->categories.size()) - 0.5);
    return r;
  }
  if (p.heatmap) {
    r.add(p.heatmap->x0);
    r.add(p.heatmap->x1);
    return r;
  }
  for (const auto& s : p.lines)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) r.add(s.x[i]);
  for (const auto& s : p.points)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) r.add(s.x[i]);
  for (const auto& m : p.markers) r.add(m.x);
  if (r.empty())
    for (const auto& s : p.spans) r.add(s.x0), r.add(s.x1);
  return r;
}

Range dataY(const Panel& p) {
  Range r;
  if (p.heatmap) {
    r.add(p.heatmap->y0);
    r.add(p.heatmap->y1);
    return r;
  }
  if (p.bars) {
    r.add(0.0);
    for (const auto& s : p.bars->series)
      for (double v : s.values) r.add(v);
  }
  for (const auto& s : p.lines)
    for (std::size_t i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.x[i])) r.add(s.y[i]);
  for (const auto& s : p.points)
    for (std::size_t i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.x[i])) r.add(s.y[i]);
  for (const auto& b : p.bands) r.add(b.y0), r.add(b.y1);
  for (const auto& h : p.hlines) r.add(h.y);
  return r;
}

// The axis range: explicit limits as given, automatic ones from the data with a margin.
std::pair<double, double> resolveRange(Range r, const Axis& axis, double margin_lo,
                                       double margin_hi) {
  double lo = r.empty() ? 0.0 : r.lo;
  double hi = r.empty() ? 1.0 : r.hi;
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  if (axis.min && axis.max) check(hi > lo, "axis max must be above axis min");
  if (hi < lo) {  // one explicit limit beyond all data
    if (axis.min) hi = lo + std::max(1.0, std::abs(lo) * 0.1);
    if (axis.max) lo = hi - std::max(1.0, std::abs(hi) * 0.1);
  }
  const double scale = std::max({1e-300, std::abs(lo), std::abs(hi)});
  if (hi - lo <= 1e-12 * scale) {
    const double d = (lo == 0.0) ? 1.0 : std::abs(lo) * 0.1;
    if (!axis.min) lo -= d;
    if (!axis.max) hi += d;
  }
  const double span = hi - lo;
  if (!axis.min) lo -= margin_lo * span;
  if (!axis.max) hi += margin_hi * span;
  return {lo, hi};
}

// The best ticks inside [lo, hi] over `length` pt: about one per 85 pt across or 42 pt up,
// fewer while labels would touch (the legibility part of Talbot et al., done by search).
AxisLayout axisTicks(double lo, double hi, double length, bool vertical, const Text& text) {
  const TextStyle ts = style::tickLabel();
  const int m0 = std::clamp(static_cast<int>(std::lround(length / (vertical ? 42.0 : 85.0))), 3,
                            vertical ? 9 : 10);
  AxisLayout out{lo, hi, {}, {}};
  for (int m = m0; m >= 2; --m) {
    TickOptions inside;
    inside.only_inside = true;
    TickSet t = extendedTicks(lo, hi, m, inside).within(lo, hi);
    for (int extra = 1; t.values.size() < 2 && extra <= 6; ++extra)
      t = extendedTicks(lo, hi, m + extra, inside).within(lo, hi);
    TickLabels l = labelTicks(t);
    bool fits = true;
    const double per = length / (hi - lo);
    for (std::size_t i = 1; i < t.values.size() && fits; ++i) {
      const double gap = (t.values[i] - t.values[i - 1]) * per;
      const double need =
          vertical ? text.height(ts) + 2.0
                   : (text.width(l.labels[i - 1], ts) + text.width(l.labels[i], ts)) / 2.0 + 8.0;
      fits = gap >= need;
    }
    out.ticks = std::move(t);
    out.labels = std::move(l);
    if (fits) break;
  }
  return out;
}

double maxWidth(const std::vector<std::string>& labels, const Text& text, const TextStyle& ts) {
  double w = 0.0;
  for (const auto& s : labels) w = std::max(w, text.width(s, ts));
  return w;
}

// The colour range of a heat map: as given, else the finite min and max.
std::pair<double, double> colorRange(const HeatMap& h) {
  Range r;
  for (double v : h.values) r.add(v);
  double lo = h.vmin ? *h.vmin : (r.empty() ? 0.0 : r.lo);
  double hi = h.vmax ? *h.vmax : (r.empty() ? 1.0 : r.hi);
  check(std::isfinite(lo) && std::isfinite(hi), "heat map vmin/vmax must be finite");
  if (h.vmin && h.vmax) check(hi > lo, "heat map vmax must be above vmin");
  if (hi <= lo) {
    const double d = lo == 0.0 ? 0.5 : std::abs(lo) * 0.05;
    if (!h.vmin) lo -= d;
    if (!h.vmax || hi <= lo) hi = lo + 2 * d;
  }
  return {lo, hi};
}

struct Work {  // per panel, between the passes
  bool rotated = false;
  double y_lo = 0, y_hi = 1, x_lo = 0, x_hi = 1;
  double right_extra = 0.0;  // colour bar
  double legend_w = 0.0, legend_h = 0.0;
  bool force_outside = false;
  int marker_rows = 0;
  double below = 0.0;  // decorations under the plot area
};

LegendEntry fillEntry(const std::string& name, const Color& color) {
  LegendEntry e;
  e.kind = LegendEntry::Kind::Fill;
  e.name = name;
  e.color = color;
  return e;
}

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

// What the data covers on the page: the samples a legend box is checked against.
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
  if (p.bars) {
    const auto& b = *p.bars;
    const std::size_t ns = std::max<std::size_t>(1, b.series.size());
    const double bw = style::kBarGroup / static_cast<double>(ns);
    for (std::size_t c = 0; c < b.categories.size(); ++c)
      for (std::size_t s = 0; s < b.series.size(); ++s) {
        const double v = b.series[s].values[c];
        if (!std::isfinite(v)) continue;
        const double x0 = pl.x(c - style::kBarGroup / 2 + s * bw),
                     x1 = pl.x(c - style::kBarGroup / 2 + (s + 1) * bw);
        const double y0 = std::min(pl.y(0.0), pl.y(v)), y1 = std::max(pl.y(0.0), pl.y(v));
        for (double yy = y0; yy <= y1; yy += 3.0)
          for (double xx = x0; xx <= x1; xx += 3.0)
            if (clip.contains({xx, yy})) out.push_back({xx, yy});
      }
  }
  return out;
}

double markerRowHeight(const Text& text) {
  return text.height(style::markerLabel()) + 2.0;
}

// Labels of the markers in rows above plot; returns how many rows they took (at most
// max_rows: what does not fit goes in the top row).
int placeMarkerLabels(const Panel& p, const LinearMap& x, const Rect& plot, const Text& text,
                      int max_rows, std::vector<MarkerLabel>& out) {
  const TextStyle ts = style::markerLabel();
  const double h = markerRowHeight(text);
  out.clear();
  int used = 0;
  std::vector<MarkerLabel> placed;
  for (const auto& m : p.markers) {
    MarkerLabel ml;
    const double px = x(m.x);
    if (m.label.empty() || !std::isfinite(px) || px < plot.x - 0.5 || px > plot.right() + 0.5) {
      out.push_back(ml);
      continue;
    }
    const double w = text.width(m.label, ts) + 4.0;
    const double bx = std::clamp(px - w / 2.0, plot.x, std::max(plot.x, plot.right() - w));
    for (ml.row = 0; ml.row < max_rows; ++ml.row) {
      ml.box = {bx, plot.y - 1.0 - (ml.row + 1) * h, w, h};
      const bool clash = std::any_of(placed.begin(), placed.end(), [&](const MarkerLabel& o) {
        const Rect wide{o.box.x - 4.0, o.box.y, o.box.w + 8.0, o.box.h};
        return wide.intersects(ml.box);
      });
      if (!clash) break;
    }
    if (ml.row == max_rows) {
      ml.row = max_rows - 1;
      ml.box.y = plot.y - 1.0 - max_rows * h;
    }
    used = std::max(used, ml.row + 1);
    placed.push_back(ml);
    out.push_back(ml);
  }
  return used;
}

constexpr int kMaxMarkerRows = 6;

// The figure title in lines that fit `room`: greedy word wrap at the title size, at most two
// lines; if it still does not fit, smaller type (down to 8 pt).
std::pair<TextStyle, std::vector<std::string>> wrapTitle(const std::string& title, double room,
                                                         const Text& text) {
  std::vector<std::string> words;
  {
    std::string w;
    for (char c : sanitizeUtf8(title)) {
      if (c == ' ') {
        if (!w.empty()) words.push_back(w);
        w.clear();
      } else {
        w.push_back(c);
      }
    }
    if (!w.empty()) words.push_back(w);
  }
  TextStyle ts = style::title();
  std::vector<std::string> lines;
  for (; ts.size >= 8.0; ts.size -= 0.5) {
    lines.clear();
    std::string line;
    bool fits = true;
    for (const auto& w : words) {
      const std::string longer = line.empty() ? w : line + " " + w;
      if (line.empty() || text.width(longer, ts) <= room) {
        line = longer;
      } else {
        lines.push_back(line);
        line = w;
      }
      fits = fits && text.width(line, ts) <= room;
    }
    if (!line.empty()) lines.push_back(line);
    if (fits && lines.size() <= 2) break;
  }
  return {ts, lines};
}

}  // namespace

FigureLayout layoutFigure(const Figure& fig, const Fonts& fonts) {
  validate(fig);
  Measurer measurer(fonts);
  const Text& text = measurer.text();
  const std::size_t n = fig.panels.size();
  const TextStyle tick = style::tickLabel(), axis = style::axisLabel();

  FigureLayout out;
  out.width = fig.width;
  double cursor = style::kPad;
  if (!fig.title.empty()) {
    std::tie(out.title_style, out.title_lines) =
        wrapTitle(fig.title, fig.width - 2 * style::kPad, text);
    cursor += static_cast<double>(out.title_lines.size()) * text.height(out.title_style) +
              style::kTitleGap;
  }
  out.panels.resize(n);
  std::vector<Work> work(n);

  Range shared;
  double shared_margin = style::kMargin;  // none if any panel is a heat map or bars
  if (fig.share_x)
    for (const auto& p : fig.panels) {
      shared.add(dataX(p));
      if (p.heatmap || p.bars) shared_margin = 0.0;
    }
  const Panel& bottom = fig.panels.back();

  // The vertical placement of panel i (from its slot, decorations and marker rows), its y
  // axis and colour bar axis; returns the left margin its y labels need.
  const auto vertical = [&](std::size_t i) {
    const Panel& p = fig.panels[i];
    PanelLayout& pl = out.panels[i];
    Work& wk = work[i];
    double above = style::kPanelTopGap + wk.marker_rows * markerRowHeight(text);
    if (!p.title.empty()) above += text.height(style::panelTitle()) + style::kPanelTitleGap;
    // A "×10ⁿ" factor of the y axis needs a line above the plot when there is no title line.
    for (int attempt = 0; attempt < 2; ++attempt) {
      pl.plot.y = std::round(pl.slot.y + above);
      pl.plot.h = std::round(pl.slot.bottom() - wk.below) - pl.plot.y;
      pl.title_bottom = pl.plot.y - wk.marker_rows * markerRowHeight(text) - style::kPanelTitleGap;
      check(pl.plot.h >= 20.0, "panel " + std::to_string(i) + " is too short for its labels");
      pl.y_axis = axisTicks(wk.y_lo, wk.y_hi, pl.plot.h, true, text);
      if (pl.y_axis.labels.scale_exp == 0 || !p.title.empty() || wk.marker_rows > 0 || attempt == 1)
        break;
      above += text.height(tick) + 2.0;
    }
    if (p.heatmap) {
      pl.colorbar_axis = axisTicks(pl.vmin, pl.vmax, pl.plot.h, true, text);
      wk.right_extra = style::kColorbarGap + style::kColorbarWidth + style::kTickLength +
                       style::kTickGap + maxWidth(pl.colorbar_axis.labels.labels, text, tick);
      if (!p.heatmap->colorbar_label.empty())
        wk.right_extra += style::kLabelGap + text.height(axis);
      if (pl.colorbar_axis.labels.scale_exp != 0)
        wk.right_extra = std::max(
            wk.right_extra,
            style::kColorbarGap + text.width(scaleSuffix(pl.colorbar_axis.labels.scale_exp), tick));
    }
    double l = style::kPad + maxWidth(pl.y_axis.labels.labels, text, tick) + style::kTickGap +
               style::kTickLength;
    if (!p.y.label.empty()) l += text.height(axis) + style::kLabelGap;
    return l;
  };

  // Pass 1: slots, ranges, colours, legend sizes, first vertical placement.
  double left = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = fig.panels[i];
    PanelLayout& pl = out.panels[i];
    Work& wk = work[i];
    pl.slot = {0.0, cursor, fig.width, p.height};
    cursor += p.height;

    pl.x_tick_labels = !fig.share_x || i + 1 == n;
    const Axis& xa = fig.share_x ? bottom.x : p.x;
    pl.x_label = pl.x_tick_labels && !xa.label.empty();

    double tick_h = text.height(tick);
    if (p.bars) {
      pl.category_labels.clear();
      for (const auto& c : p.bars->categories) pl.category_labels.push_back(sanitizeUtf8(c));
      const double est_w = (fig.width - 120.0) / static_cast<double>(p.bars->categories.size());
      wk.rotated = maxWidth(pl.category_labels, text, tick) + 6.0 > est_w;
      if (wk.rotated)
        tick_h = maxWidth(pl.category_labels, text, tick) * std::sin(style::kBarLabelAngle) +
                 text.height(tick) * std::cos(style::kBarLabelAngle);
    }
    pl.x_labels_rotated = wk.rotated;
    wk.below = style::kTickLength;
    if (pl.x_tick_labels) wk.below += style::kTickGap + tick_h;
    if (pl.x_label) wk.below += style::kLabelGap + text.height(axis);
    wk.below += (i + 1 == n) ? style::kPad : (fig.share_x ? style::kSharedGap : 14.0);

    {
      const Range xr = fig.share_x ? shared : dataX(p);
      const double m = fig.share_x ? shared_margin : ((p.heatmap || p.bars) ? 0.0 : style::kMargin);
      std::tie(wk.x_lo, wk.x_hi) = resolveRange(xr, xa, m, m);
    }
    {
      const Range yr = dataY(p);
      double mlo = style::kMargin, mhi = style::kMargin;
      if (p.heatmap) mlo = mhi = 0.0;
      if (p.bars) {
        mlo = (yr.lo < 0.0) ? 0.06 : 0.0;
        mhi = (yr.hi > 0.0) ? 0.06 : 0.0;
      }
      std::tie(wk.y_lo, wk.y_hi) = resolveRange(yr, p.y, mlo, mhi);
    }
    if (p.heatmap) std::tie(pl.vmin, pl.vmax) = colorRange(*p.heatmap);
    // A first guess of the marker label rows, on a plot of about the final width.
    {
      const Rect est{style::kPad + 60.0, 0.0, fig.width - 2 * style::kPad - 80.0, 100.0};
      std::vector<MarkerLabel> scratch;
      wk.marker_rows = placeMarkerLabels(p, LinearMap{wk.x_lo, wk.x_hi, est.x, est.right()}, est,
                                         text, kMaxMarkerRows, scratch);
    }
    left = std::max(left, vertical(i));

    // Colours: explicit, else the Okabe-Ito cycle over the panel's lines and then its points.
    std::size_t next = 0;
    pl.line_colors.clear();
    for (const auto& s : p.lines)
      pl.line_colors.push_back(s.color ? *s.color : seriesColor(next++));
    pl.point_colors.clear();
    for (const auto& s : p.points)
      pl.point_colors.push_back(s.color ? *s.color : seriesColor(next++));
    pl.bar_colors.clear();
    if (p.bars)
      for (std::size_t k = 0; k < p.bars->series.size(); ++k)
        pl.bar_colors.push_back(p.bars->series[k].color ? *p.bars->series[k].color
                                                        : seriesColor(k));

    pl.legend_entries = legendEntries(p, pl);
    if (!pl.legend_entries.empty()) {
      const TextStyle ls = style::legend();
      const double row = std::max(text.height(ls), 10.0);
      double tw = 0.0;
      for (const auto& e : pl.legend_entries) tw = std::max(tw, text.width(e.name, ls));
      wk.legend_w = std::ceil(2 * style::kLegendPad + style::kLegendSample + 6.0 + tw);
      const auto rows = static_cast<double>(pl.legend_entries.size());
      wk.legend_h =
          std::ceil(2 * style::kLegendPad + rows * row + (rows - 1) * style::kLegendRowGap);
    }
    wk.force_outside = p.legend == LegendPlacement::Outside;
  }
  left = std::ceil(left);
  out.height = std::ceil(cursor);

  // Pass 2, repeated while something needs more room (a legend moving outside, a marker
  // label row, wider y labels): widths, x axes, equal aspect, marker labels, legends. Each
  // of these only grows, so the passes settle.
  double last_plot_w = fig.width - left - style::kPad;
  for (int pass = 0; pass < 8; ++pass) {
    double right = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double r = work[i].right_extra;
      if (work[i].force_outside && !out.panels[i].legend_entries.empty())
        r += style::kLegendGap + work[i].legend_w;
      right = std::max(right, r);
    }
    // Room for the part of the last x tick label that passes the plot's right edge (from
    // the previous pass's ticks and width).
    double overhang = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = out.panels[i].x_axis;
      if (a.labels.labels.empty() || a.max <= a.min) continue;
      const double to_edge = (a.max - a.ticks.values.back()) / (a.max - a.min) * last_plot_w;
      const double w = text.width(a.labels.labels.back(), tick);
      overhang = std::max(overhang, w / 2.0 - to_edge);
    }
    right = std::ceil(style::kPad + std::max(right, overhang));
    const double plot_w = fig.width - left - right;
    check(plot_w >= 40.0, "figure too narrow for its labels and legends");
    const bool width_moved = pass > 0 && plot_w != last_plot_w;
    last_plot_w = plot_w;

    bool changed = width_moved;
    for (std::size_t i = 0; i < n; ++i) {
      const Panel& p = fig.panels[i];
      PanelLayout& pl = out.panels[i];
      Work& wk = work[i];
      pl.plot.x = left;
      pl.plot.w = plot_w;
      if (p.bars) {
        AxisLayout a{wk.x_lo, wk.x_hi, {}, {}};
        for (std::size_t c = 0; c < p.bars->categories.size(); ++c)
          a.ticks.values.push_back(static_cast<double>(c));
        a.ticks.exact = false;
        a.labels.labels = pl.category_labels;
        pl.x_axis = a;
      } else {
        pl.x_axis = axisTicks(wk.x_lo, wk.x_hi, plot_w, false, text);
      }
      pl.x = {wk.x_lo, wk.x_hi, pl.plot.x, pl.plot.right()};
      pl.y = {wk.y_lo, wk.y_hi, pl.plot.bottom(), pl.plot.y};
      if (p.equal_aspect) {
        // One data unit the same length across and up: widen the tighter axis about its
        // middle (from the ranges of pass 1, so that the passes do not compound).
        double xlo = wk.x_lo, xhi = wk.x_hi, ylo = wk.y_lo, yhi = wk.y_hi;
        const double sx = (xhi - xlo) / plot_w, sy = (yhi - ylo) / pl.plot.h;
        if (sx > sy) {
          const double c = (ylo + yhi) / 2, half = sx * pl.plot.h / 2;
          ylo = c - half, yhi = c + half;
        } else {
          const double c = (xlo + xhi) / 2, half = sy * plot_w / 2;
          xlo = c - half, xhi = c + half;
        }
        pl.x_axis = axisTicks(xlo, xhi, plot_w, false, text);
        pl.y_axis = axisTicks(ylo, yhi, pl.plot.h, true, text);
        const double need = style::kPad + maxWidth(pl.y_axis.labels.labels, text, tick) +
                            style::kTickGap + style::kTickLength +
                            (p.y.label.empty() ? 0.0 : text.height(axis) + style::kLabelGap);
        if (need > left + 0.01) {
          left = std::ceil(need);
          changed = true;
        }
        pl.x = {xlo, xhi, pl.plot.x, pl.plot.right()};
        pl.y = {ylo, yhi, pl.plot.bottom(), pl.plot.y};
      }

      // Marker labels with the real map; more rows than reserved: place the panel again (the
      // next pass redoes the rest with the new plot height).
      const int rows = placeMarkerLabels(p, pl.x, pl.plot, text, kMaxMarkerRows, pl.marker_labels);
      if (rows > wk.marker_rows) {
        wk.marker_rows = rows;
        const double need = vertical(i);
        if (need > left) left = std::ceil(need);
        changed = true;
      }
      if (p.heatmap) {
        pl.colorbar = Rect{pl.plot.right() + style::kColorbarGap, pl.plot.y, style::kColorbarWidth,
                           pl.plot.h};
        pl.colorbar_map = {pl.vmin, pl.vmax, pl.colorbar->bottom(), pl.colorbar->y};
      }

      if (pl.legend_entries.empty() || p.legend == LegendPlacement::Hidden) {
        pl.legend = {};
        continue;
      }
      const double outside_x = pl.plot.right() + wk.right_extra + style::kLegendGap;
      const auto samples = occupiedSamples(p, pl);
      pl.legend = chooseLegendPlace(pl.plot, wk.legend_w, wk.legend_h, samples,
                                    wk.force_outside ? LegendPlacement::Outside : p.legend,
                                    style::kLegendInset, outside_x);
      if (pl.legend.placement == LegendPlacement::Outside && !wk.force_outside) {
        wk.force_outside = true;
        changed = true;
      }
    }
    if (!changed && pass >= 1) break;
  }
  return out;
}

}  // namespace spacearm::plot
