// Caption band layout and the formatting of a frame's time, angles and torques.
#include "graphics/render/Caption.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "graphics/raster/Text.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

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

// The widest cell of each column at a font size.
std::vector<double> columnWidths(const std::vector<std::string>& lines, const raster::Font& font,
                                 double size) {
  std::vector<double> widths;
  for (const std::string& line : lines) {
    const std::vector<std::string> cells = splitTabs(line);
    if (widths.size() < cells.size()) widths.resize(cells.size(), 0.0);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      widths[c] = std::max(widths[c], raster::measureText(font, cells[c], size).width);
    }
  }
  return widths;
}

// The longest start of text (whole UTF-8 characters) that fits room with "…" after it; "…"
// alone, or nothing when even that does not fit.
std::string shortened(const std::string& text, double room, const raster::Font& font, double size) {
  const std::string ellipsis = "…";
  for (std::size_t end = text.size(); end > 0;) {
    --end;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    const std::string s = text.substr(0, end) + ellipsis;
    if (raster::measureText(font, s, size).width <= room) return s;
  }
  return "";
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

std::vector<std::string> statusLines(const FrameStatus& st, int jointsPerLine) {
  auto label = [&](std::size_t i) {
    return subscript(i < st.jointLabels.size() ? st.jointLabels[i] : std::to_string(i + 1));
  };
  const std::size_t joints = st.jointAngles.size();
  const std::size_t perLine = jointsPerLine > 0 ? static_cast<std::size_t>(jointsPerLine)
                                                : std::max<std::size_t>(joints, 1);
  std::vector<std::string> lines;
  for (std::size_t first = 0; first == 0 || first < joints; first += perLine) {
    const std::size_t last = std::min(joints, first + perLine);
    std::string angles = first == 0 ? "t = " + formatFixed(st.time, st.timeDecimals) + " s" : "";
    for (std::size_t i = first; i < last; ++i) {
      const bool named = i < st.jointNames.size() && !st.jointNames[i].empty();
      angles +=
          "\t" + (named ? st.jointNames[i] + ": " : std::string()) + "q" + label(i) + " = " +
          formatFixed(st.jointAngles[i] * (180.0 / 3.14159265358979323846), st.angleDecimals) + "°";
    }
    lines.push_back(angles);
    if (!st.torques.empty()) {
      std::string torques;
      for (std::size_t i = first; i < std::min(last, st.torques.size()); ++i) {
        torques += "\t" + st.torqueSymbol + label(i) + " = " +
                   formatFixed(st.torques[i], st.torqueDecimals) + " N·m";
      }
      lines.push_back(torques);
    }
  }
  return lines;
}

int statusJointsPerLine(const FrameStatus& widest, const raster::Font& font, int frameWidth,
                        const CaptionStyle& style) {
  const double room = frameWidth - 2.0 * style.paddingX;
  for (int k = static_cast<int>(widest.jointAngles.size()); k > 1; --k) {
    if (captionTextWidth(statusLines(widest, k), font, style) <= room) return k;
  }
  return 1;
}

double captionTextWidth(const std::vector<std::string>& lines, const raster::Font& font,
                        const CaptionStyle& style) {
  const std::vector<double> widths = columnWidths(lines, font, style.fontSizePx);
  double total = 0;
  for (std::size_t c = 0; c < widths.size(); ++c)
    total += widths[c] + (c > 0 ? style.columnGapPx : 0);
  return total;
}

raster::Image addCaption(const raster::Image& frame, const std::vector<std::string>& lines,
                         const raster::Font& font, const CaptionStyle& style) {
  if (frame.empty()) throw RenderError("addCaption: the frame is empty");
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines) rows.push_back(splitTabs(line));
  const double size = style.fontSizePx;
  const std::vector<double> colWidth = columnWidths(lines, font, size);
  const double gap = style.columnGapPx;
  const double right = frame.width() - static_cast<double>(style.paddingX);
  const raster::TextMetrics m = raster::measureText(font, "Hg", size);
  const double step = size * style.lineSpacing;
  const int textHeight =
      lines.empty() ? 0
                    : static_cast<int>(std::ceil(m.ascent + m.descent + step * (lines.size() - 1)));
  const int band = 1 + 2 * style.paddingY + textHeight;
  raster::Image out(frame.width(), frame.height() + band, style.background);
  raster::blit(out, frame, 0, 0);
  raster::fillRect(out, 0, frame.height(), frame.width(), 1, style.rule);

  std::vector<raster::TextItem> items;
  const double top = frame.height() + 1 + style.paddingY;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = style.paddingX;
    const double baseline = std::round(top + m.ascent + r * step);
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (!rows[r][c].empty()) {
        raster::TextItem it;
        it.text = rows[r][c];
        it.x = x;
        it.baselineY = baseline;
        it.style = {&font, size, raster::UnitRgba::of(style.text)};
        const bool fits = x + raster::measureText(font, it.text, size).width <= right;
        if (!fits) it.text = shortened(it.text, right - x, font, size);
        if (!it.text.empty()) items.push_back(it);
        if (!fits) break;  // the cells after it are left out
      }
      x += colWidth[c] + gap;
    }
  }
  raster::drawText(out, items);
  return out;
}

}  // namespace spacearm::graphics::render
