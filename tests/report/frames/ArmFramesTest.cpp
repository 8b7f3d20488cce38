// Arm frames from hand-made traces of the Table 4 system: pixels where the poses put them (both
// systems, side by side and overlaid), the desired ghost, determinism, filmstrip and animation
// layout, and the errors for unusable traces.
#include <gtest/gtest.h>
#include <webp/decode.h>
#include <webp/mux.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "graphics/raster/Font.h"
#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Caption.h"
#include "graphics/render/RendererCache.h"
#include "model/ManipulatorParameters.h"
#include "report/frames/ArmFrames.h"

using namespace spacearm;
using graphics::raster::Image;
using graphics::raster::Rgba8;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

constexpr double kPi = 3.14159265358979323846;
const double kDeg90 = kPi / 2;

struct Row {
  double t, q2, q3, yaw;
  double qd2 = 0, qd3 = 0;
  double tau2 = 0, tau3 = 0;
};

// A trace with the columns ArmFrames reads (and the desired ones unless asked not to), minus
// `drop`, plus `extra` columns filled with zeros.
sim::Trace makeTrace(const std::vector<Row>& rows, bool desired = true,
                     const std::vector<std::string>& drop = {},
                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> all{"t",       "q2",      "q3",      "tau2",   "tau3",
                               "base_qw", "base_qx", "base_qy", "base_qz"};
  if (desired) {
    all.push_back("qd2");
    all.push_back("qd3");
  }
  for (const auto& e : extra) all.push_back(e);
  std::vector<std::string> cols;
  for (const auto& c : all) {
    if (std::find(drop.begin(), drop.end(), c) == drop.end()) cols.push_back(c);
  }
  sim::Trace tr(cols);
  for (const Row& r : rows) {
    std::map<std::string, double> v{
        {"t", r.t},       {"q2", r.q2},     {"q3", r.q3},
        {"tau2", r.tau2}, {"tau3", r.tau3}, {"base_qw", std::cos(r.yaw / 2)},
        {"base_qx", 0},   {"base_qy", 0},   {"base_qz", std::sin(r.yaw / 2)},
        {"qd2", r.qd2},   {"qd3", r.qd3}};
    std::vector<double> row;
    for (const auto& c : cols) row.push_back(v.count(c) ? v[c] : 0.0);
    tr.appendRow(row);
  }
  return tr;
}

// The three poses most tests use: stretched along +x; joint 2 at 90 deg; the base turned 90 deg.
std::vector<Row> threePoses() {
  return {Row{0.0, 0, 0, 0, 0, 0, 1.5, -0.25}, Row{1.0, kDeg90, 0, 0, kDeg90, 0, -2.0, 0.5},
          Row{2.0, 0, 0, kDeg90, 0, 0, 0, 0}};
}

// Planar forward kinematics of Table 4 by hand, with C0 moved to the origin: the end effector,
// and the base's centre C1. Table 4: base 4 kg, R1 = 0.5; links 1 kg, L = R = 0.5.
struct Planar {
  Eigen::Vector3d E, C1;
};
Planar table4Pose(double q2, double q3, double yaw) {
  auto e = [](double a) { return Eigen::Vector3d(std::cos(a), std::sin(a), 0); };
  const Eigen::Vector3d C1 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d J2 = C1 + 0.5 * e(yaw);
  const Eigen::Vector3d C2 = J2 + 0.5 * e(yaw + q2);
  const Eigen::Vector3d J3 = C2 + 0.5 * e(yaw + q2);
  const Eigen::Vector3d C3 = J3 + 0.5 * e(yaw + q2 + q3);
  const Eigen::Vector3d E = C3 + 0.5 * e(yaw + q2 + q3);
  const Eigen::Vector3d C0 = (4.0 * C1 + C2 + C3) / 6.0;
  return Planar{E - C0, C1 - C0};
}

