// Image sizes read from hand-made PNG and WebP headers and from a rendered figure, and the
// figure context built from them (CSS size, density, SVG and PDF beside the image).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "TempDir.h"
#include "graphics/plot/Output.h"
#include "graphics/raster/Png.h"
#include "report/pages/FigureContext.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int c : b) s.push_back(static_cast<char>(c));
  return s;
}

// The PNG signature and an IHDR of 880 x 897 (0x370, 0x381), 8-bit RGB.
std::string pngHeader() {
  return bytes({0x89, 'P',  'N',  'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0,
                0,    0x03, 0x70, 0,   0,    0x03, 0x81, 8,    2, 0, 0, 0,  0,   0,   0,   0});
}

std::string riff(const std::string& chunk) {
  return "RIFF" + bytes({0x40, 0, 0, 0}) + "WEBP" + chunk + std::string(16, '\0');
}

TEST(ImagePixelSize, PngAndTheThreeWebpHeaders) {
  TempDir dir("spacearm-image-size");
  write(dir.path() / "a.png", pngHeader());
  // VP8X: flags, 3 reserved, canvas width - 1 = 439 (0x1B7), height - 1 = 334 (0x14E), 24-bit LE.
  write(dir.path() / "x.webp",
        riff("VP8X" + bytes({10, 0, 0, 0, 0x12, 0, 0, 0, 0xB7, 0x01, 0, 0x4E, 0x01, 0})));
  // VP8L: signature 0x2F, then width - 1 = 99 and height - 1 = 49 in 14 bits each:
  // 99 | 49 << 14 = 0x000C4063.
  write(dir.path() / "l.webp", riff("VP8L" + bytes({20, 0, 0, 0, 0x2F, 0x63, 0x40, 0x0C, 0x00})));
  // VP8 key frame: 3-byte frame tag, start code 9D 01 2A, width 640, height 400 (16-bit LE).
  write(dir.path() / "k.webp", riff("VP8 " + bytes({20, 0, 0, 0, 0x10, 0x02, 0x00, 0x9D, 0x01, 0x2A,
                                                    0x80, 0x02, 0x90, 0x01})));
  write(dir.path() / "short.png", pngHeader().substr(0, 20));
  write(dir.path() / "text.png", std::string(64, 'x'));

  const auto a = imagePixelSize(dir.path() / "a.png");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->width, 880);
  EXPECT_EQ(a->height, 897);
  const auto x = imagePixelSize(dir.path() / "x.webp");
  ASSERT_TRUE(x);
  EXPECT_EQ(x->width, 440);
  EXPECT_EQ(x->height, 335);
  const auto l = imagePixelSize(dir.path() / "l.webp");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->width, 100);
  EXPECT_EQ(l->height, 50);
  const auto k = imagePixelSize(dir.path() / "k.webp");
  ASSERT_TRUE(k);
  EXPECT_EQ(k->width, 640);
  EXPECT_EQ(k->height, 400);
  EXPECT_FALSE(imagePixelSize(dir.path() / "short.png"));
  EXPECT_FALSE(imagePixelSize(dir.path() / "text.png"));
  EXPECT_FALSE(imagePixelSize(dir.path() / "missing.png"));
}

// A rendered figure: the header's size is the decoded image's.
TEST(ImagePixelSize, AgreesWithTheDecodedPng) {
  TempDir dir("spacearm-image-size");
  graphics::plot::Figure f;
  f.width = 440;
  graphics::plot::Panel p;
  p.lines.push_back({"", {0, 1}, {0, 1}});
  f.panels.push_back(p);
  const graphics::plot::Fonts fonts;
  const std::string png = graphics::plot::renderPng(f, fonts, 2.0);
  write(dir.path() / "f.png", png);
  const graphics::raster::Image img = graphics::raster::decodePng(png);
  const auto size = imagePixelSize(dir.path() / "f.png");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, img.width());
  EXPECT_EQ(size->height, img.height());
  EXPECT_EQ(size->width, 880);
}

TEST(FigureContext, CssSizeDensityAndTheFilesBeside) {
  TempDir dir("spacearm-figure-context");
  fs::create_directories(dir.path() / "run");
  write(dir.path() / "run/fig.png", pngHeader());
  write(dir.path() / "run/fig.svg", "<svg/>");
  auto c = figureContext(dir.path(), "run/fig.png", "alt", "caption", 2.0);
  EXPECT_EQ(c.src, "run/fig.png");
  EXPECT_EQ(c.width, 440);
  EXPECT_EQ(c.height, 449);  // 897 / 2 = 448.5, rounded away from zero
  EXPECT_EQ(c.density, 2.0);
  EXPECT_EQ(c.svg, "run/fig.svg");
  EXPECT_FALSE(c.pdf);  // not written: not linked
  write(dir.path() / "run/fig.pdf", "%PDF");
  c = figureContext(dir.path(), "run/fig.png", "alt", "caption", 1.0);
  EXPECT_EQ(c.width, 880);
  EXPECT_EQ(c.pdf, "run/fig.pdf");
  EXPECT_THROW(figureContext(dir.path(), "run/none.png", "a", "c", 2.0), std::invalid_argument);
  EXPECT_THROW(figureContext(dir.path(), "run/fig.png", "a", "c", 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::report
