// Image sizes from PNG and WebP headers, and the figure context built from them.
#include "report/pages/FigureContext.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}
std::uint32_t le24(const unsigned char* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16);
}
std::uint32_t le16(const unsigned char* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8);
}

bool starts(const unsigned char* p, std::string_view tag) {
  return std::string_view(reinterpret_cast<const char*>(p), tag.size()) == tag;
}

}  // namespace

std::optional<PixelSize> imagePixelSize(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[30] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return std::nullopt;
  // PNG: the signature, then the IHDR chunk (length, "IHDR", width, height big-endian).
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (std::equal(png, png + 8, h) && starts(h + 12, "IHDR"))
    return PixelSize{static_cast<int>(be32(h + 16)), static_cast<int>(be32(h + 20))};
  // WebP: "RIFF" size "WEBP", then the first chunk at 12.
  if (starts(h, "RIFF") && starts(h + 8, "WEBP")) {
    const unsigned char* c = h + 12;
    if (starts(c, "VP8X"))  // canvas width - 1 and height - 1, 24 bits each, at 12 of the chunk
      return PixelSize{static_cast<int>(le24(c + 12)) + 1, static_cast<int>(le24(c + 15)) + 1};
    if (starts(c, "VP8L") && c[8] == 0x2F) {  // 14-bit width - 1 and height - 1
      const std::uint32_t b = std::uint32_t{c[9]} | (std::uint32_t{c[10]} << 8) |
                              (std::uint32_t{c[11]} << 16) | (std::uint32_t{c[12]} << 24);
      return PixelSize{static_cast<int>((b & 0x3FFF) + 1),
                       static_cast<int>(((b >> 14) & 0x3FFF) + 1)};
    }
    if (starts(c, "VP8 ") && c[11] == 0x9D && c[12] == 0x01 && c[13] == 0x2A)  // key frame
      return PixelSize{static_cast<int>(le16(c + 14) & 0x3FFF),
                       static_cast<int>(le16(c + 16) & 0x3FFF)};
  }
  return std::nullopt;
}

FigureView figureContext(const fs::path& page_dir, const std::string& src, const std::string& alt,
                         const std::string& caption, double density) {
  const fs::path file = page_dir / src;
  if (!(density > 0.0))
    throw std::invalid_argument("figureContext: " + file.string() + ": density must be positive");
  const auto size = imagePixelSize(file);
  if (!size || size->width <= 0 || size->height <= 0)
    throw std::invalid_argument("figureContext: cannot read the image size of " + file.string());
  FigureView fig{src,
                 alt,
                 caption,
                 std::lround(size->width / density),
                 std::lround(size->height / density),
                 density,
                 std::nullopt,
                 std::nullopt};
  const fs::path rel(src);
  for (const char* kind : {"svg", "pdf"}) {
    fs::path other = rel;
    other.replace_extension(std::string(".") + kind);
    if (other != rel && fs::is_regular_file(page_dir / other))
      (kind == std::string_view("svg") ? fig.svg : fig.pdf) = other.generic_string();
  }
  return fig;
}

}  // namespace spacearm::report