Rgba8 pixel(const Image& im, const Eigen::Vector2d& p) {
  return im.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

std::string str(Rgba8 c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// The free-floating links and end effector are orange (0.90, 0.60, 0.00), the DEM's bluish
// green (0.00, 0.62, 0.45), the base blue-grey (0.45, 0.55, 0.70), all lit; the background and
// floor grid (its axes (153, 158, 168)) are light greys.
bool orange(Rgba8 c) {
  return c.r > 170 && c.g > 100 && c.g < 185 && c.b < 70;
}
bool green(Rgba8 c) {
  return c.r < 60 && c.g > 120 && c.b > 80 && c.g > c.b;
}
bool baseBlue(Rgba8 c) {
  return c.b > c.r + 30 && c.b > 120 && c.r > 60;
}
bool background(Rgba8 c) {
  const int lo = std::min({c.r, c.g, c.b}), hi = std::max({c.r, c.g, c.b});
  return hi - lo <= 15 && lo >= 140;
}

report::ArmFrameOptions plainOptions() {
  report::ArmFrameOptions o;
  o.show_desired = false;
  return o;
}

}  // namespace

TEST(ArmFrames, FreeFloatingEndEffectorIsWhereThePosePutsIt) {
  const auto rows = threePoses();
  const report::ArmFrames f(model::table4(), makeTrace(rows), plainOptions());
  ASSERT_EQ(f.rowCount(), 3u);
  const report::ArmFrameOptions& o = f.options();

  // q = 0, base at identity: the end effector 2.0 m along +x (docs/model.md).
  const Eigen::Vector3d E0(2.0, 0, 0);
  EXPECT_NEAR((table4Pose(0, 0, 0).E - E0).norm(), 0, 1e-12);
  const Image f0 = f.frame(0);
  EXPECT_EQ(f0.width(), 2 * o.width + o.gap_px);
  EXPECT_GT(f0.height(), o.height);  // the caption band
  const Rgba8 atE0 = pixel(f0, f.toFramePixel(E0, 0));
  EXPECT_TRUE(orange(atE0)) << str(atE0);
  // Far from every part of the arm: background (or floor grid).
  const Rgba8 far = pixel(f0, f.toFramePixel(Eigen::Vector3d(1.6, 1.0, 0), 0));
  EXPECT_TRUE(background(far)) << str(far);

  // q2 = 90 deg: the end effector has gone up (C0 stays put, the base shifts).
  const Eigen::Vector3d E1 = table4Pose(kDeg90, 0, 0).E;
  EXPECT_NEAR(E1.x(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(E1.y(), 5.0 / 3, 1e-12);
  const Image f1 = f.frame(1);
  const Rgba8 atE1 = pixel(f1, f.toFramePixel(E1, 0));
  EXPECT_TRUE(orange(atE1)) << str(atE1);
  const Rgba8 oldE = pixel(f1, f.toFramePixel(E0, 0));
  EXPECT_TRUE(background(oldE)) << str(oldE);

  // One camera for the whole run: every end effector is inside the view, clear of its edges.
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector2d p = f.toFramePixel(table4Pose(rows[r].q2, rows[r].q3, rows[r].yaw).E, 0);
    EXPECT_GT(p.x(), 10);
    EXPECT_LT(p.x(), o.width - 10);
    EXPECT_GT(p.y(), 10);
    EXPECT_LT(p.y(), o.height - 10);
  }
}

TEST(ArmFrames, BaseAttitudeTurnsTheWholeSystemAboutC0) {
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()), plainOptions());
  const Planar p = table4Pose(0, 0, kDeg90);
  EXPECT_NEAR((p.E - Eigen::Vector3d(0, 2, 0)).norm(), 0, 1e-12);
  const Image im = f.frame(2);
  const Rgba8 e = pixel(im, f.toFramePixel(p.E, 0));
  EXPECT_TRUE(orange(e)) << str(e);
  const Rgba8 base = pixel(im, f.toFramePixel(p.C1, 0));  // (0, -0.5): the base box
  EXPECT_TRUE(baseBlue(base)) << str(base);
  const Rgba8 unturned = pixel(im, f.toFramePixel(Eigen::Vector3d(2, 0, 0), 0));
  EXPECT_TRUE(background(unturned)) << str(unturned);
  // The DEM takes the same attitude: its end effector is at the same place in its view.
  const Rgba8 d = pixel(im, f.toFramePixel(p.E, 1));
  EXPECT_TRUE(green(d)) << str(d);
}

TEST(ArmFrames, DemViewShowsItsEndEffectorAtTheSamePlace) {
  const auto rows = threePoses();
  const report::ArmFrames f(model::table4(), makeTrace(rows), plainOptions());
  const report::ArmFrameOptions& o = f.options();
  for (int r = 0; r < 3; ++r) {
    const Image im = f.frame(r);
    const Planar p = table4Pose(rows[r].q2, rows[r].q3, rows[r].yaw);
    const Rgba8 ff = pixel(im, f.toFramePixel(p.E, 0));
    const Rgba8 dem = pixel(im, f.toFramePixel(p.E, 1));
    EXPECT_TRUE(orange(ff)) << "row " << r << ": " << str(ff);
    EXPECT_TRUE(green(dem)) << "row " << r << ": " << str(dem);
    // The right view is the DEM, not a copy: no base box at C1 there, but in the left view.
    const Rgba8 ffBase = pixel(im, f.toFramePixel(p.C1, 0));
    const Rgba8 demBase = pixel(im, f.toFramePixel(p.C1, 1));
    EXPECT_TRUE(baseBlue(ffBase)) << "row " << r << ": " << str(ffBase);
    EXPECT_TRUE(background(demBase)) << "row " << r << ": " << str(demBase);
    // The gap between the views.
    EXPECT_EQ(im.at(o.width + o.gap_px / 2, o.height / 2), (Rgba8{214, 217, 222, 255}));
  }
  // On the DEM's first link (pivot C0 -> J'2 = W1 = 1/3 m along the base's x) at q2 = 90 deg
  // (clear of the C0 marker's cross, 0.15 m), where the free-floating view shows no DEM link
  // (there the edge of its base box, C1 = (-1/6, -1/3) with half edges sqrt(0.6)/2, reaches).
  const Eigen::Vector3d onW1(0.22, 0, 0);
  const Image im = f.frame(1);
  const Rgba8 dem = pixel(im, f.toFramePixel(onW1, 1));
  const Rgba8 ff = pixel(im, f.toFramePixel(onW1, 0));
  EXPECT_TRUE(green(dem)) << str(dem);
  EXPECT_FALSE(green(ff)) << str(ff);
  EXPECT_THROW(f.toFramePixel(onW1, 2), std::out_of_range);
  EXPECT_THROW(f.frame(3), std::out_of_range);
}

