// Filmstrip layout, its sample times and time stamps.
#include "report/render/Filmstrip.h"

#include <algorithm>
#include <cmath>

#include "report/render/Caption.h"
#include "report/render/RenderError.h"
#include "report/render/Text.h"

namespace spacearm::render {

raster::Image makeFilmstrip(const std::vector<raster::Image>& frames,
                            const std::vector<std::string>& labels, const Font& font,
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
  const int band = labels.empty() ? 0 : style.labelBandPx;
  raster::Image out(2 * style.paddingPx + n * tileW + (n - 1) * style.gapPx,
                    2 * style.paddingPx + tileH + band, style.background);
  std::vector<TextItem> items;
  const TextMetrics m = measureText(font, "0", style.labelSizePx);
  for (int i = 0; i < n; ++i) {
    const int x = style.paddingPx + i * (tileW + style.gapPx);
    const int y = style.paddingPx;
    raster::fillRect(out, x, y, tileW, tileH, style.border);
    raster::blit(out, frames[i], x + 1, y + 1);
    if (!labels.empty()) {
      TextItem it;
      it.text = labels[i];
      it.x = x + tileW / 2.0;
      it.baselineY = std::round(y + tileH + (band + m.ascent - m.descent) / 2.0);
      it.style.sizePx = style.labelSizePx;
      it.style.color = style.text;
      it.style.align = Align::Center;
      items.push_back(it);
    }
  }
  drawText(out, font, items);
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

}  // namespace spacearm::render
