// The look shared by layout and drawing: type sizes, gaps, line widths (all in pt).
#pragma once

#include "report/plot/Text.h"

namespace spacearm::plot::style {

inline constexpr double kPad = 10.0;  // around the figure
inline constexpr double kTickLength = 4.0;
inline constexpr double kTickGap = 3.0;   // tick mark to its label
inline constexpr double kLabelGap = 5.0;  // tick labels to the axis label
inline constexpr double kTitleGap = 6.0;  // figure title to the first panel
inline constexpr double kPanelTitleGap = 4.0;
inline constexpr double kPanelTopGap = 8.0;  // above a plot area
inline constexpr double kSharedGap = 10.0;   // between stacked panels sharing x
inline constexpr double kMargin = 0.04;      // data margin of automatic ranges
inline constexpr double kFrameWidth = 0.9;
inline constexpr double kGridWidth = 0.7;
inline constexpr double kColorbarGap = 12.0;
inline constexpr double kColorbarWidth = 12.0;
inline constexpr double kLegendGap = 10.0;  // plot (or colour bar) to an outside legend
inline constexpr double kLegendInset = 6.0;
inline constexpr double kLegendPad = 6.0;
inline constexpr double kLegendSample = 22.0;
inline constexpr double kLegendRowGap = 3.0;
inline constexpr double kBarGroup = 0.8;       // of a category's width
inline constexpr double kBarLabelAngle = 0.6;  // rad, when category labels do not fit

inline TextStyle title() {
  return {14.0, true, ink::text};
}
inline TextStyle panelTitle() {
  return {11.0, true, ink::text};
}
inline TextStyle axisLabel() {
  return {10.5, false, ink::text};
}
inline TextStyle tickLabel() {
  return {9.5, false, Color::hex(0x333333)};
}
inline TextStyle legend() {
  return {9.5, false, ink::text};
}
inline TextStyle markerLabel() {
  return {9.0, false, ink::text};
}

}  // namespace spacearm::plot::style
