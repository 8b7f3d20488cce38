// Layout: ranges, ticks that fit, aligned plot areas, colour bars, marker labels and legends.
#include "graphics/plot/Layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "graphics/plot/AxisTicks.h"
#include "graphics/plot/Bars.h"
#include "graphics/plot/DataRanges.h"
#include "graphics/plot/PanelLegend.h"
#include "graphics/plot/ScaleTicks.h"
#include "graphics/plot/Style.h"
#include "graphics/plot/TextFormat.h"
#include "graphics/raster/Text.h"
#include "graphics/raster/Utf8.h"

namespace spacearm::graphics::plot {
namespace {

void validate(const Figure& f) {
  checkFigure(!f.panels.empty(), "a figure needs at least one panel");
  checkFigure(std::isfinite(f.width) && f.width >= style::kMinFigureWidth,
              "width must be at least 120 pt");
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    const std::string at = "panel " + std::to_string(i) + ": ";
    checkFigure(std::isfinite(p.height) && p.height >= style::kMinPanelHeight,
                at + "height must be at least 60 pt");
    for (const auto& s : p.lines)
      checkFigure(s.x.size() == s.y.size(), at + "line x and y sizes differ");
    for (const auto& s : p.points)
      checkFigure(s.x.size() == s.y.size(), at + "points x and y sizes differ");
    checkFigure(!(p.heatmap && p.bars), at + "a panel is a heat map or a bar chart, not both");
    if (p.heatmap) {
      const HeatMap& h = *p.heatmap;
      checkFigure(h.nx > 0 && h.ny > 0 && h.values.size() == h.nx * h.ny,
                  at + "heat map values must be nx * ny");
      checkFigure(std::isfinite(h.x0) && std::isfinite(h.x1) && std::isfinite(h.y0) &&
                      std::isfinite(h.y1) && h.x1 > h.x0 && h.y1 > h.y0,
                  at + "heat map extent must be finite with x1 > x0, y1 > y0");
    }
    if (p.bars) {
      checkFigure(!p.bars->categories.empty(), at + "a bar chart needs categories");
      for (const auto& s : p.bars->series)
        checkFigure(s.values.size() == p.bars->categories.size(),
                    at + "each bar series needs one value per category");
    }
    for (const auto& m : {p.x.min, p.x.max, p.y.min, p.y.max})
      checkFigure(!m || std::isfinite(*m), at + "axis limits must be finite");
    for (const Axis* a : {&p.x, &p.y}) {
      if (a->scale == Scale::Log)
        for (const auto& m : {a->min, a->max})
          checkFigure(!m || *m > 0.0, at + "the limits of a log axis must be positive");
      if (a->scale == Scale::SymLog && a->linear_width)
        checkFigure(std::isfinite(*a->linear_width) && *a->linear_width > 0.0,
                    at + "a symlog axis's linear_width must be positive");
      // A bar chart's categories need a linear x; its values may take a log y (bars then
      // stand on the axis's lower end).
      if (a->scale != Scale::Linear)
        checkFigure(!p.heatmap && !(p.bars && a == &p.x),
                    at + "heat map panels and bar charts' category axes are linear only");
    }
  }
}

double markerRowHeight(const raster::Text& text, const raster::TextStyle& ts) {
  return text.height(ts) + 2.0;
}

// Labels of the markers in rows above plot; returns how many rows they took (at most
// max_rows: what does not fit goes in the top row).
int placeMarkerLabels(const Panel& p, const AxisMap& x, const Rect& plot, const raster::Text& text,
                      const raster::TextStyle& ts, int max_rows, std::vector<MarkerLabel>& out) {
  const double h = markerRowHeight(text, ts);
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

// Greedy word wrap of s in ts to lines of at most `room` (a word wider than that stays whole);
// `fits` tells whether every line does.
std::vector<std::string> wrapWords(const std::string& s, const raster::TextStyle& ts, double room,
                                   const raster::Text& text, bool& fits) {
  std::vector<std::string> words;
  {
    std::string w;
    for (char c : raster::sanitizeUtf8(s)) {
      if (c == ' ') {
        if (!w.empty()) words.push_back(w);
        w.clear();
      } else {
        w.push_back(c);
      }
    }
    if (!w.empty()) words.push_back(w);
  }
  std::vector<std::string> lines;
  std::string line;
  fits = true;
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
  return lines;
}

// The figure title in lines that fit `room`: greedy word wrap at the title size, at most three
// lines; if it still does not fit, smaller type (down to style::kMinTitleSize).
std::pair<TextStyle, std::vector<std::string>> wrapTitle(const std::string& title, double room,
                                                         const raster::Text& text,
                                                         const Fonts& fonts) {
  TextStyle ts = style::title();
  std::vector<std::string> lines;
  for (; ts.size >= style::kMinTitleSize; ts.size -= 0.5) {
    bool fits = true;
    lines = wrapWords(title, fonts.at(ts), room, text, fits);
    if (fits && lines.size() <= 3) break;
  }
  ts.size = std::max(ts.size, style::kMinTitleSize);  // the last lines tried were at this size
  return {ts, lines};
}

// Colours: explicit, else the Okabe-Ito cycle over the panel's lines and then its points; bars
// cycle on their own.
void resolveColors(const Panel& p, PanelLayout& pl) {
  std::size_t next = 0;
  pl.line_colors.clear();
  for (const auto& s : p.lines) pl.line_colors.push_back(s.color ? *s.color : seriesColor(next++));
  pl.point_colors.clear();
  for (const auto& s : p.points)
    pl.point_colors.push_back(s.color ? *s.color : seriesColor(next++));
  pl.bar_colors.clear();
  if (p.bars)
    for (std::size_t k = 0; k < p.bars->series.size(); ++k)
      pl.bar_colors.push_back(p.bars->series[k].color ? *p.bars->series[k].color : seriesColor(k));
}

constexpr int kMaxPasses = 8;

struct Work {                                     // per panel, between the passes
  double y_lo = 0, y_hi = 1, x_lo = 0, x_hi = 1;  // data units
  AxisScale x_scale, y_scale;
  double right_extra = 0.0;  // colour bar
  double legend_w = 0.0, legend_h = 0.0;
  bool force_outside = false;
  int marker_rows = 0;
  double below = 0.0;       // decorations under the plot area
  double title_room = 0.0;  // the width the panel title wraps to; 0: the figure's, less its pads
};

// The steps of layoutFigure. Pass 1 goes down the panels: slot, what lies below the plot,
// ranges, a first guess of the marker rows, the vertical placement, colours, legend size.
// Pass 2 goes across, repeated while something needs more room (a legend moving outside, a
// marker label row, wider y labels): widths, x axes, equal aspect, marker labels, legends.
// Each of these only grows, so the passes settle.
class Layouter {
 public:
  Layouter(const Figure& fig, const raster::Text& text, const Fonts& fonts)
      : fig_(fig), text_(text), fonts_(fonts), work_(fig.panels.size()) {}

  FigureLayout run() {
    out_.width = fig_.width;
    out_.panels.resize(fig_.panels.size());
    double cursor = title();
    sharedX();
    for (std::size_t i = 0; i < fig_.panels.size(); ++i) down(i, cursor);
    left_ = std::ceil(left_);
    out_.height = std::ceil(cursor);
    across();
    return std::move(out_);
  }

 private:
  // The figure title, wrapped; returns where the first panel starts.
  double title() {
    double cursor = style::kPad;
    if (fig_.title.empty()) return cursor;
    std::tie(out_.title_style, out_.title_lines) =
        wrapTitle(fig_.title, fig_.width - 2 * style::kPad, text_, fonts_);
    cursor +=
        static_cast<double>(out_.title_lines.size()) * text_.height(fonts_.at(out_.title_style)) +
        style::kTitleGap;
    return cursor;
  }

  // The one x range of a figure sharing x, without a margin if any panel is a heat map or bars.
  void sharedX() {
    if (!fig_.share_x) return;
    const auto all = [&](auto&& f) {
      for (const auto& p : fig_.panels) eachX(p, f);
    };
    shared_scale_ = scaleOf(fig_.panels.back().x, all);
    shared_ = scaledRange(shared_scale_, all);
    for (const auto& p : fig_.panels)
      if (p.heatmap || p.bars) shared_margin_ = 0.0;
  }

  const Axis& xAxis(std::size_t i) const {
    return fig_.share_x ? fig_.panels.back().x : fig_.panels[i].x;
  }

  // Pass 1 for panel i, whose slot starts at cursor (moved to its end).
  void down(std::size_t i, double& cursor) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    pl.slot = {0.0, cursor, fig_.width, p.height};
    cursor += p.height;
    belowPlot(i);
    ranges(i);
    guessMarkerRows(i);
    left_ = std::max(left_, placeVertically(i));
    resolveColors(p, pl);
    legendSize(i);
  }

  // Which x labels the panel shows and the room they, the ticks and the gap take below it.
  void belowPlot(std::size_t i) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    const bool last = i + 1 == fig_.panels.size();
    const raster::TextStyle tick = tickLabel();
    pl.x_tick_labels = !fig_.share_x || last;
    pl.x_label = pl.x_tick_labels && !xAxis(i).label.empty();
    double tick_h = text_.height(tick);
    if (p.bars) {
      pl.category_labels.clear();
      for (const auto& c : p.bars->categories)
        pl.category_labels.push_back(raster::sanitizeUtf8(c));
      const double est_w =
          (fig_.width - style::kGuessAxesWidth) / static_cast<double>(p.bars->categories.size());
      const double widest = maxWidth(pl.category_labels, text_, tick);
      pl.x_labels_rotated = widest + style::kBarLabelGap > est_w;
      if (pl.x_labels_rotated)
        tick_h = widest * std::sin(style::kBarLabelAngle) +
                 text_.height(tick) * std::cos(style::kBarLabelAngle);
    }
    wk.below = style::kTickLength;
    if (pl.x_tick_labels) wk.below += style::kTickGap + tick_h;
    if (pl.x_label) wk.below += style::kLabelGap + text_.height(fonts_.at(style::axisLabel()));
    wk.below += last ? style::kPad : (fig_.share_x ? style::kSharedGap : style::kPanelGap);
  }

