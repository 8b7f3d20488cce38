// Colours of the figures: an RGBA value type and the Okabe-Ito colour-blind-safe palette.
#pragma once

#include <cstddef>
#include <cstdint>

namespace spacearm::graphics::plot {

// Components in [0, 1], straight (not premultiplied) alpha.
struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;

  // 0xRRGGBB.
  static constexpr Color hex(std::uint32_t rgb, double alpha = 1.0) {
    return {((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0, alpha};
  }
  constexpr Color withAlpha(double alpha) const { return {r, g, b, alpha}; }
  friend constexpr bool operator==(const Color& a, const Color& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
  }
  friend constexpr bool operator!=(const Color& a, const Color& b) { return !(a == b); }
};

// Okabe & Ito (2008), "Color Universal Design": eight colours told apart by readers with any
// common form of colour-vision deficiency.
namespace okabe_ito {
inline constexpr Color black = Color::hex(0x000000);
inline constexpr Color orange = Color::hex(0xE69F00);
inline constexpr Color sky_blue = Color::hex(0x56B4E9);
inline constexpr Color bluish_green = Color::hex(0x009E73);
inline constexpr Color yellow = Color::hex(0xF0E442);
inline constexpr Color blue = Color::hex(0x0072B2);
inline constexpr Color vermillion = Color::hex(0xD55E00);
inline constexpr Color reddish_purple = Color::hex(0xCC79A7);
}  // namespace okabe_ito

// The default colour of the i-th series: the Okabe-Ito colours, the strongest on white first
// (blue, vermillion, bluish green, reddish purple, orange, sky blue, black, yellow), cycling.
Color seriesColor(std::size_t i);

// Neutral colours of the frame, text and grid.
namespace ink {
inline constexpr Color text = Color::hex(0x1A1A1A);
inline constexpr Color frame = Color::hex(0x4D4D4D);
inline constexpr Color grid = Color::hex(0xE3E3E3);
inline constexpr Color background = Color::hex(0xFFFFFF);
}  // namespace ink

}  // namespace spacearm::graphics::plot