TEST(ArmFrames, OverlayDrawsTheDemAsAGhostInOneView) {
  report::ArmFrameOptions o = plainOptions();
  o.side_by_side = false;
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()), o);
  const Image im = f.frame(1);
  EXPECT_EQ(im.width(), o.width);
  EXPECT_THROW(f.toFramePixel(Eigen::Vector3d::Zero(), 1), std::out_of_range);
  // The DEM's first link, seen through: green, but lighter than the solid DEM green.
  const Rgba8 g = pixel(im, f.toFramePixel(Eigen::Vector3d(0.22, 0, 0), 0));
  EXPECT_FALSE(background(g)) << str(g);
  EXPECT_GT(g.g, g.r + 15) << str(g);
  EXPECT_GT(g.r, 60) << str(g);  // faint: mixed with the background
  // The ghost is drawn over the free-floating links it lies along: at the (common) end effector
  // the orange is seen through green.
  const Rgba8 e = pixel(im, f.toFramePixel(table4Pose(kDeg90, 0, 0).E, 0));
  EXPECT_FALSE(orange(e)) << str(e);
  EXPECT_GT(e.g, e.r) << str(e);
  EXPECT_GT(e.r, 80) << str(e);
  EXPECT_LT(e.b, 110) << str(e);
  // Where the DEM has nothing (link 2 below J'2 at y = 0), the free-floating system is solid.
  const Rgba8 link2 = pixel(im, f.toFramePixel(Eigen::Vector3d(1.0 / 3, -0.2, 0), 0));
  EXPECT_TRUE(orange(link2)) << str(link2);
}

// In perspective too the ghost is seen over the links it lies along (brought towards the eye
// along each point's ray, so it stays where the frame's camera puts it).
TEST(ArmFrames, OverlayGhostIsOverTheLinksInPerspective) {
  report::ArmFrameOptions o = plainOptions();
  o.side_by_side = false;
  o.view.name = "iso";
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()), o);
  ASSERT_EQ(f.camera().projection, graphics::render::Projection::Perspective);
  const Image im = f.frame(1);
  const Rgba8 e = pixel(im, f.toFramePixel(table4Pose(kDeg90, 0, 0).E, 0));
  EXPECT_FALSE(orange(e)) << str(e);
  EXPECT_GT(e.g, e.r) << str(e);
  const Rgba8 g = pixel(im, f.toFramePixel(Eigen::Vector3d(0.22, 0, 0), 0));
  EXPECT_FALSE(background(g)) << str(g);
  EXPECT_GT(g.g, g.r + 15) << str(g);
}

