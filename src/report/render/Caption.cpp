// Caption band layout and the formatting of a frame's time, angles and torques.
#include "report/render/Caption.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/render/RenderError.h"
#include "report/render/Text.h"

namespace spacearm::render {

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (char c : line) {
    if (c == '\t') {
      cells.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  cells.push_back(cur);
  return cells;
}

std::string subscript(const std::string& label) {
  static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (char c : label) {
    if (c < '0' || c > '9') return "_" + label;
    out += digits[c - '0'];
  }
  return out;
}

}  // namespace

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "∞" : "−∞");
  decimals = std::clamp(decimals, 0, 9);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(value));
  std::string s = buf;
  const bool zero = s.find_first_not_of("0.") == std::string::npos;
  return (value < 0 && !zero ? "−" : "") + s;
}

std::vector<std::string> statusLines(const FrameStatus& st) {
  auto label = [&](std::size_t i) {
    return subscript(i < st.jointLabels.size() ? st.jointLabels[i] : std::to_string(i + 1));
  };
  std::string angles = "t = " + formatFixed(st.time, st.timeDecimals) + " s";
  for (std::size_t i = 0; i < st.jointAngles.size(); ++i) {
    angles += "\tq" + label(i) + " = " +
              formatFixed(st.jointAngles[i] * (180.0 / 3.14159265358979323846), st.angleDecimals) +
              "°";
  }
  std::vector<std::string> lines{angles};
  if (!st.torques.empty()) {
    std::string torques;
    for (std::size_t i = 0; i < st.torques.size(); ++i) {
      torques += "\tτ" + label(i) + " = " + formatFixed(st.torques[i], st.torqueDecimals) + " N·m";
    }
    lines.push_back(torques);
  }
  return lines;
}

raster::Image addCaption(const raster::Image& frame, const std::vector<std::string>& lines,
                         const Font& font, const CaptionStyle& style) {
  if (frame.empty()) throw RenderError("addCaption: the frame is empty");
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines) rows.push_back(splitTabs(line));
  // Column widths at a font size; the size shrinks (down to 8 px) until the columns fit.
  double size = style.fontSizePx;
  std::vector<double> colWidth;
  for (;;) {
    colWidth.clear();
    for (const auto& cells : rows) {
      if (colWidth.size() < cells.size()) colWidth.resize(cells.size(), 0.0);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        colWidth[c] = std::max(colWidth[c], measureText(font, cells[c], size).width);
      }
    }
    double total = 0;
    for (std::size_t c = 0; c < colWidth.size(); ++c) {
      total += colWidth[c] + (c > 0 ? style.columnGapPx * size / style.fontSizePx : 0.0);
    }
    const double room = frame.width() - 2.0 * style.paddingX;
    if (total <= room || size <= 8) break;
    size = std::max(8.0, std::floor(size * room / total * 2) / 2);
  }
  const double gap = style.columnGapPx * size / style.fontSizePx;
  const TextMetrics m = measureText(font, "Hg", size);
  const double step = size * style.lineSpacing;
  const int textHeight =
      lines.empty() ? 0
                    : static_cast<int>(std::ceil(m.ascent + m.descent + step * (lines.size() - 1)));
  const int band = 1 + 2 * style.paddingY + textHeight;
  raster::Image out(frame.width(), frame.height() + band, style.background);
  raster::blit(out, frame, 0, 0);
  raster::fillRect(out, 0, frame.height(), frame.width(), 1, style.rule);

  std::vector<TextItem> items;
  const double top = frame.height() + 1 + style.paddingY;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = style.paddingX;
    const double baseline = std::round(top + m.ascent + r * step);
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (!rows[r][c].empty()) {
        TextItem it;
        it.text = rows[r][c];
        it.x = x;
        it.baselineY = baseline;
        it.style.sizePx = size;
        it.style.color = style.text;
        items.push_back(it);
      }
      x += colWidth[c] + gap;
    }
  }
  drawText(out, font, items);
  return out;
}

}  // namespace spacearm::render
