// The look shared by layout and drawing: type sizes, gaps, line widths (all in pt). A figure is
// shown 1 pt = 1 CSS px (report/figures/FigureSlots.h), so these are the sizes a reader sees:
// tick labels 11 px, nothing smaller than 11.
#pragma once

#include "graphics/plot/Fonts.h"

namespace spacearm::graphics::plot::style {

inline constexpr double kPad = 10.0;  // around the figure
inline constexpr double kTickLength = 4.0;
inline constexpr double kMinorTickLength = 2.5;  // unlabelled ticks of log and symlog axes
inline constexpr double kTickGap = 3.0;          // tick mark to its label
inline constexpr double kLabelGap = 5.0;         // tick labels to the axis label
inline constexpr double kTitleGap = 6.0;         // figure title to the first panel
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
inline constexpr double kLegendTextGap = 6.0;   // a legend's sample to its text
inline constexpr double kLegendMinRow = 10.0;   // a legend row is at least this high
inline constexpr double kBarGroup = 0.8;        // of a category's width
inline constexpr double kBarLabelAngle = 0.6;   // rad, when category labels do not fit
inline constexpr double kBarLabelGap = 6.0;     // side-by-side category labels at least this apart
inline constexpr double kBarMargin = 0.06;      // data margin of a bar chart's y range, away from 0
inline constexpr double kBarMaxGap = 0.6;       // a bar's inset on either side, at most ...
inline constexpr double kBarGapFraction = 0.1;  // ... and at most this part of its slot

// Sizes the layout checks and the guesses it starts from (before the axes are measured).
inline constexpr double kMinFigureWidth = 120.0;
inline constexpr double kMinPanelHeight = 60.0;
inline constexpr double kMinPlotHeight = 20.0;
inline constexpr double kMinPlotWidth = 40.0;
inline constexpr double kPanelGap = 14.0;          // between stacked panels, each with its x axis
inline constexpr double kScaleLineGap = 2.0;       // under a "×10ⁿ" line above the plot
inline constexpr double kGuessAxesWidth = 120.0;   // what axes and pads take of the width (bars)
inline constexpr double kGuessLeftWidth = 60.0;    // y tick and axis labels, after kPad
inline constexpr double kGuessSidesWidth = 80.0;   // both sides together, after the two kPads
inline constexpr double kGuessPlotHeight = 100.0;  // marker label rows do not depend on it

inline TextStyle title() {
  return {13.5, true, ink::text};
}
inline constexpr double kMinTitleSize = 11.0;  // a long title wraps, then shrinks to this
inline TextStyle panelTitle() {
  return {11.5, true, ink::text};
}
inline TextStyle axisLabel() {
  return {11.5, false, ink::text};
}
inline TextStyle tickLabel() {
  return {11.0, false, Color::hex(0x333333)};
}
inline TextStyle legend() {
  return {11.0, false, ink::text};
}
inline TextStyle markerLabel() {
  return {11.0, false, ink::text};
}

}  // namespace spacearm::graphics::plot::style