TEST(ArmFrames, DesiredPoseIsAFaintGhost) {
  // At q = 0, asked to be at q2 = 90 deg; then there (so that the framing is the same with and
  // without the ghost).
  const std::vector<Row> rows{Row{0.0, 0, 0, 0, kDeg90, 0}, Row{1.0, kDeg90, 0, 0, kDeg90, 0}};
  const Eigen::Vector3d Ed = table4Pose(kDeg90, 0, 0).E;
  report::ArmFrameOptions o;
  ASSERT_TRUE(o.show_desired);
  const report::ArmFrames with(model::table4(), makeTrace(rows), o);
  EXPECT_TRUE(with.hasDesired());
  const Image a = with.frame(0);
  const Rgba8 ghost = pixel(a, with.toFramePixel(Ed, 0));
  const Rgba8 ghostDem = pixel(a, with.toFramePixel(Ed, 1));
  const Rgba8 actual = pixel(a, with.toFramePixel(Eigen::Vector3d(2, 0, 0), 0));
  EXPECT_TRUE(orange(actual)) << str(actual);
  for (Rgba8 c : {ghost, ghostDem}) {
    EXPECT_FALSE(background(c)) << str(c);
    EXPECT_FALSE(orange(c) || green(c)) << "not faint: " << str(c);
    EXPECT_GT(c.r + c.g + c.b, actual.r + actual.g + actual.b + 60) << str(c);
  }
  EXPECT_GT(ghost.r, ghost.b + 10) << "an orange tint: " << str(ghost);
  EXPECT_GT(ghostDem.g, ghostDem.r + 10) << "a green tint: " << str(ghostDem);

  o.show_desired = false;
  const report::ArmFrames without(model::table4(), makeTrace(rows), o);
  EXPECT_FALSE(without.hasDesired());
  const Rgba8 none = pixel(without.frame(0), without.toFramePixel(Ed, 0));
  EXPECT_TRUE(background(none)) << str(none);

  // An open-loop trace has no qd columns: no ghost, no error.
  const report::ArmFrames openLoop(model::table4(), makeTrace(rows, false),
                                   report::ArmFrameOptions());
  EXPECT_FALSE(openLoop.hasDesired());
}

TEST(ArmFrames, CaptionShowsTheControllersTorqueWhenTheTraceHasIt) {
  // A closed-loop trace holds u (the controller's) beside tau = u + d: the caption shows u, as
  // Fig. 11 and the metrics do, so a different tau leaves the frame as it is.
  std::vector<Row> rows = threePoses();
  for (Row& r : rows) r.tau2 = r.tau3 = 7.0;
  const report::ArmFrames with_u(model::table4(), makeTrace(rows, false, {}, {"u2", "u3"}),
                                 plainOptions());
  for (Row& r : rows) r.tau2 = r.tau3 = 9.0;
  const report::ArmFrames other_tau(model::table4(), makeTrace(rows, false, {}, {"u2", "u3"}),
                                    plainOptions());
  const report::ArmFrames tau_only(model::table4(), makeTrace(rows, false), plainOptions());
  EXPECT_TRUE(with_u.frame(1) == other_tau.frame(1));
  EXPECT_FALSE(with_u.frame(1) == tau_only.frame(1));
}

TEST(Caption, TheTorqueSymbolIsTheStatusOne) {
  graphics::render::FrameStatus st;
  st.jointLabels = {"2"};
  st.jointAngles = {0};
  st.torques = {1.5};
  st.torqueSymbol = "u";
  EXPECT_EQ(graphics::render::statusLines(st)[1], "\tu\u2082 = 1.50 N\u00b7m");
}

TEST(ArmFrames, SameInputGivesTheSameBytes) {
  const sim::Trace tr = makeTrace(threePoses());
  const report::ArmFrames a(model::table4(), tr), b(model::table4(), tr);
  const auto png0 = graphics::raster::encodePng(a.frame(0));
  a.frame(2);  // posing other rows leaves nothing behind
  EXPECT_EQ(graphics::raster::encodePng(a.frame(0)), png0);
  EXPECT_EQ(graphics::raster::encodePng(b.frame(0)), png0);
  EXPECT_EQ(graphics::raster::encodePng(a.filmstrip(3)),
            graphics::raster::encodePng(b.filmstrip(3)));
  const auto webp = a.animation(3, 10);
  EXPECT_EQ(b.animation(3, 10), webp);
  EXPECT_NE(graphics::raster::encodePng(a.frame(1)), png0);
}

// Renderers shared through a cache (as the report shares them between cases and between the
// side-by-side and overlay frames of a case) draw what fresh ones draw.
TEST(ArmFrames, SharedRenderersDrawTheSameFrames) {
  const sim::Trace tr = makeTrace(threePoses());
  graphics::render::RendererCache cache;
  report::ArmFrameOptions overlay;
  overlay.side_by_side = false;
  const report::ArmFrames a(model::table4(), tr, {}, &cache),
      b(model::table4(), tr, overlay, &cache);
  const report::ArmFrames fresh_a(model::table4(), tr), fresh_b(model::table4(), tr, overlay);
  for (int pass = 0; pass < 2; ++pass) {  // interleaved, twice: no state carries over
    EXPECT_EQ(a.frame(1), fresh_a.frame(1));
    EXPECT_EQ(b.frame(2), fresh_b.frame(2));
    EXPECT_EQ(a.filmstrip(3), fresh_a.filmstrip(3));
  }
  EXPECT_EQ(cache.size(), 1u);  // one for every frame size of the same sample count
  graphics::render::Renderer& r = cache.get(100, 80, 4);
  EXPECT_EQ(&cache.get(120, 60, 4), &r);
  EXPECT_EQ(r.width(), 120);
  EXPECT_EQ(r.height(), 60);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(&cache.get(100, 80, 1), &r);
  EXPECT_EQ(cache.size(), 2u);
}

