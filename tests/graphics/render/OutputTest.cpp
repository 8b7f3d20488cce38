// Frame output: PNG and WebP bytes (deterministic, decodable), captions, filmstrips, comparison.
#include <gtest/gtest.h>
#include <webp/decode.h>
#include <webp/demux.h>
#include <webp/mux.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestSupport.h"
#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Animation.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Filmstrip.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Renderer.h"

using namespace spacearm::graphics::render;
namespace graphics = spacearm::graphics;
using spacearm::graphics::render::test::writePng;

namespace {

// A small lit scene: a box and a cylinder turned by `angle`, with the grid.
Scene sample(double angle) {
  Scene s;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.addBox(T, Eigen::Vector3d(0.3, 0.3, 0.1), Color(0.45f, 0.55f, 0.70f));
  T.translation() = T.linear() * Eigen::Vector3d(0.8, 0, 0);
  T.linear() = T.linear() * Eigen::AngleAxisd(-EIGEN_PI / 2, Eigen::Vector3d::UnitZ());
  s.addCylinder(T, 0.06, 0.5, Color(0.9f, 0.6f, 0.0f));
  return s;
}

Camera sampleCamera(int w, int h) {
  Bounds b;
  b.extend(Eigen::Vector3d(-1.4, -1.4, -0.1));
  b.extend(Eigen::Vector3d(1.4, 1.4, 0.1));
  return frameBounds(b, static_cast<double>(w) / h);
}

long darkPixels(const graphics::raster::Image& im, int x0, int y0, int x1, int y1) {
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (im.at(x, y).r < 120) ++n;
    }
  }
  return n;
}

}  // namespace

TEST(Output, SameSceneGivesByteIdenticalPngAndWebp) {
  const Camera cam = sampleCamera(120, 90);
  Renderer r1(120, 90);
  const graphics::raster::Image a = r1.render(sample(0.4), cam);
  const graphics::raster::Image b = r1.render(sample(0.4), cam);
  Renderer r2(120, 90);  // a second context
  const graphics::raster::Image c = r2.render(sample(0.4), cam);
  EXPECT_EQ(graphics::raster::encodePng(a), graphics::raster::encodePng(b));
  EXPECT_EQ(graphics::raster::encodePng(a), graphics::raster::encodePng(c));
  // A different pose does give other bytes.
  EXPECT_NE(graphics::raster::encodePng(a),
            graphics::raster::encodePng(r1.render(sample(0.5), cam)));

  std::vector<graphics::raster::Image> frames;
  for (int i = 0; i < 4; ++i) frames.push_back(r1.render(sample(0.2 * i), cam));
  AnimationOptions lossy;
  lossy.lossless = false;
  lossy.quality = 80;
  EXPECT_EQ(encodeAnimatedWebp(frames), encodeAnimatedWebp(frames));
  EXPECT_EQ(encodeAnimatedWebp(frames, lossy), encodeAnimatedWebp(frames, lossy));
}

