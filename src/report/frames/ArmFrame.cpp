// One arm frame: the views of a trace row, their titles, the caption band and the legend.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/JoinedText.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Compose.h"
#include "graphics/render/Filmstrip.h"
#include "model/JointNumbering.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

using graphics::raster::Image;
using graphics::raster::Rgba8;
using graphics::render::Scene;

namespace {

constexpr double kLegendSize = 12;
constexpr double kLegendLineSpacing = 1.5;  // baseline to baseline, in its size, as the caption
constexpr const char* kLegendGap = "    ";  // between the legend's items on a line

}  // namespace

graphics::render::Renderer& ArmFrames::Impl::frameRenderer() const {
  return renderers->get(frameWidth(), opt.height, opt.samples, opt.supersample);
}

std::vector<graphics::render::Viewport> ArmFrames::Impl::frameViewports() const {
  if (!sideBySide()) return {graphics::render::Viewport{0, 0, opt.width, opt.height}};
  return {graphics::render::Viewport{0, 0, opt.width, opt.height},
          graphics::render::Viewport{opt.width + opt.gap_px, 0, opt.width, opt.height}};
}

std::vector<graphics::render::Viewport> ArmFrames::Impl::contentViewports() const {
  std::vector<graphics::render::Viewport> vps = frameViewports();
  for (auto& vp : vps) {
    vp.y += viewBand;
    vp.height -= viewBand;
  }
  return vps;
}

std::vector<std::string> ArmFrames::Impl::titles() const {
  if (sideBySide()) return {"Free-floating system", "DEM (pivot at C₀)"};
  return {"Free-floating system, DEM as green ghost"};
}

// The C0 marker, then the desired ghost, the task's marks and the grid step.
std::vector<std::string> ArmFrames::Impl::legendItems() const {
  std::vector<std::string> items;
  if (opt.show_com)
    items.push_back(sideBySide() ? "⊕ C₀ (system centre of mass) / DEM pivot" : "⊕ C₀ = DEM pivot");
  if (desired()) items.push_back("faint: desired pose");
  if (task()) items.push_back("dashed: desired path, × target");
  if (gridStep > 0)
    items.push_back("grid " + graphics::render::formatFixed(gridStep, gridStep < 0.1 ? 2 : 1) +
                    " m");
  return items;
}

// The C0 marker on a line, the rest on the next.
std::vector<std::string> ArmFrames::Impl::legend() const {
  std::vector<std::string> items = legendItems(), lines;
  if (opt.show_com && !items.empty()) {
    lines.push_back(items.front());
    items.erase(items.begin());
  }
  if (!items.empty()) lines.push_back(base::joined(items, kLegendGap));
  return lines;
}

std::vector<std::string> ArmFrames::Impl::legendRows() const {
  const double room = frameWidth() - 2 * graphics::render::CaptionStyle().paddingX;
  std::vector<std::string> rows;
  for (const std::string& item : legendItems()) {
    const std::string longer = rows.empty() ? item : rows.back() + kLegendGap + item;
    if (!rows.empty() && legendWidth({longer}) <= room)
      rows.back() = longer;
    else
      rows.push_back(item);
  }
  return rows;
}

double ArmFrames::Impl::legendWidth(const std::vector<std::string>& lines) const {
  double width = 0;
  for (const auto& l : lines)
    width = std::max(width, graphics::raster::measureText(*font, l, kLegendSize).width);
  return width;
}

std::vector<std::string> ArmFrames::Impl::legendBeside(std::vector<std::string> lg,
                                                       const std::vector<std::string>& captionLines,
                                                       int width) const {
  if (captionLines.size() < lg.size()) lg = {base::joined(lg, kLegendGap)};
  const graphics::render::CaptionStyle cs;
  if (lg.empty() ||
      captionWidth(captionLines) + 2 * cs.columnGapPx + legendWidth(lg) + cs.paddingX > width)
    return {};
  return lg;
}

double ArmFrames::Impl::captionWidth(const std::vector<std::string>& lines) const {
  const graphics::render::CaptionStyle cs;
  return cs.paddingX + graphics::render::captionTextWidth(lines, *font, cs);
}