namespace {
// The first frame of an animated WebP (a full key frame), its frame count and first duration.
struct FirstFrame {
  int frames = 0, durationMs = 0, canvasW = 0, canvasH = 0;
  Image image;
};
FirstFrame firstFrame(const std::vector<std::uint8_t>& bytes) {
  FirstFrame out;
  WebPData data{bytes.data(), bytes.size()};
  WebPMux* mux = WebPMuxCreate(&data, 0);
  if (!mux) return out;
  WebPMuxNumChunks(mux, WEBP_CHUNK_ANMF, &out.frames);
  WebPMuxGetCanvasSize(mux, &out.canvasW, &out.canvasH);
  WebPMuxFrameInfo info;
  if (WebPMuxGetFrame(mux, 1, &info) == WEBP_MUX_OK) {
    out.durationMs = info.duration;
    int w = 0, h = 0;
    uint8_t* rgba = WebPDecodeRGBA(info.bitstream.bytes, info.bitstream.size, &w, &h);
    if (rgba) {
      out.image = Image(w, h);
      std::copy(rgba, rgba + w * h * 4, out.image.bytes().begin());
      WebPFree(rgba);
    }
    WebPDataClear(&info.bitstream);
  }
  WebPMuxDelete(mux);
  return out;
}
}  // namespace

TEST(ArmFrames, AnimationHasTheFramesOfItsRows) {
  report::ArmFrameOptions o;
  o.animation_lossless = true;
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()), o);
  const Image first = f.frame(0);
  const FirstFrame a = firstFrame(f.animation(3, 10));
  EXPECT_EQ(a.frames, 3);
  EXPECT_EQ(a.canvasW, first.width());
  EXPECT_EQ(a.canvasH, first.height());
  EXPECT_EQ(a.durationMs, 100);  // 10 frames per second
  EXPECT_TRUE(a.image == first) << "lossless: the first frame is frame(0) exactly";
  EXPECT_THROW(f.animation(0, 10), std::invalid_argument);
  EXPECT_THROW(f.animation(3, 0), std::invalid_argument);

  // Lossy (the default): close to the frame, the end effector still where it belongs.
  const report::ArmFrames lossy(model::table4(), makeTrace(threePoses()));
  const FirstFrame b = firstFrame(lossy.animation(3, 4));
  EXPECT_EQ(b.frames, 3);
  EXPECT_EQ(b.durationMs, 250);
  ASSERT_EQ(b.image.width(), first.width());
  ASSERT_EQ(b.image.height(), first.height());
  EXPECT_FALSE(b.image == first);
  double sum = 0;
  for (std::size_t i = 0; i < first.bytes().size(); ++i)
    sum += std::abs(int(first.bytes()[i]) - int(b.image.bytes()[i]));
  EXPECT_LT(sum / first.bytes().size(), 2.0);
  const Rgba8 e = pixel(b.image, lossy.toFramePixel(Eigen::Vector3d(2, 0, 0), 0));
  EXPECT_TRUE(orange(e)) << str(e);
}

// A 3-link arm whose caption grows from "0.0°" to "−171.9°" and "−12345.68 N·m" per joint: every
// frame has one size (the caption wraps the joints once for the run), so the animation encodes.
TEST(ArmFrames, FramesOfAMovingThreeLinkArmHaveOneSize) {
  const std::vector<std::string> cols{"t",    "q2",      "q3",      "q4",      "tau2",   "tau3",
                                      "tau4", "base_qw", "base_qx", "base_qy", "base_qz"};
  sim::Trace tr(cols);
  tr.appendRow({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0});
  tr.appendRow({1, -3, -3, -3, -12345.678, -12345.678, -12345.678, 1, 0, 0, 0});
  tr.appendRow({2, 0.5, 0, -0.5, 1, 0, 1, 1, 0, 0, 0});
  for (bool side : {true, false}) {
    report::ArmFrameOptions o;
    o.width = 480;
    o.height = 300;
    o.side_by_side = side;
    const report::ArmFrames f(model::planarChain(3), tr, o);
    const Image first = f.frame(0);
    for (std::size_t r = 1; r < 3; ++r) {
      EXPECT_EQ(f.frame(r).width(), first.width()) << r;
      EXPECT_EQ(f.frame(r).height(), first.height()) << r;
    }
    const FirstFrame a = firstFrame(f.animation(3, 10));
    EXPECT_EQ(a.frames, 3);
    EXPECT_EQ(a.canvasW, first.width());
    EXPECT_EQ(a.canvasH, first.height());
  }
  // 480 px cannot hold three such joints to a line: the overlay's caption is taller than the
  // 2-line caption of the same arm in a frame wide enough for all three.
  report::ArmFrameOptions narrow, wide;
  narrow.side_by_side = wide.side_by_side = false;
  narrow.width = 480;
  wide.width = 1400;
  narrow.height = wide.height = 300;
  narrow.titles = wide.titles = false;
  const report::ArmFrames n(model::planarChain(3), tr, narrow), w(model::planarChain(3), tr, wide);
  const graphics::raster::TextMetrics m = graphics::raster::measureText(
      graphics::raster::Font(graphics::raster::Hinting::Slight), "Hg", 15);
  const int twoLines = 300 + 1 + 18 + static_cast<int>(std::ceil(m.ascent + m.descent + 22.5));
  EXPECT_EQ(w.frame(1).height(), twoLines);
  EXPECT_GT(n.frame(1).height(), twoLines);
}

