// The figure slots of the report's pages: the one place that says how wide each figure is shown.
#pragma once

namespace spacearm::report {

// A figure is drawn kHalfSlot or kFullSlot pt wide and shown that many CSS px wide: 1 pt of the
// drawing is 1 CSS px, so type sized in pt has that size on the page, and the PNG is drawn at
// kFigureDensity device px per CSS px (sharp on high-density screens). The page gives each
// image its CSS size in width/height attributes (from the file's pixels over its density);
// assets/style.css only caps it at the column's width. At 1400 CSS px the page's column is
// 946 px wide (style.css): two half slots side by side, each in a box 18 px wider (padding and
// border), with a 22 px gap, take 938 px of it (2 x (440 + 18) + 22); a full slot's box is
// 938 px. At 800 px the column is 752 px: half slots keep their size, full slots are scaled to
// fit (their 14-15 px captions to 11-12 px).
inline constexpr double kHalfSlot = 440.0;
inline constexpr double kFullSlot = 920.0;
inline constexpr double kFigureDensity = 2.0;  // PNG pixels per CSS px of the plot figures
inline constexpr double kFrameDensity = 1.0;   // the arm frames are rendered 1:1 (OSMesa)

}  // namespace spacearm::report