graphics::render::FrameStatus ArmFrames::Impl::widestStatus() const {
  graphics::render::FrameStatus widest;
  widest.torqueSymbol = torqueSymbol;
  widest.time = -std::max(std::abs(t.front()), std::abs(t.back()));
  for (int k = 0; k < n; ++k) {
    widest.jointLabels.push_back(model::jointLabel(k));
    if (k < static_cast<int>(jointNames.size())) widest.jointNames.push_back(jointNames[k]);
    double qMax = 0, tauMax = 0;
    for (std::size_t r = 0; r < t.size(); ++r) {
      qMax = std::max(qMax, std::abs(q[r](k)));
      if (!tau.empty() && std::isfinite(tau[r](k))) tauMax = std::max(tauMax, std::abs(tau[r](k)));
    }
    widest.jointAngles.push_back(-qMax);
    if (!tau.empty()) widest.torques.push_back(-tauMax);
  }
  return widest;
}

int ArmFrames::Impl::captionJointsPerLine() const {
  return graphics::render::statusJointsPerLine(widestStatus(), *font, frameWidth());
}

bool ArmFrames::Impl::legendNeedsALine() const {
  if (!opt.titles) return false;
  const std::vector<std::string> lg = legend();
  if (!opt.caption || lg.empty()) return !lg.empty();
  const std::vector<std::string> lines =
      graphics::render::statusLines(widestStatus(), jointsPerLine);
  return legendBeside(lg, lines, frameWidth()).empty();
}

Image ArmFrames::Impl::drawViews(std::size_t row,
                                 const std::vector<graphics::render::Viewport>& vps) const {
  const std::vector<Scene> sc = scenes(row, Decor::All, &camera);
  const std::vector<graphics::render::Viewport> content = contentViewports();
  std::vector<graphics::render::View> views;
  for (std::size_t i = 0; i < sc.size(); ++i)
    views.push_back(graphics::render::View{&sc[i], camera, content[i]});
  Image img = frameRenderer().render(views);
  if (sideBySide())
    graphics::raster::fillRect(img, opt.width, 0, opt.gap_px, opt.height, kFrameGap);
  if (opt.titles) {
    // The title of each view in its top-left corner (as drawViewTitles places them).
    const graphics::raster::TextMetrics tm = graphics::raster::measureText(*font, "Hg", kTitleSize);
    std::vector<graphics::raster::TextItem> items;
    const auto names = titles();
    for (std::size_t i = 0; i < vps.size(); ++i) {
      graphics::raster::TextItem it;
      it.text = names[i];
      it.style = {font.get(), kTitleSize, graphics::raster::UnitRgba::of(kFrameTitle)};
      it.x = vps[i].x + std::round(0.7 * kTitleSize);
      it.baselineY = vps[i].y + std::round(0.5 * kTitleSize + tm.ascent);
      items.push_back(it);
    }
    drawInBand(img, items, tm);
  }
  return img;
}

Image ArmFrames::Impl::withCaption(const Image& img, std::size_t row,
                                   std::vector<std::string>& lg) const {
  graphics::render::FrameStatus st;
  st.time = t[row];
  for (int k = 0; k < n; ++k) st.jointLabels.push_back(model::jointLabel(k));
  st.jointNames = jointNames;
  st.jointAngles.assign(q[row].data(), q[row].data() + n);
  if (!tau.empty()) st.torques.assign(tau[row].data(), tau[row].data() + n);
  st.torqueSymbol = torqueSymbol;
  std::vector<std::string> lines = graphics::render::statusLines(st, jointsPerLine);
  // The legend's own lines, at the band's foot.
  if (legendLine) lines.insert(lines.end(), ownLegend.size(), "");
  // addCaption's band, drawn under a one-row stand-in so that Cairo converts only the band
  // (drawing on the whole frame costs ~4 ms); the same pixels as addCaption(img, ...).
  const Image band =
      graphics::render::addCaption(Image(img.width(), 1, Rgba8{255, 255, 255, 255}), lines, *font);
  Image out(img.width(), img.height() + band.height() - 1);
  graphics::raster::blit(out, img, 0, 0);
  graphics::raster::blit(out, graphics::raster::crop(band, 0, 1, band.width(), band.height() - 1),
                         0, img.height());
  const graphics::render::CaptionStyle cs;
  const graphics::raster::TextMetrics cm =
      graphics::raster::measureText(*font, "Hg", cs.fontSizePx);
  const double top = img.height() + 1 + cs.paddingY;
  const double step = cs.fontSizePx * cs.lineSpacing;
  if (legendLine) {  // on the band's last lines, kept for it
    if (!lg.empty()) drawOwnLegend(out, top + cm.ascent, lines.size() - ownLegend.size(), step);
    lg.clear();
    return out;
  }
  // The legend right-aligned in the band, on the caption's baselines, when it fits there.
  const std::vector<std::string> beside = legendBeside(lg, lines, out.width());
  if (beside.empty()) return out;
  std::vector<graphics::raster::TextItem> items;
  for (std::size_t r = 0; r < beside.size(); ++r) {
    graphics::raster::TextItem it;
    it.text = beside[r];
    it.style = {font.get(), kLegendSize, graphics::raster::UnitRgba::of(kFrameLegend)};
    it.align = graphics::raster::HAlign::Right;
    it.x = out.width() - cs.paddingX;
    it.baselineY = std::round(top + cm.ascent + r * step);
    items.push_back(it);
  }
  drawInBand(out, items, graphics::raster::measureText(*font, "Hg", kLegendSize));
  lg.clear();
  return out;
}

