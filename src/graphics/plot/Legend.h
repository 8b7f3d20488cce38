// The legend: its entries and the choice of the place where it hides the least data.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Geometry.h"

namespace spacearm::graphics::plot {

struct LegendEntry {
  enum class Kind { Line, Points, Fill } kind = Kind::Line;
  std::string name;
  Color color;
  Dash dash = Dash::Solid;
  double width = 1.5;
  MarkerShape shape = MarkerShape::Circle;
  double size = 5.0;
};

struct LegendChoice {
  LegendPlacement placement = LegendPlacement::Hidden;  // a corner, Outside or Hidden
  Rect box;
  std::size_t covered = 0;  // data samples under the box (0 outside)
};

// The box of size (w, h) in each corner of plot (inset by `inset`), in the order upper right,
// upper left, lower right, lower left, and the number of `samples` (data on the page) under
// each (the box grown by 2 pt). Auto takes the first corner with none under it, else Outside
// (the box to the right of the plot at x = outside_x, top aligned). A fixed corner is taken as
// asked.
LegendChoice chooseLegendPlace(const Rect& plot, double w, double h,
                               const std::vector<Point>& samples, LegendPlacement wanted,
                               double inset, double outside_x);

// The corner box of `corner` (one of the four corner placements).
Rect legendCornerBox(const Rect& plot, double w, double h, LegendPlacement corner, double inset);

// Points every `step` pt along the polyline (a non-finite point breaks it), kept inside clip:
// what a line hides of the page, for counting.
void samplePolyline(const std::vector<Point>& pts, double step, const Rect& clip,
                    std::vector<Point>& out);

}  // namespace spacearm::graphics::plot