TEST(Output, AnimatedWebpHoldsTheFramesWithTheirDurations) {
  const Camera cam = sampleCamera(80, 60);
  Renderer r(80, 60);
  std::vector<graphics::raster::Image> frames;
  for (int i = 0; i < 3; ++i) frames.push_back(r.render(sample(0.5 * i), cam));
  AnimationOptions opt;
  opt.frameDurationMs = 120;
  opt.loopCount = 0;
  const auto bytes = encodeAnimatedWebp(frames, opt);
  ASSERT_GT(bytes.size(), 12u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RIFF");
  EXPECT_EQ(std::string(bytes.begin() + 8, bytes.begin() + 12), "WEBP");

  WebPData data{bytes.data(), bytes.size()};
  WebPMux* mux = WebPMuxCreate(&data, 0);
  ASSERT_NE(mux, nullptr);
  int n = 0;
  ASSERT_EQ(WebPMuxNumChunks(mux, WEBP_CHUNK_ANMF, &n), WEBP_MUX_OK);
  EXPECT_EQ(n, 3);
  int w = 0, h = 0;
  WebPMuxGetCanvasSize(mux, &w, &h);
  EXPECT_EQ(w, 80);
  EXPECT_EQ(h, 60);
  WebPMuxAnimParams params;
  ASSERT_EQ(WebPMuxGetAnimationParams(mux, &params), WEBP_MUX_OK);
  EXPECT_EQ(params.loop_count, 0);
  WebPMuxFrameInfo frame;
  ASSERT_EQ(WebPMuxGetFrame(mux, 1, &frame), WEBP_MUX_OK);
  EXPECT_EQ(frame.duration, 120);
  EXPECT_EQ(frame.x_offset, 0);
  // The first frame is a full key frame, lossless: its pixels are the input's.
  int fw = 0, fh = 0;
  uint8_t* rgba = WebPDecodeRGBA(frame.bitstream.bytes, frame.bitstream.size, &fw, &fh);
  ASSERT_NE(rgba, nullptr);
  ASSERT_EQ(fw, 80);
  ASSERT_EQ(fh, 60);
  graphics::raster::Image decoded(fw, fh);
  std::copy(rgba, rgba + fw * fh * 4, decoded.bytes().begin());
  WebPFree(rgba);
  WebPDataClear(&frame.bitstream);
  WebPMuxDelete(mux);
  EXPECT_EQ(decoded, frames[0]);
}

TEST(Output, AnimationRejectsMixedSizes) {
  EXPECT_THROW(
      encodeAnimatedWebp({graphics::raster::Image(10, 10), graphics::raster::Image(10, 11)}),
      RenderError);
  EXPECT_THROW(encodeAnimatedWebp({}), RenderError);
  AnimatedWebpEncoder enc(10, 10);
  EXPECT_THROW(enc.add(graphics::raster::Image(11, 10)), RenderError);
  EXPECT_THROW(enc.finish(), RenderError);  // no frame yet
  enc.add(graphics::raster::Image(10, 10));
  EXPECT_FALSE(enc.finish().empty());
  EXPECT_THROW(enc.add(graphics::raster::Image(10, 10)), RenderError);
}

// Frames added one at a time (what ArmFrames does) give the bytes of the whole vector at once.
TEST(Output, StreamedFramesGiveTheSameAnimation) {
  const Camera cam = sampleCamera(80, 60);
  Renderer r(80, 60);
  std::vector<graphics::raster::Image> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(r.render(sample(0.3 * i), cam));
  AnimationOptions lossy;
  lossy.lossless = false;
  lossy.quality = 85;
  AnimatedWebpEncoder enc(80, 60, lossy);
  for (const graphics::raster::Image& f : frames) enc.add(f);
  EXPECT_EQ(enc.finish(), encodeAnimatedWebp(frames, lossy));
}

namespace {

// The animation as libwebp's own player shows it: each frame's canvas (the frames are the
// rectangles that changed, laid over the canvas before) and when it starts.
struct PlayedFrame {
  graphics::raster::Image canvas;
  int timestampMs = 0;  // when the frame ends
};
std::vector<PlayedFrame> played(const std::vector<std::uint8_t>& bytes) {
  WebPData data{bytes.data(), bytes.size()};
  WebPAnimDecoderOptions o;
  WebPAnimDecoderOptionsInit(&o);
  o.color_mode = MODE_RGBA;
  WebPAnimDecoder* dec = WebPAnimDecoderNew(&data, &o);
  std::vector<PlayedFrame> out;
  if (!dec) return out;
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(dec, &info);
  const int w = static_cast<int>(info.canvas_width), h = static_cast<int>(info.canvas_height);
  while (WebPAnimDecoderHasMoreFrames(dec)) {
    std::uint8_t* rgba = nullptr;
    PlayedFrame f;
    if (!WebPAnimDecoderGetNext(dec, &rgba, &f.timestampMs)) break;
    f.canvas = graphics::raster::Image(w, h);
    std::copy(rgba, rgba + w * h * 4, f.canvas.bytes().begin());
    out.push_back(std::move(f));
  }
  WebPAnimDecoderDelete(dec);
  return out;
}

double meanAbsDifference(const graphics::raster::Image& a, const graphics::raster::Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.bytes().size(); ++i)
    sum += std::abs(int{a.bytes()[i]} - int{b.bytes()[i]});
  return sum / static_cast<double>(a.bytes().size());
}

// The canvas a player shows at t (ms).
const graphics::raster::Image& shownAt(const std::vector<PlayedFrame>& frames, int t) {
  for (const PlayedFrame& f : frames)
    if (t < f.timestampMs) return f.canvas;
  return frames.back().canvas;
}

}  // namespace