void ArmFrames::Impl::drawOwnLegend(Image& img, double lineZero, std::size_t first,
                                    double step) const {
  std::vector<graphics::raster::TextItem> items;
  for (std::size_t r = 0; r < ownLegend.size(); ++r) {
    graphics::raster::TextItem it;
    it.text = ownLegend[r];
    it.style = {font.get(), kLegendSize, graphics::raster::UnitRgba::of(kFrameLegend)};
    it.x = graphics::render::CaptionStyle().paddingX;
    it.baselineY = std::round(lineZero + (first + r) * step);
    items.push_back(it);
  }
  drawInBand(img, items, graphics::raster::measureText(*font, "Hg", kLegendSize));
}

Image ArmFrames::Impl::render(std::size_t row) const {
  if (row >= t.size()) {
    throw std::out_of_range("ArmFrames: row " + std::to_string(row) + " of a trace of " +
                            std::to_string(t.size()) + " rows");
  }
  const auto vps = frameViewports();
  const Image img = drawViews(row, vps);
  std::vector<std::string> lg = opt.titles ? legend() : std::vector<std::string>{};
  Image out = opt.caption ? withCaption(img, row, lg) : img;
  if (!lg.empty()) {  // no caption (or no room in it): a band of its own under the views
    const graphics::raster::TextMetrics m = graphics::raster::measureText(*font, "Hg", kLegendSize);
    const int pad = static_cast<int>(std::round(0.5 * kLegendSize));
    const int step = static_cast<int>(std::round(kLegendSize * kLegendLineSpacing));
    const int rows = static_cast<int>(ownLegend.size());
    const int height =
        static_cast<int>(std::ceil(m.ascent + m.descent)) + 2 * pad + (rows - 1) * step;
    Image band(out.width(), out.height() + height, Rgba8{255, 255, 255, 255});
    graphics::raster::blit(band, out, 0, 0);
    drawOwnLegend(band, out.height() + pad + m.ascent, 0, step);
    return band;
  }
  return out;
}

void ArmFrames::Impl::drawInBand(Image& img, std::vector<graphics::raster::TextItem> items,
                                 const graphics::raster::TextMetrics& m) const {
  if (items.empty()) return;
  double top = items.front().baselineY, bottom = top;
  for (const auto& it : items) {
    top = std::min(top, it.baselineY);
    bottom = std::max(bottom, it.baselineY);
  }
  const int y0 = std::max(0, static_cast<int>(std::floor(top - m.ascent)) - 2);
  const int y1 = std::min(img.height(), static_cast<int>(std::ceil(bottom + m.descent)) + 2);
  if (y1 <= y0) return;
  Image band = graphics::raster::crop(img, 0, y0, img.width(), y1 - y0);
  for (auto& it : items) it.baselineY -= y0;
  graphics::raster::drawText(band, items);
  graphics::raster::blit(img, band, 0, y0);
}

graphics::raster::Image ArmFrames::frame(std::size_t row) const {
  return impl_->render(row);
}

std::size_t ArmFrames::middleRow() const {
  const auto& t = impl_->t;
  return graphics::render::nearestSamples(t, {(t.front() + t.back()) / 2}).front();
}

Eigen::Vector2d ArmFrames::toFramePixel(const Eigen::Vector3d& world, int view) const {
  const auto vps = impl_->contentViewports();
  if (view < 0 || view >= static_cast<int>(vps.size())) {
    throw std::out_of_range("ArmFrames: the frame has " + std::to_string(vps.size()) + " view(s)");
  }
  const graphics::render::Viewport& vp = vps[view];
  return impl_->camera.toPixel(world, vp.width, vp.height) + Eigen::Vector2d(vp.x, vp.y);
}

}  // namespace spacearm::report
