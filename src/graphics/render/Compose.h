// Two scenes in one frame: a ghost overlay (desired pose, DEM) or viewports side by side.
#pragma once

#include <string>
#include <vector>

#include "graphics/raster/Font.h"
#include "graphics/render/Renderer.h"
#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

struct GhostStyle {
  float opacity = 0.30f;  // multiplies each primitive's opacity
  bool tint = false;      // mix the colours towards tintColor
  Color tintColor = Color(0.55f, 0.58f, 0.65f);
  float tintMix = 0.6f;
  int group = 1;  // ghost group (each group blends as one layer; the base's ghosts are group 0)
};

// base, plus the solids and segments of ghost made faint (ghost's grid, lighting and background
// are not used).
Scene overlay(const Scene& base, const Scene& ghost, const GhostStyle& style = GhostStyle());

// Scenes in equal viewports side by side, gap pixels of gapColor between them, each from its
// camera; the cameras should be framed for the viewport's aspect (sideBySide(...)[i]).
raster::Image renderSideBySide(Renderer& renderer, const std::vector<const Scene*>& scenes,
                               const std::vector<Camera>& cameras, int gapPx,
                               raster::Rgba8 gapColor = raster::Rgba8{214, 217, 222, 255});

// A title in the top-left corner of each viewport.
void drawViewTitles(raster::Image& image, const std::vector<Viewport>& viewports,
                    const std::vector<std::string>& titles, const raster::Font& font,
                    double sizePx = 14, raster::Rgba8 color = raster::Rgba8{34, 34, 38, 255});

}  // namespace spacearm::graphics::render
