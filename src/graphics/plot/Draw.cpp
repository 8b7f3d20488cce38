// The drawing of panels: shading, grid, heat map, bars, series, frame, ticks, labels, legend.
#include "graphics/plot/Draw.h"

#include <cmath>
#include <vector>

#include "graphics/plot/Bars.h"
#include "graphics/plot/Style.h"
#include "graphics/plot/TextFormat.h"
#include "graphics/raster/Text.h"

namespace spacearm::graphics::plot {
namespace {

using raster::HAlign;
using raster::VAlign;

constexpr double kPi = 3.14159265358979323846;

void setColor(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void setDash(cairo_t* cr, Dash dash, double width) {
  const double k = std::max(0.7, width / 1.5);
  switch (dash) {
    case Dash::Solid:
      cairo_set_dash(cr, nullptr, 0, 0.0);
      break;
    case Dash::Dashed: {
      const double d[] = {5.0 * k, 3.0 * k};
      cairo_set_dash(cr, d, 2, 0.0);
      break;
    }
    case Dash::Dotted: {
      const double d[] = {0.01, 2.6 * k};
      cairo_set_dash(cr, d, 2, 0.0);
      break;
    }
    case Dash::DashDot: {
      const double d[] = {6.0 * k, 2.5 * k, 0.01, 2.5 * k};
      cairo_set_dash(cr, d, 4, 0.0);
      break;
    }
  }
  cairo_set_line_cap(cr, dash == Dash::Solid ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
}

// The colour, width and dash of the lines stroked next.
void setPen(cairo_t* cr, const Color& c, double width, Dash dash) {
  setColor(cr, c);
  cairo_set_line_width(cr, width);
  setDash(cr, dash, width);
}

void strokeLine(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

// A polyline with runs of points closer than 0.2 pt to the last kept one dropped (the last
// of a run is kept), so that long traces stay small in SVG/PDF without changing their look.
void tracePolyline(cairo_t* cr, const std::vector<double>& xs, const std::vector<double>& ys,
                   const AxisMap& mx, const AxisMap& my) {
  bool open = false;
  double lx = 0, ly = 0;
  bool pending = false;
  double px = 0, py = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = mx(xs[i]), y = my(ys[i]);
    if (!std::isfinite(x) || !std::isfinite(y)) {
      if (pending) cairo_line_to(cr, px, py);
      open = pending = false;
      continue;
    }
    if (!open) {
      cairo_move_to(cr, x, y);
      lx = x, ly = y;
      open = true;
      pending = false;
      continue;
    }
    if (std::hypot(x - lx, y - ly) < 0.2) {
      px = x, py = y;
      pending = true;
      continue;
    }
    if (pending) cairo_line_to(cr, px, py);
    cairo_line_to(cr, x, y);
    lx = x, ly = y;
    pending = false;
  }
  if (pending) cairo_line_to(cr, px, py);
}

void markerPath(cairo_t* cr, MarkerShape shape, double x, double y, double size) {
  const double r = size / 2.0;
  switch (shape) {
    case MarkerShape::Circle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, r, 0.0, 2 * kPi);
      break;
    case MarkerShape::Square:
      cairo_rectangle(cr, x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
      break;
    case MarkerShape::Diamond:
      cairo_move_to(cr, x, y - r * 1.15);
      cairo_line_to(cr, x + r * 1.15, y);
      cairo_line_to(cr, x, y + r * 1.15);
      cairo_line_to(cr, x - r * 1.15, y);
      cairo_close_path(cr);
      break;
    case MarkerShape::Cross:
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x - r, y + r);
      cairo_line_to(cr, x + r, y - r);
      break;
  }
}

void drawMarker(cairo_t* cr, MarkerShape shape, double x, double y, double size, const Color& c) {
  markerPath(cr, shape, x, y, size);
  setColor(cr, c);
  if (shape == MarkerShape::Cross) {
    cairo_set_line_width(cr, std::max(1.0, size / 4.0));
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_stroke(cr);
  } else {
    cairo_fill_preserve(cr);
    // A white rim on dark fills, a dark one on light fills (visible on white and on maps).
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    if (luma > 0.75)
      cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.9);
    else
      cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
  }
}

// An nx x ny image of colours, painted over the page rectangle r cell for cell (nearest).
void paintCells(cairo_t* cr, int nx, int ny, const Rect& r,
                const std::vector<std::uint32_t>& rgb_top_row_first) {
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, nx, ny);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int row = 0; row < ny; ++row) {
    auto* line = reinterpret_cast<std::uint32_t*>(data + row * stride);
    for (int col = 0; col < nx; ++col) line[col] = rgb_top_row_first[row * nx + col];
  }
  cairo_surface_mark_dirty(img);
  cairo_save(cr);
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  cairo_clip(cr);
  cairo_translate(cr, r.x, r.y);
  cairo_scale(cr, r.w / nx, r.h / ny);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

std::uint32_t packRgb(const Color& c) {
  const auto ch = [](double v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  return (0xFFu << 24) | (ch(c.r) << 16) | (ch(c.g) << 8) | ch(c.b);
}

class PanelPainter {
 public:
  PanelPainter(cairo_t* cr, const Panel& p, const PanelLayout& pl, const raster::Text& text,
               const Fonts& fonts, std::string_view x_label)
      : cr_(cr), p_(p), pl_(pl), text_(text), fonts_(fonts), x_label_(x_label) {}

  void paint() {
    clipToPlot([&] {
      heatMap();
      ruleGrid();
      spans();
      bands();
      grid();
      bars();
      hlines();
      markers();
      lines();
      points();
    });
    frame();
    yAxis();
    xAxis();
    colorbar();
    markerLabels();
    title();
    legend();
  }

 private:
  template <class F>
  void clipToPlot(F&& f) {
    cairo_save(cr_);
    cairo_rectangle(cr_, pl_.plot.x, pl_.plot.y, pl_.plot.w, pl_.plot.h);
    cairo_clip(cr_);
    f();
    cairo_restore(cr_);
  }

  void heatMap() {
    if (!p_.heatmap) return;
    const HeatMap& h = *p_.heatmap;
    const int nx = static_cast<int>(h.nx), ny = static_cast<int>(h.ny);
    std::vector<std::uint32_t> px(h.nx * h.ny);
    for (int row = 0; row < ny; ++row) {
      const int iy = ny - 1 - row;  // image rows go down, grid rows go up
      for (int ix = 0; ix < nx; ++ix) {
        const double v = h.values[static_cast<std::size_t>(iy) * h.nx + ix];
        const double t = std::isfinite(v) ? (v - pl_.vmin) / (pl_.vmax - pl_.vmin) : NAN;
        px[static_cast<std::size_t>(row) * h.nx + ix] = packRgb(colormapColor(h.colormap, t));
      }
    }
    const double x0 = pl_.x(h.x0), x1 = pl_.x(h.x1), ytop = pl_.y(h.y1), ybot = pl_.y(h.y0);
    paintCells(cr_, nx, ny, {x0, ytop, x1 - x0, ybot - ytop}, px);
  }

  void spans() {
    for (const auto& s : p_.spans) {
      const double a = pl_.x(std::min(s.x0, s.x1)), b = pl_.x(std::max(s.x0, s.x1));
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      cairo_rectangle(cr_, a, pl_.plot.y, b - a, pl_.plot.h);
      setColor(cr_, s.color);
      cairo_fill(cr_);
    }
  }

  void bands() {
    for (const auto& b : p_.bands) {
      const double top = pl_.y(std::max(b.y0, b.y1)), bot = pl_.y(std::min(b.y0, b.y1));
      if (!std::isfinite(top) || !std::isfinite(bot)) continue;
      cairo_rectangle(cr_, pl_.plot.x, top, pl_.plot.w, bot - top);
      setColor(cr_, b.color);
      cairo_fill(cr_);
      // Edges of the band, so that it reads as a boundary layer.
      setPen(cr_, b.color.withAlpha(std::min(1.0, b.color.a * 2.5)), 0.6, Dash::Solid);
      strokeLine(cr_, pl_.plot.x, top, pl_.plot.right(), top);
      strokeLine(cr_, pl_.plot.x, bot, pl_.plot.right(), bot);
    }
  }

  void grid() {
    if (p_.heatmap) return;  // the map is the data; the rule grid is drawn instead
    setPen(cr_, ink::grid, style::kGridWidth, Dash::Solid);
    if (p_.y.grid)
      for (double v : pl_.y_axis.ticks.values) {
        const double y = pl_.y(v);
        strokeLine(cr_, pl_.plot.x, y, pl_.plot.right(), y);
      }
    if (p_.x.grid && !p_.bars)
      for (double v : pl_.x_axis.ticks.values) {
        const double x = pl_.x(v);
        strokeLine(cr_, x, pl_.plot.y, x, pl_.plot.bottom());
      }
  }

  void bars() {
    if (!p_.bars) return;
    forEachBar(*p_.bars, pl_.x, pl_.y, [&](const Rect& r, std::size_t s) {
      cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
      setColor(cr_, pl_.bar_colors[s]);
      cairo_fill(cr_);
    });
    setPen(cr_, ink::frame, 0.8, Dash::Solid);
    const double y0 = pl_.y(0.0);
    strokeLine(cr_, pl_.plot.x, y0, pl_.plot.right(), y0);
  }

  void hlines() {
    for (const auto& h : p_.hlines) {
      const double y = pl_.y(h.y);
      if (!std::isfinite(y)) continue;
      setPen(cr_, h.color, 0.9, h.dash);
      strokeLine(cr_, pl_.plot.x, y, pl_.plot.right(), y);
      if (!h.label.empty())
        text_.draw(h.label, pl_.plot.right() - 4.0, y - 2.0, fonts_.at(style::markerLabel()),
                   HAlign::Right, VAlign::Bottom);
    }
  }

  void markers() {
    for (const auto& m : p_.markers) {
      const double x = pl_.x(m.x);
      if (!std::isfinite(x)) continue;
      setPen(cr_, m.color, 1.0, m.dash);
      strokeLine(cr_, x, pl_.plot.y, x, pl_.plot.bottom());
    }
  }

  void lines() {
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    for (std::size_t i = 0; i < p_.lines.size(); ++i) {
      const auto& s = p_.lines[i];
      tracePolyline(cr_, s.x, s.y, pl_.x, pl_.y);
      setPen(cr_, pl_.line_colors[i], s.width, s.dash);
      cairo_stroke(cr_);
    }
  }

  void points() {
    for (std::size_t i = 0; i < p_.points.size(); ++i) {
      const auto& s = p_.points[i];
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        const double x = pl_.x(s.x[k]), y = pl_.y(s.y[k]);
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        drawMarker(cr_, s.shape, x, y, s.size, pl_.point_colors[i]);
      }
    }
  }

  void ruleGrid() {
    if (!p_.heatmap) return;
    const auto& h = *p_.heatmap;
    const auto strokeAll = [&](const Color& c, double w) {
      setPen(cr_, c, w, Dash::Solid);
      for (double v : h.grid_x) {
        const double x = pl_.x(v);
        if (std::isfinite(x)) strokeLine(cr_, x, pl_.plot.y, x, pl_.plot.bottom());
      }
      for (double v : h.grid_y) {
        const double y = pl_.y(v);
        if (std::isfinite(y)) strokeLine(cr_, pl_.plot.x, y, pl_.plot.right(), y);
      }
    };
    // A dark halo under the (light) grid lines keeps them visible over the yellow end.
    strokeAll(Color{0, 0, 0, 0.35}, 1.8);
    strokeAll(h.grid_color, 0.8);
  }

  void frame() {
    setPen(cr_, ink::frame, style::kFrameWidth, Dash::Solid);
    cairo_rectangle(cr_, pl_.plot.x, pl_.plot.y, pl_.plot.w, pl_.plot.h);
    cairo_stroke(cr_);
  }

  void yAxis() {
    const raster::TextStyle ts = fonts_.at(style::tickLabel());
    setColor(cr_, ink::frame);
    cairo_set_line_width(cr_, style::kFrameWidth);
    for (double v : pl_.y_axis.minor) {
      const double y = pl_.y(v);
      strokeLine(cr_, pl_.plot.x - style::kMinorTickLength, y, pl_.plot.x, y);
    }
    double widest = 0.0;
    for (std::size_t i = 0; i < pl_.y_axis.ticks.values.size(); ++i) {
      const double y = pl_.y(pl_.y_axis.ticks.values[i]);
      setColor(cr_, ink::frame);
      strokeLine(cr_, pl_.plot.x - style::kTickLength, y, pl_.plot.x, y);
      const std::string& label = pl_.y_axis.labels.labels[i];
      widest = std::max(widest, text_.width(label, ts));
      text_.draw(label, pl_.plot.x - style::kTickLength - style::kTickGap, y, ts, HAlign::Right,
                 VAlign::Middle);
    }
    if (pl_.y_axis.labels.scale_exp != 0)
      text_.draw(scaleSuffix(pl_.y_axis.labels.scale_exp), pl_.plot.x - 2.0, pl_.plot.y - 3.0, ts,
                 HAlign::Right, VAlign::Bottom);
    if (!p_.y.label.empty()) {
      const raster::TextStyle ls = fonts_.at(style::axisLabel());
      const double x =
          pl_.plot.x - style::kTickLength - style::kTickGap - widest - style::kLabelGap;
      const double cx = std::max(x - text_.descent(ls), style::kPad + text_.ascent(ls));
      text_.draw(p_.y.label, cx, pl_.plot.y + pl_.plot.h / 2, ls, HAlign::Center, VAlign::Baseline,
                 kPi / 2);
    }
  }

  void xAxis() {
    const raster::TextStyle ts = fonts_.at(style::tickLabel());
    double below = pl_.plot.bottom() + style::kTickLength;
    setPen(cr_, ink::frame, style::kFrameWidth, Dash::Solid);
    for (double v : pl_.x_axis.minor) {
      const double x = pl_.x(v);
      strokeLine(cr_, x, pl_.plot.bottom(), x, pl_.plot.bottom() + style::kMinorTickLength);
    }
    for (std::size_t i = 0; i < pl_.x_axis.ticks.values.size(); ++i) {
      const double x = pl_.x(pl_.x_axis.ticks.values[i]);
      setPen(cr_, ink::frame, style::kFrameWidth, Dash::Solid);
      strokeLine(cr_, x, pl_.plot.bottom(), x, pl_.plot.bottom() + style::kTickLength);
      if (!pl_.x_tick_labels) continue;
      const std::string& label = pl_.x_axis.labels.labels[i];
      if (pl_.x_labels_rotated) {
        text_.draw(label, x + 2.0, pl_.plot.bottom() + style::kTickLength + style::kTickGap, ts,
                   HAlign::Right, VAlign::Top, style::kBarLabelAngle);
      } else {
        text_.draw(label, x, pl_.plot.bottom() + style::kTickLength + style::kTickGap, ts,
                   HAlign::Center, VAlign::Top);
      }
    }
    if (!pl_.x_tick_labels) return;
    double label_h = text_.height(ts);
    if (pl_.x_labels_rotated) {
      double w = 0.0;
      for (const auto& l : pl_.x_axis.labels.labels) w = std::max(w, text_.width(l, ts));
      label_h = w * std::sin(style::kBarLabelAngle) + label_h * std::cos(style::kBarLabelAngle);
    }
    below += style::kTickGap + label_h + style::kLabelGap;
    if (pl_.x_axis.labels.scale_exp != 0)
      text_.draw(scaleSuffix(pl_.x_axis.labels.scale_exp), pl_.plot.right(), below, ts,
                 HAlign::Right, VAlign::Top);
    if (pl_.x_label && !x_label_.empty())
      text_.draw(x_label_, pl_.plot.x + pl_.plot.w / 2, below, fonts_.at(style::axisLabel()),
                 HAlign::Center, VAlign::Top);
  }

  void colorbar() {
    if (!pl_.colorbar || !p_.heatmap) return;
    const Rect& r = *pl_.colorbar;
    // 256 rows, top row the top of the map: row k shows colormap entry 255 - k.
    std::vector<std::uint32_t> px(256);
    for (int k = 0; k < 256; ++k)
      px[k] = packRgb(colormapColor(p_.heatmap->colormap, (255 - k + 0.5) / 256.0));
    paintCells(cr_, 1, 256, r, px);
    setPen(cr_, ink::frame, 0.8, Dash::Solid);
    cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
    cairo_stroke(cr_);
    const raster::TextStyle ts = fonts_.at(style::tickLabel());
    double widest = 0.0;
    for (std::size_t i = 0; i < pl_.colorbar_axis.ticks.values.size(); ++i) {
      const double y = pl_.colorbar_map(pl_.colorbar_axis.ticks.values[i]);
      setColor(cr_, ink::frame);
      strokeLine(cr_, r.right(), y, r.right() + style::kTickLength, y);
      const auto& label = pl_.colorbar_axis.labels.labels[i];
      widest = std::max(widest, text_.width(label, ts));
      text_.draw(label, r.right() + style::kTickLength + style::kTickGap, y, ts, HAlign::Left,
                 VAlign::Middle);
    }
    if (pl_.colorbar_axis.labels.scale_exp != 0)
      text_.draw(scaleSuffix(pl_.colorbar_axis.labels.scale_exp), r.x, r.y - 3.0, ts, HAlign::Left,
                 VAlign::Bottom);
    if (!p_.heatmap->colorbar_label.empty()) {
      const raster::TextStyle ls = fonts_.at(style::axisLabel());
      const double x = r.right() + style::kTickLength + style::kTickGap + widest +
                       style::kLabelGap + text_.ascent(ls);
      text_.draw(p_.heatmap->colorbar_label, x, r.y + r.h / 2, ls, HAlign::Center, VAlign::Baseline,
                 kPi / 2);
    }
  }

  void markerLabels() {
    const raster::TextStyle ts = fonts_.at(style::markerLabel());
    const std::size_t n = std::min(p_.markers.size(), pl_.marker_labels.size());
    // Stems first, from labels of upper rows down to their lines; then each label on a white
    // ground (outside the plot), so that a stem passing behind a lower label does not cross
    // its text.
    for (std::size_t i = 0; i < n; ++i) {
      const auto& ml = pl_.marker_labels[i];
      if (ml.box.w <= 0.0 || ml.row == 0) continue;
      const double x = pl_.x(p_.markers[i].x);
      setPen(cr_, p_.markers[i].color.withAlpha(0.6), 0.6, Dash::Solid);
      strokeLine(cr_, x, ml.box.bottom(), x, pl_.plot.y);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto& ml = pl_.marker_labels[i];
      if (ml.box.w <= 0.0) continue;
      setColor(cr_, ink::background);
      cairo_rectangle(cr_, ml.box.x, ml.box.y, ml.box.w, ml.box.h);
      cairo_fill(cr_);
      text_.draw(p_.markers[i].label, ml.box.x + ml.box.w / 2, ml.box.bottom() - 1.0, ts,
                 HAlign::Center, VAlign::Bottom);
    }
  }

  void title() {
    if (p_.title.empty()) return;
    const raster::TextStyle ts = fonts_.at(style::panelTitle());
    const double h = text_.height(ts);
    const auto n = static_cast<double>(pl_.title_lines.size());
    for (std::size_t k = 0; k < pl_.title_lines.size(); ++k)
      text_.draw(pl_.title_lines[k], pl_.title_box.x,
                 pl_.title_bottom - (n - 1.0 - static_cast<double>(k)) * h, ts, HAlign::Left,
                 VAlign::Bottom);
  }

  void legend() {
    if (pl_.legend.placement == LegendPlacement::Hidden || pl_.legend_entries.empty()) return;
    const Rect& b = pl_.legend.box;
    const raster::TextStyle ts = fonts_.at(style::legend());
    cairo_rectangle(cr_, b.x, b.y, b.w, b.h);
    cairo_set_source_rgba(cr_, 1, 1, 1, 0.92);
    cairo_fill_preserve(cr_);
    setPen(cr_, Color::hex(0xBFBFBF), 0.7, Dash::Solid);
    cairo_stroke(cr_);
    const double row = std::max(text_.height(ts), style::kLegendMinRow);
    double y = b.y + style::kLegendPad;
    for (const auto& e : pl_.legend_entries) {
      const double cy = y + row / 2.0;
      const double sx = b.x + style::kLegendPad;
      switch (e.kind) {
        case LegendEntry::Kind::Line:
          setPen(cr_, e.color, e.width, e.dash);
          strokeLine(cr_, sx, cy, sx + style::kLegendSample, cy);
          break;
        case LegendEntry::Kind::Points:
          drawMarker(cr_, e.shape, sx + style::kLegendSample / 2, cy, e.size, e.color);
          break;
        case LegendEntry::Kind::Fill:
          cairo_rectangle(cr_, sx + 2.0, cy - 4.5, style::kLegendSample - 4.0, 9.0);
          setColor(cr_, e.color);
          cairo_fill_preserve(cr_);
          setPen(cr_, e.color.withAlpha(std::min(1.0, e.color.a * 2.5)), 0.6, Dash::Solid);
          cairo_stroke(cr_);
          break;
      }
      text_.draw(e.name, sx + style::kLegendSample + style::kLegendTextGap, cy, ts, HAlign::Left,
                 VAlign::Middle);
      y += row + style::kLegendRowGap;
    }
  }

  cairo_t* cr_;
  const Panel& p_;
  const PanelLayout& pl_;
  const raster::Text& text_;
  const Fonts& fonts_;
  std::string_view x_label_;  // the bottom panel's when x is shared
};

}  // namespace

void drawFigure(cairo_t* cr, const Figure& fig, const FigureLayout& layout, const Fonts& fonts) {
  const raster::Text text(cr);
  const raster::TextStyle title = fonts.at(layout.title_style);
  cairo_save(cr);
  setColor(cr, ink::background);
  cairo_rectangle(cr, 0, 0, layout.width, layout.height);
  cairo_fill(cr);
  double y = style::kPad;
  for (const auto& line : layout.title_lines) {
    text.draw(line, layout.width / 2, y, title, HAlign::Center, VAlign::Top);
    y += text.height(title);
  }
  for (std::size_t i = 0; i < fig.panels.size(); ++i) {
    const std::string& x_label = fig.share_x ? fig.panels.back().x.label : fig.panels[i].x.label;
    PanelPainter(cr, fig.panels[i], layout.panels[i], text, fonts, x_label).paint();
  }
  cairo_restore(cr);
}

}  // namespace spacearm::graphics::plot
