// A caption band under a frame: time, joint angles and torques in tab-aligned columns.
#pragma once

#include <string>
#include <vector>

#include "graphics/raster/Font.h"
#include "graphics/raster/Image.h"

namespace spacearm::graphics::render {

struct CaptionStyle {
  double fontSizePx = 15;
  double lineSpacing = 1.5;  // baseline to baseline, in font sizes
  int paddingX = 14, paddingY = 9;
  int columnGapPx = 26;
  raster::Rgba8 background = raster::Rgba8{255, 255, 255, 255};
  raster::Rgba8 text = raster::Rgba8{34, 34, 38, 255};
  raster::Rgba8 rule = raster::Rgba8{212, 214, 219, 255};  // a 1-pixel line between frame and band
};

// The frame with a band below it holding the lines; '\t' separates columns, which are aligned
// across lines. The font size is the style's, always: the band's height depends only on the
// style and the number of lines, so the frames of a run (an animation) keep one size whatever
// their text says. A line that would pass the right padding is cut there, its last shown cell
// ending in "…" (statusJointsPerLine chooses lines that fit).
raster::Image addCaption(const raster::Image& frame, const std::vector<std::string>& lines,
                         const raster::Font& font, const CaptionStyle& style = CaptionStyle());

// The width addCaption's aligned columns take (the padding not included).
double captionTextWidth(const std::vector<std::string>& lines, const raster::Font& font,
                        const CaptionStyle& style = CaptionStyle());

// What the caption of an arm frame says.
struct FrameStatus {
  double time = 0;                       // s
  std::vector<std::string> jointLabels;  // e.g. {"2", "3"}; empty: "1", "2", ...
  // Each joint's name ("" or none: unnamed), before its angle: "elbow: q₄ = 10.0°".
  std::vector<std::string> jointNames;
  std::vector<double> jointAngles;  // rad, shown in degrees
  std::vector<double> torques;      // N m, same joints (may be empty)
  // "τ" for the torque the joint gets, "u" for the controller's (the two differ by a disturbance).
  std::string torqueSymbol = "τ";
  int timeDecimals = 2, angleDecimals = 1, torqueDecimals = 2;
};

// Two lines: "t = 1.25 s \t q₂ = 10.0° \t q₃ = −4.5°" and " \t τ₂ = 1.20 N·m \t τ₃ = ...".
// With jointsPerLine > 0 the joints are wrapped that many to a line pair (angles over torques,
// the time column first, empty after the first pair): ceil(joints / jointsPerLine) pairs.
std::vector<std::string> statusLines(const FrameStatus& status, int jointsPerLine = 0);

// The most joints per line (at least 1) for which statusLines(widest, k) fit a frame of the
// given width in addCaption. `widest` holds the widest values a run shows (e.g. each joint's
// largest magnitude, negated for the minus sign), so that every frame of the run fits in the
// same lines.
int statusJointsPerLine(const FrameStatus& widest, const raster::Font& font, int frameWidth,
                        const CaptionStyle& style = CaptionStyle());

// Fixed-point text with a real minus sign and no negative zero ("−0.00" prints as "0.00").
std::string formatFixed(double value, int decimals);

}  // namespace spacearm::graphics::render
