// The shared text code: metrics against the font file's own tables, the hinting as a parameter,
// and the anchors and rotation of drawn text by where its ink lands.
#include "graphics/raster/Text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "graphics/raster/CairoImage.h"
#include "graphics/raster/Font.h"
#include "graphics/raster/Image.h"

namespace spacearm::graphics::raster {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A big-endian field of a TrueType table, found through the font's table directory.
int fontField(std::string_view ttf, const char* tag, std::size_t offset, bool is_signed) {
  auto u16 = [&](std::size_t at) {
    return static_cast<unsigned>(static_cast<unsigned char>(ttf[at])) << 8 |
           static_cast<unsigned char>(ttf[at + 1]);
  };
  auto u32 = [&](std::size_t at) { return u16(at) << 16 | u16(at + 2); };
  const unsigned tables = u16(4);
  for (unsigned i = 0; i < tables; ++i) {
    const std::size_t record = 12 + 16 * i;
    if (std::memcmp(ttf.data() + record, tag, 4) != 0) continue;
    const unsigned v = u16(u32(record + 8) + offset);
    return is_signed ? static_cast<std::int16_t>(v) : static_cast<int>(v);
  }
  ADD_FAILURE() << "no table " << tag;
  return 0;
}

class TextTest : public ::testing::Test {
 protected:
  TextStyle plain(double size) const { return {&unhinted_, size, {0, 0, 0, 1}}; }
  TextStyle crisp(double size) const { return {&hinted_, size, {0, 0, 0, 1}}; }
  double advance(const TextStyle& style, const char* s) const { return m_.text().width(s, style); }

  const Font unhinted_{Hinting::None};
  const Font hinted_{Hinting::Slight};
  const Measurer m_;
};

TEST_F(TextTest, UnhintedExtentsAreTheFontTablesScaledToTheSize) {
  const std::string_view ttf = bundledFont(false);
  const double em = fontField(ttf, "head", 18, false);  // unitsPerEm
  const double ascender = fontField(ttf, "hhea", 4, true);
  const double descender = fontField(ttf, "hhea", 6, true);
  ASSERT_GT(em, 0);
  for (double size : {8.0, 10.0, 23.5}) {
    EXPECT_NEAR(m_.text().ascent(plain(size)), size * ascender / em, 1e-9) << size;
    EXPECT_NEAR(m_.text().descent(plain(size)), -size * descender / em, 1e-9) << size;
  }
}

TEST_F(TextTest, UnhintedAdvancesAreLinearHintedOnesWholePixels) {
  const double h10 = advance(plain(10), "H");
  EXPECT_GT(h10, 5.0);
  EXPECT_NEAR(advance(plain(30), "H"), 3 * h10, 1e-4);  // 16.16 advances
  EXPECT_NEAR(advance(plain(10), "HHHH"), 4 * h10, 1e-9);
  EXPECT_EQ(advance(plain(10), ""), 0.0);
  // Slight hinting with hinted metrics rounds each advance to the pixel grid.
  for (double size : {9.0, 13.0, 15.0}) {
    const double a = advance(crisp(size), "t = 1.25 s");
    EXPECT_EQ(a, std::round(a)) << size;
  }
}

// Text drawn black on a white image surface, and the image read back.
class Canvas {
 public:
  Canvas() : surface_(toCairoSurface(Image(120, 100, Rgba8{255, 255, 255, 255}))) {
    cr_ = cairo_create(surface_);
  }
  ~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  cairo_t* cr() const { return cr_; }
  Image image() const { return fromCairoSurface(surface_); }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_ = nullptr;
};

struct Ink {
  int left = 1 << 20, right = -1, top = 1 << 20, bottom = -1;  // inclusive, dark pixels
};
Ink inkOf(const Image& im) {
  Ink k;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x)
      if (im.at(x, y).r < 128) {
        k.left = std::min(k.left, x);
        k.right = std::max(k.right, x);
        k.top = std::min(k.top, y);
        k.bottom = std::max(k.bottom, y);
      }
  return k;
}

TEST_F(TextTest, AnchorsShiftByTheAdvanceAndTheFontExtents) {
  const TextStyle f = plain(20);
  const double adv = advance(f, "Hg");
  const TextMetrics e = measureText(unhinted_, "Hg", 20);
  EXPECT_EQ(e.width, adv);
  Canvas left, right, top;
  Text(left.cr()).draw("Hg", 30.0, 50.0, f, HAlign::Left, VAlign::Baseline);
  Text(right.cr()).draw("Hg", 30.0 + adv, 50.0, f, HAlign::Right, VAlign::Baseline);
  Text(top.cr()).draw("Hg", 30.0, 50.0 - e.ascent, f, HAlign::Left, VAlign::Top);
  const Image im = left.image();
  EXPECT_EQ(right.image(), im);
  EXPECT_EQ(top.image(), im);
  // H stands on the baseline (y = 50) from just right of x = 30; g's tail goes below it.
  const Ink k = inkOf(im);
  EXPECT_GE(k.left, 30);
  EXPECT_LE(k.left, 33);
  EXPECT_LE(k.right, static_cast<int>(30 + adv));
  EXPECT_GT(k.bottom, 50);
  EXPECT_LE(k.bottom, static_cast<int>(50 + e.descent) + 1);
  EXPECT_GE(k.top, static_cast<int>(50 - e.ascent));
}

TEST_F(TextTest, AQuarterTurnReadsBottomToTop) {
  const TextStyle f = plain(16);
  const double adv = advance(f, "HHHH");
  Canvas c;
  Text(c.cr()).draw("HHHH", 60.0, 90.0, f, HAlign::Left, VAlign::Baseline, kPi / 2);
  // The baseline runs up from (60, 90): the letters stand to its left.
  const Ink k = inkOf(c.image());
  EXPECT_LE(k.right, 60);
  EXPECT_GE(k.left, static_cast<int>(60 - m_.text().ascent(f)) - 1);
  EXPECT_LE(k.bottom, 90);
  EXPECT_GE(k.top, static_cast<int>(90 - adv) - 1);
  EXPECT_LT(k.top, static_cast<int>(90 - adv) + 4);
}

TEST(Font, AMissingFileIsAClearError) {
  try {
    const Font f("/nonexistent/NoSuchFont.ttf", Hinting::Slight);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("FreeType"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/nonexistent/NoSuchFont.ttf"), std::string::npos) << msg;
  }
}

TEST(Font, InvalidUtf8IsDrawnAsReplacementCharacters) {
  const Font font(Hinting::None);
  const Measurer m;
  const TextStyle style{&font, 12, {0, 0, 0, 1}};
  EXPECT_EQ(m.text().width("a\xFFz", style), m.text().width("a\uFFFDz", style));
}

}  // namespace
}  // namespace spacearm::graphics::raster