// Table 4 with joint 3 turning about (0, 1, 1) / sqrt 2: not planar.
model::ManipulatorParameters tiltedArm() {
  model::ManipulatorParameters p = model::table4();
  p.joint_axes[1] = Eigen::Vector3d(0, 1, 1).normalized();
  return p;
}

TEST(ArmFrames, CameraIsChosenPerCase) {
  const report::ArmFrames flat(model::table4(), makeTrace(threePoses()), plainOptions());
  EXPECT_TRUE(flat.planar());
  EXPECT_EQ(flat.camera().projection, graphics::render::Projection::Orthographic);
  EXPECT_LT((flat.camera().forward() + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // A joint axis off z: the iso perspective.
  const report::ArmFrames tilted(tiltedArm(), makeTrace(threePoses()), plainOptions());
  EXPECT_FALSE(tilted.planar());
  EXPECT_EQ(tilted.camera().projection, graphics::render::Projection::Perspective);
  EXPECT_LT((tilted.camera().forward() + Eigen::Vector3d(1, -1, 1).normalized()).norm(), 1e-12);
  // Parallel axes, but the base turned about x in one row: not planar either.
  sim::Trace turned({"t", "q2", "q3", "base_qw", "base_qx", "base_qy", "base_qz"});
  turned.appendRow({0, 0, 0, 1, 0, 0, 0});
  turned.appendRow({1, 0, 0, std::cos(0.1), std::sin(0.1), 0, 0});
  EXPECT_FALSE(report::ArmFrames(model::table4(), turned, plainOptions()).planar());
  // The axes all along x with the base turning x onto z: planar in the x-y plane.
  model::ManipulatorParameters alongX = model::table4();
  for (auto& a : alongX.joint_axes) a = Eigen::Vector3d::UnitX();
  sim::Trace onto({"t", "q2", "q3", "base_qw", "base_qx", "base_qy", "base_qz"});
  onto.appendRow({0, 0, 0, std::cos(-kPi / 4), 0, std::sin(-kPi / 4), 0});  // -90 deg about y
  EXPECT_TRUE(report::ArmFrames(alongX, onto, plainOptions()).planar());
  // The scenario's view overrides, whatever the motion.
  const std::vector<std::pair<std::string, Eigen::Vector3d>> named{
      {"top", -Eigen::Vector3d::UnitZ()},
      {"front", Eigen::Vector3d::UnitY()},
      {"side", -Eigen::Vector3d::UnitX()},
      {"iso", -Eigen::Vector3d(1, -1, 1).normalized()}};
  for (const auto& [name, forward] : named) {
    for (const model::ManipulatorParameters& params : {model::table4(), tiltedArm()}) {
      report::ArmFrameOptions o = plainOptions();
      o.view.name = name;
      const report::ArmFrames f(params, makeTrace(threePoses()), o);
      EXPECT_LT((f.camera().forward() - forward).norm(), 1e-12) << name;
    }
  }
  report::ArmFrameOptions o = plainOptions();
  o.view = {"angles", 0, 0};  // the eye on +x: looking along -x
  EXPECT_LT((report::ArmFrames(model::table4(), makeTrace(threePoses()), o).camera().forward() +
             Eigen::Vector3d::UnitX())
                .norm(),
            1e-12);
  o.view.name = "sideways";
  EXPECT_THROW(report::ArmFrames(model::table4(), makeTrace(threePoses()), o),
               std::invalid_argument);
}

// The arm stretched along +x, its base pitched up by 30 deg about -y: in the front view the end
// effector is drawn where its height puts it, above where the flat arm's is.
TEST(ArmFrames, FrontViewShowsTheOutOfPlaneExtent) {
  report::ArmFrameOptions o = plainOptions();
  o.view.name = "front";
  o.show_com = false;
  const double a = kPi / 6;
  sim::Trace tr({"t", "q2", "q3", "base_qw", "base_qx", "base_qy", "base_qz"});
  tr.appendRow({0, 0, 0, 1, 0, 0, 0});
  tr.appendRow({1, 0, 0, std::cos(a / 2), 0, -std::sin(a / 2), 0});
  const report::ArmFrames f(model::table4(), tr, o);
  // The stretched arm's end effector is 2 m from C0 along the base's x (table4Pose).
  const Eigen::Vector3d flatE = table4Pose(0, 0, 0).E;
  const Eigen::Vector3d upE = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()) * flatE;
  EXPECT_NEAR(upE.z(), flatE.x() * std::sin(a), 1e-12);
  const Eigen::Vector2d p0 = f.toFramePixel(flatE, 0), p1 = f.toFramePixel(upE, 0);
  EXPECT_LT(p1.y(), p0.y() - 40) << "higher on the image";
  const Image flat = f.frame(0), up = f.frame(1);
  EXPECT_TRUE(orange(pixel(flat, p0))) << str(pixel(flat, p0));
  EXPECT_TRUE(orange(pixel(up, p1))) << str(pixel(up, p1));
  EXPECT_FALSE(orange(pixel(up, p0))) << str(pixel(up, p0));
  // In the top view the same two poses differ only along x: the height is not seen.
  o.view.name = "top";
  const report::ArmFrames top(model::table4(), tr, o);
  EXPECT_NEAR(top.toFramePixel(flatE, 0).y(), top.toFramePixel(upE, 0).y(), 1e-9);
}

TEST(ArmFrames, FilmstripHasCountTilesWithTimeStamps) {
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()));
  const report::ArmFrameOptions& o = f.options();
  // makeFilmstrip's layout: 10 px padding, 10 px gaps, a 1 px border, a 26 px label band; a
  // side-by-side tile stacks the two views 4 px apart.
  const int tileW = o.tile_width + 2, tileH = 2 * o.tile_height + 4 + 2;
  for (int count : {1, 3, 6}) {
    const Image s = f.filmstrip(count);
    EXPECT_EQ(s.width(), 20 + count * tileW + (count - 1) * 10) << count;
    EXPECT_EQ(s.height(), 20 + tileH + 26) << count;
    // A time stamp (dark text) under every tile.
    for (int i = 0; i < count; ++i) {
      int dark = 0;
      for (int y = 10 + tileH; y < s.height(); ++y)
        for (int x = 10 + i * (tileW + 10); x < 10 + i * (tileW + 10) + tileW; ++x)
          dark += s.at(x, y).r < 100;
      EXPECT_GT(dark, 20) << "tile " << i << " of " << count;
    }
  }
  EXPECT_THROW(f.filmstrip(0), std::invalid_argument);
}

