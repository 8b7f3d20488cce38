// The figure model: plain data of panels, series, bands, spans, markers, heat maps and bars.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Color.h"
#include "graphics/plot/Colormap.h"
#include "graphics/plot/Geometry.h"

namespace spacearm::graphics::plot {

// The parts are plain aggregates: a brace list sets the leading fields, in order, and the
// others keep the defaults written here.

enum class Dash { Solid, Dashed, Dotted, DashDot };

// A polyline through (x[i], y[i]); a non-finite value breaks the line there.
struct LineSeries {
  std::string name;  // legend entry; empty: not in the legend
  std::vector<double> x, y;
  std::optional<Color> color = std::nullopt;  // default: the next Okabe-Ito colour of the panel
  Dash dash = Dash::Solid;
  double width = 1.5;  // pt
};

enum class MarkerShape { Circle, Square, Diamond, Cross };

struct PointSeries {
  std::string name;
  std::vector<double> x, y;
  std::optional<Color> color = std::nullopt;
  MarkerShape shape = MarkerShape::Circle;
  double size = 5.0;  // pt, across
};

// A shaded horizontal band y0 <= y <= y1 over the whole x range (e.g. the boundary layer ±δ).
struct HBand {
  double y0 = 0.0, y1 = 0.0;
  std::string name = {};
  Color color = okabe_ito::sky_blue.withAlpha(0.25);
};

// A shaded vertical span x0 <= x <= x1 over the whole y range (e.g. where dV/dt > 0).
struct VSpan {
  double x0 = 0.0, x1 = 0.0;
  std::string name = {};  // one legend entry for all spans of the same name
  Color color = okabe_ito::vermillion.withAlpha(0.18);
};

// A vertical line at x with a label near the top (disturbance onset, reference edges).
struct VMarker {
  double x = 0.0;
  std::string label = {};
  Color color = ink::frame;
  Dash dash = Dash::Dashed;
};

// A horizontal reference line at y with an optional label at the right end.
struct HLine {
  double y = 0.0;
  std::string label = {};
  Color color = ink::frame;
  Dash dash = Dash::Dotted;
};

// An axis of an x-y panel. On a Log axis, values <= 0 are not drawn (a line breaks there) and
// do not count in the automatic range; with none left it is the decade [1, 10] (and the margin).
// Explicit limits of a Log axis must be positive. A SymLog axis is linear for |v| <= linear_width
// and logarithmic beyond (Geometry.h); without linear_width it is the decade 10^(floor(log10
// max|v|) - 5), or the decade of the smallest non-zero |v| if that is larger, or 1 when every value
// is 0. The margin of an automatic range is 4 % of the range as drawn (of the decades on a Log
// axis). Heat map panels take linear axes only; a bar chart a linear x (its categories) and a
// linear or log y (on a log y the bars stand on the axis's lower end).
struct Axis {
  std::string label;          // e.g. axisLabel("time", "t", "s")
  std::optional<double> min;  // default: data range with a 4 % margin
  std::optional<double> max;
  bool include_zero = false;  // linear, automatic range: stretched to take 0 in, margin kept
  bool grid = true;
  Scale scale = Scale::Linear;
  std::optional<double> linear_width = std::nullopt;  // SymLog's c (> 0)
};

// A grid of values on the rectangle [x0, x1] x [y0, y1]: nx by ny equal cells, value of cell
// (ix, iy) at values[iy * nx + ix], row iy = 0 at y0 (the bottom).
struct HeatMap {
  std::size_t nx = 0, ny = 0;
  std::vector<double> values;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  std::optional<double> vmin, vmax;  // default: the finite min and max of values
  std::string colorbar_label;
  Colormap colormap = Colormap::Viridis;
  // Lines drawn over the map at these x and y values (the fuzzy rule grid).
  std::vector<double> grid_x, grid_y;
  Color grid_color = Color::hex(0xFFFFFF, 0.85);
};

// Grouped bars: for each category, one bar per series, side by side.
struct BarSeries {
  std::string name;
  std::vector<double> values;  // one per category
  std::optional<Color> color = std::nullopt;
};
struct BarChart {
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
};

enum class LegendPlacement { Auto, UpperRight, UpperLeft, LowerRight, LowerLeft, Outside, Hidden };

// One plot area with its axes. An x-y panel by default; a heat map panel when heatmap is set
// (series are then drawn over the map, e.g. a phase path); a bar panel when bars is set
// (categories at x = 0, 1, ..., n - 1). Not both.
struct Panel {
  std::string title;
  Axis x, y;
  std::vector<LineSeries> lines;
  std::vector<PointSeries> points;
  std::vector<HBand> bands;
  std::vector<VSpan> spans;
  std::vector<VMarker> markers;
  std::vector<HLine> hlines;
  std::optional<HeatMap> heatmap;
  std::optional<BarChart> bars;
  LegendPlacement legend = LegendPlacement::Auto;
  bool equal_aspect = false;  // one data unit as long across as up (paths in the plane)
  double height = 220.0;      // pt, the panel's slot including its title and axis labels
};

// Panels stacked top to bottom. With share_x, all panels have one x range and only the
// bottom one shows x tick labels and the x label (set it there). The figure is `width` wide
// and 10 pt (style::kPad) + the title's line (if any) + the panels' heights high.
struct Figure {
  std::string title;
  double width = 640.0;  // pt (= CSS px); the PNG is drawn at a device scale of 2 by default
  std::vector<Panel> panels;
  bool share_x = false;
};

}  // namespace spacearm::graphics::plot