  // The x and y ranges (data with margins, or the axis limits) and a heat map's colour range.
  void ranges(std::size_t i) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    const auto xs = [&](auto&& f) { eachX(p, f); };
    const auto ys = [&](auto&& f) { eachY(p, f); };
    wk.x_scale = fig_.share_x ? shared_scale_ : scaleOf(p.x, xs);
    const DataRange xr = fig_.share_x ? shared_ : scaledRange(wk.x_scale, xs);
    const double m = fig_.share_x ? shared_margin_ : ((p.heatmap || p.bars) ? 0.0 : style::kMargin);
    std::tie(wk.x_lo, wk.x_hi) = resolveRange(xr, xAxis(i), wk.x_scale, m, m);
    wk.y_scale = scaleOf(p.y, ys);
    const DataRange yr = scaledRange(wk.y_scale, ys);
    double mlo = style::kMargin, mhi = style::kMargin;
    if (p.heatmap) mlo = mhi = 0.0;
    if (p.bars) {  // bars stand on zero: a margin only on the side away from it
      mlo = (yr.lo < 0.0) ? style::kBarMargin : 0.0;
      mhi = (yr.hi > 0.0) ? style::kBarMargin : 0.0;
    }
    std::tie(wk.y_lo, wk.y_hi) = resolveRange(yr, p.y, wk.y_scale, mlo, mhi);
    if (p.heatmap) std::tie(pl.vmin, pl.vmax) = colorRange(*p.heatmap);
  }

  // A first guess of the marker label rows, on a plot of about the final width.
  void guessMarkerRows(std::size_t i) {
    Work& wk = work_[i];
    const Rect est{style::kPad + style::kGuessLeftWidth, 0.0,
                   fig_.width - 2 * style::kPad - style::kGuessSidesWidth, style::kGuessPlotHeight};
    std::vector<MarkerLabel> scratch;
    wk.marker_rows =
        placeMarkerLabels(fig_.panels[i], AxisMap{wk.x_lo, wk.x_hi, est.x, est.right(), wk.x_scale},
                          est, text_, fonts_.at(style::markerLabel()), kMaxMarkerRows, scratch);
  }

  // The vertical placement of panel i (from its slot, decorations and marker rows), its y
  // axis and colour bar axis; returns the left margin its y labels need.
  double placeVertically(std::size_t i) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    const double rows_h = wk.marker_rows * markerRowHeight(text_, fonts_.at(style::markerLabel()));
    double above = style::kPanelTopGap + rows_h;
    pl.title_lines.clear();
    if (!p.title.empty()) {
      bool fits = true;
      const double room = wk.title_room > 0 ? wk.title_room : fig_.width - 2 * style::kPad;
      pl.title_lines = wrapWords(p.title, fonts_.at(style::panelTitle()), room, text_, fits);
      above += static_cast<double>(pl.title_lines.size()) *
                   text_.height(fonts_.at(style::panelTitle())) +
               style::kPanelTitleGap;
    }
    // A "×10ⁿ" factor of the y axis needs a line above the plot when there is no title line.
    for (int attempt = 0; attempt < 2; ++attempt) {
      pl.plot.y = std::round(pl.slot.y + above);
      pl.plot.h = std::round(pl.slot.bottom() - wk.below) - pl.plot.y;
      pl.title_bottom = pl.plot.y - rows_h - style::kPanelTitleGap;
      checkFigure(pl.plot.h >= style::kMinPlotHeight,
                  "panel " + std::to_string(i) + " is too short for its labels");
      pl.y_axis = axisTicks(wk.y_lo, wk.y_hi, pl.plot.h, true, text_, tickLabel(), wk.y_scale);
      if (pl.y_axis.labels.scale_exp == 0 || !p.title.empty() || wk.marker_rows > 0 || attempt == 1)
        break;
      above += text_.height(tickLabel()) + style::kScaleLineGap;
    }
    if (p.heatmap) colorbarRoom(i);
    return leftMargin(pl.y_axis, p.y);
  }

  // The colour bar's axis and the room it and its labels take right of the plot.
  void colorbarRoom(std::size_t i) {
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    const raster::TextStyle tick = tickLabel();
    pl.colorbar_axis = axisTicks(pl.vmin, pl.vmax, pl.plot.h, true, text_, tick);
    wk.right_extra = style::kColorbarGap + style::kColorbarWidth + style::kTickLength +
                     style::kTickGap + maxWidth(pl.colorbar_axis.labels.labels, text_, tick);
    if (!fig_.panels[i].heatmap->colorbar_label.empty())
      wk.right_extra += style::kLabelGap + text_.height(fonts_.at(style::axisLabel()));
    if (pl.colorbar_axis.labels.scale_exp != 0)
      wk.right_extra = std::max(
          wk.right_extra,
          style::kColorbarGap + text_.width(scaleSuffix(pl.colorbar_axis.labels.scale_exp), tick));
  }

  // The room left of the plot for the y tick labels, ticks and y label.
  double leftMargin(const AxisLayout& y_axis, const Axis& y) const {
    double l = style::kPad + maxWidth(y_axis.labels.labels, text_, tickLabel()) + style::kTickGap +
               style::kTickLength;
    if (!y.label.empty()) l += text_.height(fonts_.at(style::axisLabel())) + style::kLabelGap;
    return l;
  }

  // The legend's entries and its box size.
  void legendSize(std::size_t i) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    pl.legend_entries = legendEntries(p, pl);
    if (!pl.legend_entries.empty()) {
      const raster::TextStyle ls = fonts_.at(style::legend());
      const double row = std::max(text_.height(ls), style::kLegendMinRow);
      double tw = 0.0;
      for (const auto& e : pl.legend_entries) tw = std::max(tw, text_.width(e.name, ls));
      wk.legend_w =
          std::ceil(2 * style::kLegendPad + style::kLegendSample + style::kLegendTextGap + tw);
      const auto rows = static_cast<double>(pl.legend_entries.size());
      wk.legend_h =
          std::ceil(2 * style::kLegendPad + rows * row + (rows - 1) * style::kLegendRowGap);
    }
    wk.force_outside = p.legend == LegendPlacement::Outside;
  }

  // Pass 2, until nothing moves.
  void across() {
    double last_plot_w = fig_.width - left_ - style::kPad;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      const double plot_w = fig_.width - left_ - rightMargin(last_plot_w);
      checkFigure(plot_w >= style::kMinPlotWidth, "figure too narrow for its labels and legends");
      bool changed = pass > 0 && plot_w != last_plot_w;
      last_plot_w = plot_w;
      for (std::size_t i = 0; i < fig_.panels.size(); ++i)
        changed = placeAcross(i, plot_w) || changed;
      if (!changed && pass >= 1) break;
    }
  }

  // The room right of the plots: colour bars, outside legends and the part of the last x tick
  // label that passes the plot's right edge (from the previous pass's ticks and width).
  double rightMargin(double last_plot_w) const {
    double right = 0.0;
    for (std::size_t i = 0; i < fig_.panels.size(); ++i) {
      double r = work_[i].right_extra;
      if (work_[i].force_outside && !out_.panels[i].legend_entries.empty())
        r += style::kLegendGap + work_[i].legend_w;
      right = std::max(right, r);
    }
    double overhang = 0.0;
    for (const auto& pl : out_.panels) {
      const auto& a = pl.x_axis;
      if (a.labels.labels.empty() || a.max <= a.min) continue;
      const AxisMap map{a.min, a.max, 0.0, last_plot_w, a.scale};
      const double to_edge = last_plot_w - map(a.ticks.values.back());
      const double w = text_.width(a.labels.labels.back(), tickLabel());
      overhang = std::max(overhang, w / 2.0 - to_edge);
    }
    return std::ceil(style::kPad + std::max(right, overhang));
  }

  // Pass 2 for panel i on a plot plot_w wide; true when something grew.
  bool placeAcross(std::size_t i, double plot_w) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    const Work& wk = work_[i];
    pl.plot.x = left_;
    pl.plot.w = plot_w;
    const bool rewrapped = titleClearOfScale(i);
    pl.x_axis = p.bars ? categoryAxis(wk.x_lo, wk.x_hi, pl.category_labels)
                       : axisTicks(wk.x_lo, wk.x_hi, plot_w, false, text_, tickLabel(), wk.x_scale);
    pl.x = {wk.x_lo, wk.x_hi, pl.plot.x, pl.plot.right(), wk.x_scale};
    pl.y = {wk.y_lo, wk.y_hi, pl.plot.bottom(), pl.plot.y, wk.y_scale};
    const bool linear =
        wk.x_scale.kind == Scale::Linear && wk.y_scale.kind == Scale::Linear;  // equal units
    bool changed = p.equal_aspect && linear && equalAspect(i);
    changed = markerLabels(i) || rewrapped || changed;
    if (p.heatmap) {
      pl.colorbar =
          Rect{pl.plot.right() + style::kColorbarGap, pl.plot.y, style::kColorbarWidth, pl.plot.h};
      pl.colorbar_map = {pl.vmin, pl.vmax, pl.colorbar->bottom(), pl.colorbar->y};
    }
    return placeLegend(i) || changed;
  }

  // The panel title's box: its lines above title_bottom, from the plot's left edge unless that
  // would take its widest line past the right pad.
  void titleBox(std::size_t i) {
    PanelLayout& pl = out_.panels[i];
    const raster::TextStyle ts = fonts_.at(style::panelTitle());
    const double h = text_.height(ts);
    double w = 0.0;
    for (const auto& line : pl.title_lines) w = std::max(w, text_.width(line, ts));
    const double x = std::max(style::kPad, std::min(pl.plot.x, fig_.width - style::kPad - w));
    const double n = static_cast<double>(pl.title_lines.size());
    pl.title_box = {x, pl.title_bottom - n * h, w, n * h};
  }

  // The y axis's "×10ⁿ" sits on the title's line, left of the plot: a title shifted left over it
  // (too wide to start at the plot's edge) is wrapped again to the room right of that edge, and
  // the panel placed again. True if it was.
  bool titleClearOfScale(std::size_t i) {
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    titleBox(i);
    if (pl.title_lines.empty() || pl.y_axis.labels.scale_exp == 0 || wk.marker_rows > 0 ||
        pl.title_box.x >= pl.plot.x)
      return false;
    const double room = fig_.width - style::kPad - pl.plot.x;
    if (wk.title_room > 0 && wk.title_room <= room) return false;
    wk.title_room = room;
    const double need = placeVertically(i);
    if (need > left_) left_ = std::ceil(need);
    titleBox(i);
    return true;
  }

  // One data unit the same length across and up: widen the tighter axis about its middle
  // (from the ranges of pass 1, so that the passes do not compound). True if the y labels
  // need a wider left margin.
  bool equalAspect(std::size_t i) {
    PanelLayout& pl = out_.panels[i];
    const Work& wk = work_[i];
    const double plot_w = pl.plot.w;
    double xlo = wk.x_lo, xhi = wk.x_hi, ylo = wk.y_lo, yhi = wk.y_hi;
    const double sx = (xhi - xlo) / plot_w, sy = (yhi - ylo) / pl.plot.h;
    if (sx > sy) {
      const double c = (ylo + yhi) / 2, half = sx * pl.plot.h / 2;
      ylo = c - half, yhi = c + half;
    } else {
      const double c = (xlo + xhi) / 2, half = sy * plot_w / 2;
      xlo = c - half, xhi = c + half;
    }
    pl.x_axis = axisTicks(xlo, xhi, plot_w, false, text_, tickLabel());
    pl.y_axis = axisTicks(ylo, yhi, pl.plot.h, true, text_, tickLabel());
    pl.x = {xlo, xhi, pl.plot.x, pl.plot.right()};
    pl.y = {ylo, yhi, pl.plot.bottom(), pl.plot.y};
    const double need = leftMargin(pl.y_axis, fig_.panels[i].y);
    if (need <= left_ + 0.01) return false;
    left_ = std::ceil(need);
    return true;
  }

  // Marker labels with the real map; more rows than reserved: place the panel again (the
  // next pass redoes the rest with the new plot height). True if it took more rows.
  bool markerLabels(std::size_t i) {
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    const int rows =
        placeMarkerLabels(fig_.panels[i], pl.x, pl.plot, text_, fonts_.at(style::markerLabel()),
                          kMaxMarkerRows, pl.marker_labels);
    if (rows <= wk.marker_rows) return false;
    wk.marker_rows = rows;
    const double need = placeVertically(i);
    if (need > left_) left_ = std::ceil(need);
    return true;
  }

  // The legend in the corner that hides no data, else outside; true when it newly moved out.
  bool placeLegend(std::size_t i) {
    const Panel& p = fig_.panels[i];
    PanelLayout& pl = out_.panels[i];
    Work& wk = work_[i];
    if (pl.legend_entries.empty() || p.legend == LegendPlacement::Hidden) {
      pl.legend = {};
      return false;
    }
    const double outside_x = pl.plot.right() + wk.right_extra + style::kLegendGap;
    pl.legend = chooseLegendPlace(pl.plot, wk.legend_w, wk.legend_h, occupiedSamples(p, pl),
                                  wk.force_outside ? LegendPlacement::Outside : p.legend,
                                  style::kLegendInset, outside_x);
    if (pl.legend.placement != LegendPlacement::Outside || wk.force_outside) return false;
    wk.force_outside = true;
    return true;
  }

  raster::TextStyle tickLabel() const { return fonts_.at(style::tickLabel()); }

  const Figure& fig_;
  const raster::Text& text_;
  const Fonts& fonts_;
  FigureLayout out_;
  std::vector<Work> work_;
  DataRange shared_;  // in shared_scale_'s terms
  AxisScale shared_scale_;
  double shared_margin_ = style::kMargin;
  double left_ = 0.0;  // the plots' left edge, common to all panels
};

}  // namespace

FigureLayout layoutFigure(const Figure& fig, const Fonts& fonts) {
  validate(fig);
  const raster::Measurer measurer;
  return Layouter(fig, measurer.text(), fonts).run();
}

}  // namespace spacearm::graphics::plot