TEST(ArmFrames, WriteAllWritesTheThreeFiles) {
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()));
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "spacearm_arm_frames";
  std::filesystem::remove_all(dir);
  const report::ArmFrameFiles files = f.writeAll(dir, "step", &f);
  EXPECT_EQ(files.frame, "step-frame.png");
  EXPECT_EQ(files.filmstrip, "step-filmstrip.png");
  EXPECT_EQ(files.animation, "step-animation.webp");
  EXPECT_EQ(f.middleRow(), 1u);
  EXPECT_TRUE(graphics::raster::decodePng(slurp(dir / files.frame)) == f.frame(1));
  EXPECT_TRUE(graphics::raster::decodePng(slurp(dir / files.filmstrip)) == f.filmstrip(6));
  const std::string webp = slurp(dir / files.animation);
  ASSERT_GT(webp.size(), 12u);
  EXPECT_EQ(std::string(webp.begin() + 8, webp.begin() + 12), "WEBP");
  EXPECT_THROW(f.writeAll(dir, ""), std::invalid_argument);
}

TEST(ArmFrames, WriteAllWithoutAnAnimationWritesTheFrameAndTheFilmstrip) {
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()));
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "spacearm_arm_frames_still";
  std::filesystem::remove_all(dir);
  const report::ArmFrameFiles files = f.writeAll(dir, "step", nullptr);
  EXPECT_EQ(files.animation, "");
  EXPECT_TRUE(graphics::raster::decodePng(slurp(dir / files.frame)) == f.frame(1));
  EXPECT_TRUE(graphics::raster::decodePng(slurp(dir / files.filmstrip)) == f.filmstrip(6));
  EXPECT_FALSE(std::filesystem::exists(dir / "step-animation.webp"));
}

