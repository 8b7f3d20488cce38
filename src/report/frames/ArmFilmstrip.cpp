// The filmstrip: small tiles of the run's poses side by side, each with its time or instant.
#include <stdexcept>

#include "graphics/render/Compose.h"
#include "graphics/render/Filmstrip.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

using graphics::raster::Image;
using graphics::render::Scene;

namespace {

constexpr int kTileGapPx = 4;  // between the stacked views of a filmstrip tile

}  // namespace

Image ArmFrames::Impl::tile(std::size_t row) const {
  const int w = opt.tile_width, h = opt.tile_height;
  graphics::render::Renderer& tileRenderer =
      renderers->get(w, sideBySide() ? 2 * h + kTileGapPx : h, opt.samples, opt.supersample);
  const std::vector<Scene> sc = scenes(row, Decor::All, &tileCamera);
  std::vector<graphics::render::Viewport> vps{graphics::render::Viewport{0, 0, w, h}};
  if (sideBySide()) vps.push_back(graphics::render::Viewport{0, h + kTileGapPx, w, h});
  std::vector<graphics::render::View> views;
  for (std::size_t i = 0; i < sc.size(); ++i) {
    graphics::render::Viewport content = vps[i];  // under the title band
    content.y += tileBand;
    content.height -= tileBand;
    views.push_back(graphics::render::View{&sc[i], tileCamera, content});
  }
  Image img = tileRenderer.render(views);
  if (sideBySide()) {
    graphics::raster::fillRect(img, 0, h, w, kTileGapPx, kFrameGap);
    graphics::render::drawViewTitles(img, vps, {"free-floating", "DEM"}, *font, kTileTitleSize,
                                     kFrameLegend);
  }
  return img;
}

std::vector<std::size_t> ArmFrames::Impl::rowsAt(int count) const {
  return graphics::render::nearestSamples(
      t, graphics::render::filmstripTimes(t.front(), t.back(), count));
}

graphics::raster::Image ArmFrames::filmstrip(int count) const {
  if (count < 1) throw std::invalid_argument("ArmFrames::filmstrip: count must be at least 1");
  std::vector<Image> tiles;
  std::vector<std::string> labels;
  for (std::size_t r : impl_->rowsAt(count)) {
    tiles.push_back(impl_->tile(r));
    labels.push_back(graphics::render::timeLabel(impl_->t[r]));
  }
  return graphics::render::makeFilmstrip(tiles, labels, *impl_->font);
}

graphics::raster::Image ArmFrames::filmstrip(const std::vector<FilmstripInstant>& instants) const {
  if (instants.empty()) throw std::invalid_argument("ArmFrames::filmstrip: no instants");
  std::vector<double> times;
  for (const auto& i : instants) times.push_back(i.t);
  const std::vector<std::size_t> rows = graphics::render::nearestSamples(impl_->t, times);
  std::vector<Image> tiles;
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    tiles.push_back(impl_->tile(rows[k]));
    labels.push_back(filmstripLabel({impl_->t[rows[k]], instants[k].what}));
  }
  return graphics::render::makeFilmstrip(tiles, labels, *impl_->font);
}

}  // namespace spacearm::report