// Frames where only part of the picture moves, one of them twice: played back by libwebp's own
// decoder, every frame shows for its time, lossless frames with the input's pixels exactly,
// lossy ones near them.
TEST(Output, AnimationPlaysBackItsFrames) {
  const Camera cam = sampleCamera(96, 64);
  Renderer r(96, 64);
  std::vector<graphics::raster::Image> frames;
  for (double angle : {0.0, 0.1, 0.1, 0.25, 0.7}) frames.push_back(r.render(sample(angle), cam));
  // A mark in the last frame's corner, at odd coordinates up to the last row and column.
  graphics::raster::fillRect(frames.back(), 93, 61, 3, 3, graphics::raster::Rgba8{200, 0, 0, 255});
  for (int keyframeEvery : {0, 1, 2})
    for (bool lossless : {true, false}) {
      AnimationOptions o;
      o.frameDurationMs = 100;
      o.lossless = lossless;
      o.quality = 85;
      o.keyframeEvery = keyframeEvery;
      const std::vector<PlayedFrame> p = played(encodeAnimatedWebp(frames, o));
      ASSERT_FALSE(p.empty());
      EXPECT_EQ(p.back().timestampMs, 500);
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const graphics::raster::Image& shown = shownAt(p, 100 * static_cast<int>(k) + 50);
        if (lossless)
          EXPECT_EQ(shown, frames[k]) << "frame " << k << ", key frames " << keyframeEvery;
        else
          EXPECT_LT(meanAbsDifference(shown, frames[k]), 2.0)
              << "frame " << k << ", key frames " << keyframeEvery;
      }
    }
}

TEST(Output, StatusLinesFormatTimeAnglesAndTorques) {
  FrameStatus st;
  st.time = 1.25;
  st.jointLabels = {"2", "3"};
  st.jointAngles = {EIGEN_PI / 2, -EIGEN_PI / 4};
  st.torques = {1.5, -0.001};
  const auto lines = statusLines(st);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "t = 1.25 s\tq₂ = 90.0°\tq₃ = −45.0°");
  EXPECT_EQ(lines[1], "\tτ₂ = 1.50 N·m\tτ₃ = 0.00 N·m");
  EXPECT_EQ(formatFixed(-0.004, 2), "0.00");
  EXPECT_EQ(formatFixed(-0.006, 2), "−0.01");
}

TEST(Output, CaptionBandHoldsTheTextUnderTheUnchangedFrame) {
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  Renderer r(320, 200);
  const graphics::raster::Image frame = r.render(sample(0.3), sampleCamera(320, 200));
  FrameStatus st;
  st.time = 2.5;
  st.jointAngles = {0.1, 0.2};
  st.torques = {0.3, 0.4};
  const graphics::raster::Image out = addCaption(frame, statusLines(st), font);
  EXPECT_EQ(out.width(), frame.width());
  EXPECT_GT(out.height(), frame.height() + 2 * 15);
  EXPECT_EQ(graphics::raster::crop(out, 0, 0, frame.width(), frame.height()), frame);
  // Text on the left of both lines of the band; none at the far right.
  const int top = frame.height() + 1;
  const int mid = (top + out.height()) / 2;
  EXPECT_GT(darkPixels(out, 0, top, 100, mid), 20);            // "t = 2.50 s"
  EXPECT_GT(darkPixels(out, 60, mid, 200, out.height()), 20);  // the torques
  // The columns would overflow 320 px at 15 px: the line is cut so that the text ends inside
  // the right padding, at the size asked for.
  EXPECT_EQ(darkPixels(out, 320 - CaptionStyle().paddingX + 2, top, 320, out.height()), 0);
  EXPECT_GT(darkPixels(out, 200, top, 320 - CaptionStyle().paddingX, out.height()), 20);
  writePng(test::outputDir() + "/caption.png", out);
}

