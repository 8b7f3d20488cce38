// Where everything of a figure goes: plot areas, data-to-page maps, ticks, colour bars, legend.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "graphics/plot/Geometry.h"
#include "graphics/plot/Legend.h"
#include "graphics/plot/Ticks.h"

namespace spacearm::graphics::plot {

struct AxisLayout {
  double min = 0.0, max = 1.0;  // the axis range in data units
  TickSet ticks;                // the labelled ticks inside the range
  TickLabels labels;
  AxisScale scale;            // the range and ticks are placed linearly in scale.forward
  std::vector<double> minor;  // unlabelled ticks (log and symlog axes)
};

// A vertical marker's label, above the plot area (never over data), centred on its line and
// moved up a row when it would overlap an earlier label.
struct MarkerLabel {
  Rect box;     // empty (w = 0) for a marker without a label or off the axis
  int row = 0;  // 0 just above the plot
};

// All in pt, page coordinates (y down). A PNG drawn at scale s has pixel (s x, s y).
struct PanelLayout {
  Rect slot;                  // the panel's share of the figure
  Rect plot;                  // the plot area: data maps into it
  double title_bottom = 0.0;  // the panel title's bottom (its last line sits on it)
  // The panel title wrapped to the figure's width (as many lines as it needs), and the box it
  // takes: from the plot's left edge, or further left when a line would pass the figure's right
  // pad.
  std::vector<std::string> title_lines;
  Rect title_box;
  AxisMap x, y;
  AxisLayout x_axis, y_axis;
  bool x_tick_labels = true;  // false for upper panels sharing x
  bool x_label = true;
  bool x_labels_rotated = false;             // bar categories that did not fit side by side
  std::vector<std::string> category_labels;  // bar panels: the x labels at 0, 1, ...

  // Heat map panels: the colour bar, vmin at its bottom, vmax at its top.
  std::optional<Rect> colorbar;
  AxisMap colorbar_map;
  AxisLayout colorbar_axis;
  double vmin = 0.0, vmax = 1.0;

  std::vector<Color> line_colors, point_colors, bar_colors;  // resolved series colours
  std::vector<MarkerLabel> marker_labels;                    // one per marker (empty box: none)
  std::vector<LegendEntry> legend_entries;
  LegendChoice legend;
};

struct FigureLayout {
  double width = 0.0, height = 0.0;
  TextStyle title_style;                 // the figure title's type (smaller if it is long)
  std::vector<std::string> title_lines;  // the title wrapped to the width (up to three lines)
  std::vector<PanelLayout> panels;
};

// Checks the figure (sizes of x/y, heat map grid, bars) and lays it out; throws
// std::invalid_argument on malformed input. Same figure, same layout on every surface.
FigureLayout layoutFigure(const Figure& figure, const Fonts& fonts);

}  // namespace spacearm::graphics::plot