TEST(ArmFrames, CaptionSaysTheRowsTimeAnglesAndTorques) {
  report::ArmFrameOptions o;
  o.font_path = std::string(SPACEARM_SOURCE_DIR) + "/assets/fonts/DejaVuSans.ttf";
  o.titles = false;  // the legend moves into the caption band when there is one
  const report::ArmFrames with(model::table4(), makeTrace(threePoses()), o);
  o.caption = false;
  const report::ArmFrames without(model::table4(), makeTrace(threePoses()), o);
  // Row 1: t = 1 s, q = (90, 0) deg, tau = (-2, 0.5) N m.
  graphics::render::FrameStatus st;
  st.time = 1.0;
  st.jointLabels = {"2", "3"};
  st.jointAngles = {kDeg90, 0};
  st.torques = {-2.0, 0.5};
  const graphics::raster::Font font(o.font_path, graphics::raster::Hinting::Slight);
  const Image expected =
      graphics::render::addCaption(without.frame(1), graphics::render::statusLines(st), font);
  EXPECT_TRUE(with.frame(1) == expected);
  st.torques = {-2.0, 0.6};
  EXPECT_FALSE(with.frame(1) == graphics::render::addCaption(
                                    without.frame(1), graphics::render::statusLines(st), font));
}

TEST(ArmFrames, CaptionAndTitlesCanBeTurnedOff) {
  report::ArmFrameOptions o = plainOptions();
  o.caption = false;
  o.titles = false;
  const report::ArmFrames f(model::table4(), makeTrace(threePoses()), o);
  const Image im = f.frame(0);
  EXPECT_EQ(im.height(), o.height);
  // Top-left corner, where the title would be: nothing dark.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 150; ++x) ASSERT_TRUE(background(im.at(x, y))) << x << ", " << y;
}

namespace {
void expectInvalid(const sim::Trace& tr, const std::string& mentions,
                   const report::ArmFrameOptions& o = report::ArmFrameOptions()) {
  try {
    report::ArmFrames f(model::table4(), tr, o);
    ADD_FAILURE() << "no exception; expected one naming " << mentions;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(ArmFrames, UnusableTracesGiveClearErrors) {
  const auto rows = threePoses();
  expectInvalid(makeTrace(rows, true, {"q2"}), "\"q2\"");
  expectInvalid(makeTrace(rows, true, {"q3"}), "\"q3\"");
  expectInvalid(makeTrace(rows, true, {"t"}), "\"t\"");
  expectInvalid(makeTrace(rows, true, {"base_qz"}), "\"base_qz\"");
  expectInvalid(makeTrace(rows, true, {}, {"q4"}), "\"q4\"");  // more joints than the model
  expectInvalid(makeTrace(rows, true, {"qd3"}), "\"qd3\"");    // desired columns half there
  expectInvalid(makeTrace(rows, true, {"tau2"}), "\"tau2\"");
  expectInvalid(makeTrace({}), "no rows");
  expectInvalid(makeTrace({Row{1, 0, 0, 0}, Row{0.5, 0, 0, 0}}), "non-decreasing");
  expectInvalid(makeTrace({Row{0, std::nan(""), 0, 0}}), "q2 is not finite in row 0");
  sim::Trace bad = makeTrace({});
  std::vector<double> row(bad.columns().size(), 0.0);  // base quaternion (0, 0, 0, 0)
  bad.appendRow(row);
  expectInvalid(bad, "unit quaternion");
  // Half the desired columns are fine when the desired pose is not drawn.
  report::ArmFrameOptions o;
  o.show_desired = false;
  EXPECT_NO_THROW(report::ArmFrames(model::table4(), makeTrace(rows, true, {"qd3"}), o));
  // The joints are the model's: a 3-link arm needs q4 (and tau4 when there are torques).
  try {
    report::ArmFrames f(model::planarChain(3), makeTrace(rows, false, {}, {"q4"}), o);
    ADD_FAILURE() << "tau4 is missing";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"tau4\""), std::string::npos) << e.what();
  }
  try {
    report::ArmFrames f(model::planarChain(3), makeTrace(rows, false), o);
    ADD_FAILURE() << "q4 is missing";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"q4\""), std::string::npos) << e.what();
  }
  const report::ArmFrames three(model::planarChain(3),
                                makeTrace(rows, false, {"tau2", "tau3"}, {"q4"}), o);
  // Stretched: J2 = 0, E = 3 m; C0 = (4 (-0.5) + 0.5 + 1.5 + 2.5) / 7 = 2.5 / 7 m from J2.
  const Image im3 = three.frame(0);
  const Rgba8 e3 = pixel(im3, three.toFramePixel(Eigen::Vector3d(3 - 2.5 / 7, 0, 0), 0));
  EXPECT_TRUE(orange(e3)) << str(e3);
  const Rgba8 beyond = pixel(im3, three.toFramePixel(Eigen::Vector3d(3 - 2.5 / 7 + 0.1, 0, 0), 0));
  EXPECT_FALSE(orange(beyond)) << str(beyond);
  // A font that cannot be loaded.
  report::ArmFrameOptions badFont;
  badFont.font_path = "/nonexistent/font.ttf";
  EXPECT_ANY_THROW(report::ArmFrames(model::table4(), makeTrace(rows), badFont));
}
