// The supersampled frame read back from the context and filtered down to the frame (internal).
#pragma once

#include "graphics/raster/Image.h"
#include "graphics/render/OffscreenContext.h"

namespace spacearm::graphics::render {

// Each frame pixel the rounded mean of its scale x scale device pixels (a box filter: the
// supersampled frame's antialiasing), read a band of rows at a time.
raster::Image readDownsampled(OffscreenContext& ctx, int scale);

}  // namespace spacearm::graphics::render
