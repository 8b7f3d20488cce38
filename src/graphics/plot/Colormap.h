// Perceptual colormaps for heat maps: value in [0, 1] to colour (viridis by default).
#pragma once

#include "graphics/plot/Color.h"

namespace spacearm::graphics::plot {

enum class Colormap {
  Viridis,  // perceptually uniform, colour-blind safe, dark purple (0) to yellow (1)
};

// The colour of t in [0, 1] (clamped; NaN gives a neutral grey). Viridis is matplotlib's
// 256-entry table, looked up as matplotlib does: entry min(255, floor(256 t)).
Color colormapColor(Colormap map, double t);

}  // namespace spacearm::graphics::plot