TEST(Output, CaptionBandHeightDependsOnlyOnTheLineCount) {
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  const graphics::raster::Image frame(320, 60, graphics::raster::Rgba8{250, 250, 250, 255});
  const graphics::raster::Image brief = addCaption(frame, {"t = 0 s", "t"}, font);
  std::string wide = "t = 1234.56 s";
  for (int k = 0; k < 12; ++k) wide += "\tq₁₂ = −123.4°";
  const graphics::raster::Image full = addCaption(frame, {wide, wide}, font);
  EXPECT_EQ(brief.width(), full.width());
  EXPECT_EQ(brief.height(), full.height());
  // The band of n lines at 15 px with the default style: 1 + 2 * 9 + ceil(ascent + descent +
  // (n - 1) * 22.5) rows.
  const graphics::raster::TextMetrics m = graphics::raster::measureText(font, "Hg", 15);
  EXPECT_EQ(full.height(), 60 + 1 + 18 + static_cast<int>(std::ceil(m.ascent + m.descent + 22.5)));
  EXPECT_EQ(addCaption(frame, {wide, wide, wide}, font).height(),
            60 + 1 + 18 + static_cast<int>(std::ceil(m.ascent + m.descent + 45.0)));
  // The long lines are cut at the right padding, their text as high as the short one's (the
  // same size): the rows the ink spans are the same.
  const int pad = CaptionStyle().paddingX;
  EXPECT_EQ(darkPixels(full, 320 - pad + 2, 61, 320, full.height()), 0);
  EXPECT_GT(darkPixels(full, 320 - 3 * pad, 61, 320 - pad, full.height()), 5);
  auto inkRows = [](const graphics::raster::Image& im, int x0, int x1) {
    int top = im.height(), bottom = -1;
    for (int y = 61; y < im.height(); ++y)
      for (int x = x0; x < x1; ++x)
        if (im.at(x, y).r < 128) {
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    return std::pair<int, int>(top, bottom);
  };
  // "t" on both lines of both: the same glyphs at the same places.
  EXPECT_EQ(inkRows(brief, 14, 20), inkRows(full, 14, 20));
}

TEST(Output, StatusLinesWrapJointsInLinePairs) {
  FrameStatus st;
  st.time = 0.5;
  st.jointLabels = {"2", "3", "4"};
  st.jointAngles = {EIGEN_PI, -EIGEN_PI / 2, 0};
  st.torques = {1, -2, 3};
  const std::vector<std::string> expected{"t = 0.50 s\tq₂ = 180.0°\tq₃ = −90.0°",
                                          "\tτ₂ = 1.00 N·m\tτ₃ = −2.00 N·m", "\tq₄ = 0.0°",
                                          "\tτ₄ = 3.00 N·m"};
  EXPECT_EQ(statusLines(st, 2), expected);
  EXPECT_EQ(statusLines(st, 3), statusLines(st));
  EXPECT_EQ(statusLines(st, 1).size(), 6u);
  st.torques.clear();
  EXPECT_EQ(statusLines(st, 2),
            (std::vector<std::string>{"t = 0.50 s\tq₂ = 180.0°\tq₃ = −90.0°", "\tq₄ = 0.0°"}));
}

TEST(Output, StatusJointsPerLineIsTheMostThatFit) {
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  FrameStatus widest;
  widest.time = 40;
  widest.jointAngles.assign(6, -3.0);  // "−171.9°"
  widest.torques.assign(6, -123.456);  // "−123.46 N·m"
  const CaptionStyle cs;
  // Each column holds the wider of its q and tau cells; the time column heads the lines.
  const double timeW = graphics::raster::measureText(font, "t = 40.00 s", 15).width;
  const double cellW = std::max(graphics::raster::measureText(font, "q₂ = −171.9°", 15).width,
                                graphics::raster::measureText(font, "τ₂ = −123.46 N·m", 15).width);
  for (int width : {300, 480, 640, 1288, 2000}) {
    const double room = width - 2.0 * cs.paddingX;
    const int k = statusJointsPerLine(widest, font, width);
    const int byHand =
        std::clamp(static_cast<int>(std::floor((room - timeW) / (cellW + cs.columnGapPx))), 1, 6);
    EXPECT_EQ(k, byHand) << width << " px";
  }
}

// A label of two lines ("t = 20.84 s" over "peak error") takes a second line under its tile
// instead of running into the next tile's label.
TEST(Output, FilmstripLabelsOfTwoLinesStayUnderTheirTiles) {
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  // The report's tiles: 139 px wide (six in a 920 px slot).
  std::vector<graphics::raster::Image> tiles(
      4, graphics::raster::Image(139, 80, graphics::raster::Rgba8{250, 250, 250, 255}));
  const std::vector<std::string> labels(4, "t = 20.84 s\ndisturbance on");
  FilmstripStyle style;
  const graphics::raster::Image strip = makeFilmstrip(tiles, labels, font, style);
  const int tileW = 141, lineStep = 18;  // 14 px type, lines 1.3 apart
  EXPECT_EQ(strip.height(), 2 * style.paddingPx + 82 + style.labelBandPx + lineStep);
  const int bandTop = style.paddingPx + 82, mid = bandTop + (strip.height() - bandTop) / 2;
  for (int i = 0; i < 4; ++i) {
    const int x = style.paddingPx + i * (tileW + style.gapPx);
    EXPECT_GT(darkPixels(strip, x, bandTop, x + tileW, mid), 15) << i;         // the time
    EXPECT_GT(darkPixels(strip, x, mid, x + tileW, strip.height()), 15) << i;  // what happens
    // Nothing in the gap to the next tile.
    if (i < 3) {
      EXPECT_EQ(darkPixels(strip, x + tileW, bandTop, x + tileW + style.gapPx, strip.height()), 0)
          << i;
    }
  }
}

TEST(Output, FilmstripLaysOutTilesWithTimeStamps) {
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  Renderer r(100, 80);
  const Camera cam = sampleCamera(100, 80);
  std::vector<graphics::raster::Image> tiles;
  std::vector<std::string> labels;
  for (double t : filmstripTimes(0, 5, 6)) {
    tiles.push_back(r.render(sample(t * 0.3), cam));
    labels.push_back(timeLabel(t));
  }
  EXPECT_EQ(labels.front(), "t = 0.00 s");
  EXPECT_EQ(labels.back(), "t = 5.00 s");
  FilmstripStyle style;
  const graphics::raster::Image strip = makeFilmstrip(tiles, labels, font, style);
  const int tileW = 102;
  EXPECT_EQ(strip.width(), 2 * style.paddingPx + 6 * tileW + 5 * style.gapPx);
  EXPECT_EQ(strip.height(), 2 * style.paddingPx + 82 + style.labelBandPx);
  for (int i = 0; i < 6; ++i) {
    const int x = style.paddingPx + i * (tileW + style.gapPx);
    // The tile itself, inside its border.
    EXPECT_EQ(graphics::raster::crop(strip, x + 1, style.paddingPx + 1, 100, 80), tiles[i]);
    // Its label below it.
    EXPECT_GT(darkPixels(strip, x, style.paddingPx + 82, x + tileW, strip.height()), 15) << i;
  }
  EXPECT_THROW(
      makeFilmstrip({graphics::raster::Image(10, 10), graphics::raster::Image(11, 10)}, {}, font),
      RenderError);
  writePng(test::outputDir() + "/filmstrip.png", strip);
}

TEST(Output, FilmstripSampleTimes) {
  const auto t = filmstripTimes(0, 10, 6);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 2.0);
  EXPECT_DOUBLE_EQ(t[5], 10.0);
  const std::vector<double> samples{0, 0.5, 1.0, 1.5, 2.0};
  const auto idx = nearestSamples(samples, {0.0, 0.74, 0.76, 9.0, -1.0});
  EXPECT_EQ(idx, (std::vector<std::size_t>{0, 1, 2, 4, 0}));
}

