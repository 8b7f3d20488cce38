// A filmstrip: a few poses of a motion side by side, each with its time stamp below it.
#pragma once

#include <string>
#include <vector>

#include "graphics/raster/Font.h"
#include "graphics/raster/Image.h"

namespace spacearm::graphics::render {

struct FilmstripStyle {
  int gapPx = 10;      // between tiles
  int paddingPx = 10;  // around the strip
  double labelSizePx = 14;
  int labelBandPx = 26;
  raster::Rgba8 background = raster::Rgba8{255, 255, 255, 255};
  raster::Rgba8 text = raster::Rgba8{34, 34, 38, 255};
  raster::Rgba8 border = raster::Rgba8{200, 203, 209, 255};  // 1-pixel frame around each tile
};

// Tiles of one size, left to right, each with its label centred under it; a label's lines are
// split at '\n' (the band below the tiles grows by a line for each one past the first).
raster::Image makeFilmstrip(const std::vector<raster::Image>& frames,
                            const std::vector<std::string>& labels, const raster::Font& font,
                            const FilmstripStyle& style = FilmstripStyle());

// count times from t0 to t1, both ends included, evenly spaced.
std::vector<double> filmstripTimes(double t0, double t1, int count = 6);

// For each wanted time, the index of the nearest of the (sorted) sample times.
std::vector<std::size_t> nearestSamples(const std::vector<double>& sampleTimes,
                                        const std::vector<double>& wanted);

// "t = 2.50 s".
std::string timeLabel(double t, int decimals = 2);

}  // namespace spacearm::graphics::render
