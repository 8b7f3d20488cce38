// Ghost overlays and side-by-side views.
#include "graphics/render/Compose.h"

#include <algorithm>
#include <cmath>

#include "graphics/raster/Text.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

Color tinted(const Color& c, const GhostStyle& style) {
  if (!style.tint) return c;
  const float k = std::clamp(style.tintMix, 0.0f, 1.0f);
  return c * (1 - k) + style.tintColor * k;
}

void appendGhost(Scene& out, const Scene& ghost, const GhostStyle& style) {
  const float a = std::clamp(style.opacity, 0.0f, 1.0f);
  for (Solid s : ghost.solids) {
    s.opacity = std::min(s.opacity, 1.0f) * a;
    s.color = tinted(s.color, style);
    s.ghostGroup = style.group;
    out.solids.push_back(s);
  }
  for (Segment s : ghost.segments) {
    s.opacity = std::min(s.opacity, 1.0f) * a;
    s.color = tinted(s.color, style);
    out.segments.push_back(s);
  }
}

}  // namespace

Scene overlay(const Scene& base, const Scene& ghost, const GhostStyle& style) {
  Scene out = base;
  appendGhost(out, ghost, style);
  return out;
}

raster::Image renderSideBySide(Renderer& renderer, const std::vector<const Scene*>& scenes,
                               const std::vector<Camera>& cameras, int gapPx,
                               raster::Rgba8 gapColor) {
  if (scenes.empty() || scenes.size() != cameras.size()) {
    throw RenderError("renderSideBySide: need one camera per scene, and at least one scene");
  }
  const std::vector<Viewport> vps =
      sideBySide(renderer.width(), renderer.height(), static_cast<int>(scenes.size()), gapPx);
  std::vector<View> views;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    View v;
    v.scene = scenes[i];
    v.camera = cameras[i];
    v.viewport = vps[i];
    views.push_back(v);
  }
  raster::Image out = renderer.render(views);
  for (std::size_t i = 0; i + 1 < vps.size(); ++i) {
    raster::fillRect(out, vps[i].x + vps[i].width, 0, gapPx, out.height(), gapColor);
  }
  raster::fillRect(out, vps.back().x + vps.back().width, 0, out.width(), out.height(), gapColor);
  return out;
}

void drawViewTitles(raster::Image& image, const std::vector<Viewport>& viewports,
                    const std::vector<std::string>& titles, const raster::Font& font, double sizePx,
                    raster::Rgba8 color) {
  std::vector<raster::TextItem> items;
  const raster::TextStyle style{&font, sizePx, raster::UnitRgba::of(color)};
  const raster::TextMetrics m = raster::measureText(font, "Hg", sizePx);
  for (std::size_t i = 0; i < viewports.size() && i < titles.size(); ++i) {
    raster::TextItem it;
    it.text = titles[i];
    it.style = style;
    it.x = viewports[i].x + std::round(0.7 * sizePx);
    it.baselineY = viewports[i].y + std::round(0.5 * sizePx + m.ascent);
    items.push_back(it);
  }
  raster::drawText(image, items);
}

}  // namespace spacearm::graphics::render