TEST(Output, ComparisonToleratesSmallDifferencesAndFlagsRealOnes) {
  Renderer r(120, 90);
  const Camera cam = sampleCamera(120, 90);
  const graphics::raster::Image a = r.render(sample(0.3), cam);
  // A few levels everywhere: passes.
  graphics::raster::Image b = a;
  for (auto& v : b.bytes()) v = static_cast<std::uint8_t>(std::max(0, v - 3));
  for (std::size_t i = 3; i < b.bytes().size(); i += 4) b.bytes()[i] = 255;
  const test::CompareResult small = test::compareImages(a, b);
  EXPECT_TRUE(small.passed) << small.summary();
  EXPECT_EQ(small.maxDelta, 3);
  // Another pose: fails, and the diff marks the changed pixels in red.
  const graphics::raster::Image c = r.render(sample(0.5), cam);
  const test::CompareResult big = test::compareImages(a, c);
  EXPECT_FALSE(big.passed) << big.summary();
  EXPECT_GT(big.badPixels, 50);
  long red = 0;
  for (int y = 0; y < 90; ++y) {
    for (int x = 0; x < 120; ++x) {
      if (big.diff.at(x, y) == (graphics::raster::Rgba8{230, 0, 0, 255})) ++red;
    }
  }
  EXPECT_EQ(red, big.badPixels);
  EXPECT_FALSE(test::compareImages(a, graphics::raster::Image(10, 10)).passed);
}
