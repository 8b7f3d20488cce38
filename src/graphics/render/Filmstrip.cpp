// Filmstrip layout, its sample times and time stamps.
#include "graphics/render/Filmstrip.h"

#include <algorithm>
#include <cmath>

#include "graphics/raster/Text.h"
#include "graphics/render/Caption.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

raster::Image makeFilmstrip(const std::vector<raster::Image>& frames,
                            const std::vector<std::string>& labels, const raster::Font& font,
                            const FilmstripStyle& style) {
  if (frames.empty()) throw RenderError("makeFilmstrip: no frames");
  if (!labels.empty() && labels.size() != frames.size()) {
    throw RenderError("makeFilmstrip: " + std::to_string(labels.size()) + " labels for " +
                      std::to_string(frames.size()) + " frames");
  }
  const int w = frames.front().width(), h = frames.front().height();
  for (const raster::Image& f : frames) {
    if (f.width() != w || f.height() != h) {
      throw RenderError("makeFilmstrip: the frames differ in size");
    }
  }
  const int n = static_cast<int>(frames.size());
  const int tileW = w + 2, tileH = h + 2;  // with the border
  // A label's lines are split at '\n': the band grows by a line for each line past the first.
  std::vector<std::vector<std::string>> lines;
  std::size_t most = 1;
  for (const std::string& label : labels) {
    std::vector<std::string> l;
    for (std::size_t from = 0;;) {
      const std::size_t at = label.find('\n', from);
      l.push_back(label.substr(from, at == std::string::npos ? std::string::npos : at - from));
      if (at == std::string::npos) break;
      from = at + 1;
    }
    most = std::max(most, l.size());
    lines.push_back(std::move(l));
  }
  const int lineStep = static_cast<int>(std::lround(style.labelSizePx * 1.3));
  const int band = labels.empty() ? 0 : style.labelBandPx + static_cast<int>(most - 1) * lineStep;
  raster::Image out(2 * style.paddingPx + n * tileW + (n - 1) * style.gapPx,
                    2 * style.paddingPx + tileH + band, style.background);
  std::vector<raster::TextItem> items;
  const raster::TextMetrics m = raster::measureText(font, "0", style.labelSizePx);
  for (int i = 0; i < n; ++i) {
    const int x = style.paddingPx + i * (tileW + style.gapPx);
    const int y = style.paddingPx;
    raster::fillRect(out, x, y, tileW, tileH, style.border);
    raster::blit(out, frames[i], x + 1, y + 1);
    if (!labels.empty()) {
      // The lines centred in the band as a block, each centred under the tile.
      const std::vector<std::string>& l = lines[i];
      const double first =
          y + tileH +
          (band - (static_cast<int>(l.size()) - 1) * lineStep + m.ascent - m.descent) / 2.0;
      for (std::size_t k = 0; k < l.size(); ++k) {
        raster::TextItem it;
        it.text = l[k];
        it.x = x + tileW / 2.0;
        it.baselineY = std::round(first + static_cast<double>(k) * lineStep);
        it.style = {&font, style.labelSizePx, raster::UnitRgba::of(style.text)};
        it.align = raster::HAlign::Center;
        items.push_back(it);
      }
    }
  }
  raster::drawText(out, items);
  return out;
}

std::vector<double> filmstripTimes(double t0, double t1, int count) {
  if (count < 1) throw RenderError("filmstripTimes: count must be at least 1");
  std::vector<double> t;
  if (count == 1) return {t0};
  for (int i = 0; i < count; ++i) t.push_back(t0 + (t1 - t0) * i / (count - 1));
  return t;
}

std::vector<std::size_t> nearestSamples(const std::vector<double>& sampleTimes,
                                        const std::vector<double>& wanted) {
  if (sampleTimes.empty()) throw RenderError("nearestSamples: no sample times");
  std::vector<std::size_t> out;
  for (double w : wanted) {
    const auto it = std::lower_bound(sampleTimes.begin(), sampleTimes.end(), w);
    std::size_t i = static_cast<std::size_t>(it - sampleTimes.begin());
    if (i == sampleTimes.size()) {
      i = sampleTimes.size() - 1;
    } else if (i > 0 && std::abs(sampleTimes[i - 1] - w) <= std::abs(sampleTimes[i] - w)) {
      i = i - 1;
    }
    out.push_back(i);
  }
  return out;
}

std::string timeLabel(double t, int decimals) {
  return "t = " + formatFixed(t, decimals) + " s";
}

}  // namespace spacearm::graphics::render
