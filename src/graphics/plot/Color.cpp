// The default series colour cycle over the Okabe-Ito palette.
#include "graphics/plot/Color.h"

#include <array>

namespace spacearm::graphics::plot {

Color seriesColor(std::size_t i) {
  static constexpr std::array<Color, 8> cycle = {
      okabe_ito::blue,   okabe_ito::vermillion, okabe_ito::bluish_green, okabe_ito::reddish_purple,
      okabe_ito::orange, okabe_ito::sky_blue,   okabe_ito::black,        okabe_ito::yellow};
  return cycle[i % cycle.size()];
}

}  // namespace spacearm::graphics::plot
