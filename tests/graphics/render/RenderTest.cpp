// Renderer: pixels where the geometry is, MSAA coverage on edges, ghosts, segments, viewports.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "TestSupport.h"
#include "graphics/render/Compose.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Renderer.h"

using namespace spacearm::graphics::render;
namespace graphics = spacearm::graphics;
using spacearm::graphics::render::test::near;
using spacearm::graphics::render::test::toRgba8;

namespace {

Scene plainScene() {
  Scene s;
  s.grid.enabled = false;
  s.background = Color(1, 1, 1);
  s.lighting = test::flatLighting();
  return s;
}

Camera topDown(double halfHeight) {
  Camera c;
  c.halfHeight = halfHeight;
  c.eye = Eigen::Vector3d(0, 0, 10);
  c.nearPlane = 1;
  c.farPlane = 20;
  return c;
}

Eigen::Isometry3d turned(double angle, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

// Pixels that are neither (within tol) background nor the solid's colour.
int intermediatePixels(const graphics::raster::Image& im, graphics::raster::Rgba8 bg,
                       graphics::raster::Rgba8 fg, int tol) {
  int n = 0;
  for (int y = 0; y < im.height(); ++y) {
    for (int x = 0; x < im.width(); ++x) {
      const graphics::raster::Rgba8 p = im.at(x, y);
      if (!near(p, bg, tol) && !near(p, fg, tol)) ++n;
    }
  }
  return n;
}

}  // namespace

TEST(Renderer, BoxPixelsAreWhereTheCameraProjectsThem) {
  Scene s = plainScene();
  const Color red(0.8f, 0.1f, 0.1f);
  s.addBox(turned(0, Eigen::Vector3d(0.5, 0.25, 0)), Eigen::Vector3d(0.2, 0.1, 0.1), red);
  const Camera cam = topDown(1.0);
  Renderer r(160, 120);
  const graphics::raster::Image im = r.render(s, cam);
  const Eigen::Vector2d c = cam.toPixel(Eigen::Vector3d(0.5, 0.25, 0.1), 160, 120);
  EXPECT_TRUE(near(im.at(int(c.x()), int(c.y())), toRgba8(red), 2));
  // Just inside and just outside the x edges (0.3 and 0.7).
  const Eigen::Vector2d in = cam.toPixel(Eigen::Vector3d(0.66, 0.25, 0), 160, 120);
  const Eigen::Vector2d out = cam.toPixel(Eigen::Vector3d(0.74, 0.25, 0), 160, 120);
  EXPECT_TRUE(near(im.at(int(in.x()), int(in.y())), toRgba8(red), 2));
  EXPECT_TRUE(
      near(im.at(int(out.x()), int(out.y())), graphics::raster::Rgba8{255, 255, 255, 255}, 1));
  // Mirror positions are empty: +y is up and +x right in the image.
  const Eigen::Vector2d mirrored = cam.toPixel(Eigen::Vector3d(0.5, -0.25, 0), 160, 120);
  EXPECT_TRUE(near(im.at(int(mirrored.x()), int(mirrored.y())),
                   graphics::raster::Rgba8{255, 255, 255, 255}, 1));
  const Eigen::Vector2d left = cam.toPixel(Eigen::Vector3d(-0.5, 0.25, 0), 160, 120);
  EXPECT_TRUE(
      near(im.at(int(left.x()), int(left.y())), graphics::raster::Rgba8{255, 255, 255, 255}, 1));
}

TEST(Renderer, MultisamplingShowsCoverageOnSlantedEdges) {
  Scene s = plainScene();
  s.lighting.ambient = 1.0f;  // one flat colour: any other value on an edge is coverage
  s.lighting.diffuse = 0.0f;
  const Color dark(0.1f, 0.2f, 0.5f);
  s.addBox(turned(0.35, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.6, 0.3, 0.1), dark);
  const Camera cam = topDown(1.0);
  const graphics::raster::Rgba8 bg{255, 255, 255, 255}, fg = toRgba8(dark);

  Renderer msaa(120, 120, 4);
  ASSERT_EQ(msaa.samples(), 4);
  const graphics::raster::Image smooth = msaa.render(s, cam);
  Renderer aliased(120, 120, 1);
  const graphics::raster::Image jagged = aliased.render(s, cam);

  // The box's perimeter is about 3.6 units = 216 px: with 4x MSAA many edge pixels are partly
  // covered; without, every pixel is one colour or the other.
  EXPECT_GT(intermediatePixels(smooth, bg, fg, 3), 60);
  EXPECT_EQ(intermediatePixels(jagged, bg, fg, 3), 0);
  // Partial coverage takes the levels of 4 samples: at least two of 1/4, 1/2 and 3/4 of the way
  // from the background to the box colour appear (2 samples would give only 1/2).
  int levels[3] = {0, 0, 0};
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 120; ++x) {
      const double t = (255.0 - smooth.at(x, y).r) / (255.0 - fg.r);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(t - 0.25 * (k + 1)) < 0.03) ++levels[k];
      }
    }
  }
  EXPECT_GE((levels[0] > 0) + (levels[1] > 0) + (levels[2] > 0), 2)
      << levels[0] << " " << levels[1] << " " << levels[2];
  EXPECT_GT(levels[0] + levels[2], 0);
}

namespace {

// How many pixels of `frame` differ from the rounded mean of their scale x scale pixels of
// `device` (the same scene at scale times the size).
int pixelsNotTheDeviceMean(const graphics::raster::Image& frame,
                           const graphics::raster::Image& device, int scale) {
  const int n = scale * scale;
  int differing = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < scale; ++dy)
        for (int dx = 0; dx < scale; ++dx) {
          const graphics::raster::Rgba8 p = device.at(scale * x + dx, scale * y + dy);
          sum[0] += p.r, sum[1] += p.g, sum[2] += p.b, sum[3] += p.a;
        }
      const auto mean = [&](int k) { return static_cast<std::uint8_t>((sum[k] + n / 2) / n); };
      differing += frame.at(x, y) != graphics::raster::Rgba8{mean(0), mean(1), mean(2), mean(3)};
    }
  return differing;
}

Scene twoBoxes() {
  Scene s = plainScene();
  s.addBox(turned(0.35, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.6, 0.3, 0.1),
           Color(0.1f, 0.2f, 0.5f));
  s.addBox(turned(-0.2, Eigen::Vector3d(0.4, -0.5, 0)), Eigen::Vector3d(0.2, 0.2, 0.1),
           Color(0.9f, 0.3f, 0.1f));
  return s;
}

}  // namespace

// Supersampling is a box filter over a frame drawn at twice the size: each pixel the rounded
// mean of the 2 x 2 device pixels of the same scene drawn alone at 240 x 240.
TEST(Renderer, SupersamplingIsTheMeanOfADoubleSizeFrame) {
  const Scene s = twoBoxes();
  const Camera cam = topDown(1.0);
  Renderer ss(120, 120, 1, 2);
  ASSERT_EQ(ss.width(), 120);
  ASSERT_EQ(ss.supersample(), 2);
  const graphics::raster::Image frame = ss.render(s, cam);
  ASSERT_EQ(frame.width(), 120);
  ASSERT_EQ(frame.height(), 120);
  const graphics::raster::Image device = Renderer(240, 240, 1).render(s, cam);
  EXPECT_EQ(pixelsNotTheDeviceMean(frame, device, 2), 0);
}

// The same for 3 x 3 (the filter of any other scale than 2), on a frame that is not square.
TEST(Renderer, SupersamplingByThreeIsTheMeanOfATripleSizeFrame) {
  const Scene s = twoBoxes();
  const Camera cam = topDown(1.0);
  const graphics::raster::Image frame = Renderer(90, 70, 1, 3).render(s, cam);
  ASSERT_EQ(frame.width(), 90);
  ASSERT_EQ(frame.height(), 70);
  const graphics::raster::Image device = Renderer(270, 210, 1).render(s, cam);
  EXPECT_EQ(pixelsNotTheDeviceMean(frame, device, 3), 0);
}

// 2 x 2 supersampling with one sample antialiases like 4x MSAA: the slanted edges take the
// levels of four samples, and the two frames agree but for a few levels along the edges.
TEST(Renderer, SupersamplingAntialiasesLikeMultisampling) {
  Scene s = plainScene();
  s.lighting.ambient = 1.0f;
  s.lighting.diffuse = 0.0f;
  const Color dark(0.1f, 0.2f, 0.5f);
  s.addBox(turned(0.35, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.6, 0.3, 0.1), dark);
  const Camera cam = topDown(1.0);
  const graphics::raster::Rgba8 bg{255, 255, 255, 255}, fg = toRgba8(dark);
  const graphics::raster::Image ss = Renderer(120, 120, 1, 2).render(s, cam);
  const graphics::raster::Image msaa = Renderer(120, 120, 4).render(s, cam);
  EXPECT_GT(intermediatePixels(ss, bg, fg, 3), 60);
  int far = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) far += !near(ss.at(x, y), msaa.at(x, y), 100);
  EXPECT_EQ(far, 0);  // never more than a coverage step or two (64 levels each) apart
}

// Widths in pixels are frame pixels: a 4 px segment is about 4 px wide, supersampled or not.
TEST(Renderer, SupersampledLineWidthsAreInFramePixels) {
  Scene s = plainScene();
  s.grid.enabled = false;
  const Color black(0, 0, 0);
  s.addSegment(Eigen::Vector3d(-0.8, 0, 0), Eigen::Vector3d(0.8, 0, 0), black, 4.0f);
  const Camera cam = topDown(1.0);
  const auto darkRows = [](const graphics::raster::Image& im) {
    int rows = 0;
    for (int y = 0; y < im.height(); ++y) rows += im.at(60, y).r < 128;
    return rows;
  };
  EXPECT_EQ(darkRows(Renderer(120, 120, 1, 2).render(s, cam)),
            darkRows(Renderer(120, 120, 1).render(s, cam)));
  EXPECT_NEAR(darkRows(Renderer(120, 120, 1, 2).render(s, cam)), 4, 1);
  EXPECT_THROW(Renderer(16, 16, 1, 5), RenderError);
}

TEST(Renderer, LightingShadesFacesByTheirAngleToTheLight) {
  Scene s = plainScene();
  s.lighting.toLight = Eigen::Vector3d(1, 0, 1).normalized();
  s.lighting.ambient = 0.2f;
  s.lighting.diffuse = 0.8f;
  s.lighting.specular = 0.0f;
  const Color c(1.0f, 1.0f, 1.0f);
  s.background = Color(0, 0, 0);
  s.addSphere(Eigen::Vector3d::Zero(), 0.8, c);
  const Camera cam = topDown(1.0);
  Renderer r(101, 101);
  const graphics::raster::Image im = r.render(s, cam);
  // Centre: normal +z, cos 45 deg; towards +x the normal turns to the light, towards -x away.
  const double centre = 255 * (0.2 + 0.8 * std::sqrt(0.5));
  EXPECT_NEAR(im.at(50, 50).r, centre, 3);
  EXPECT_GT(im.at(75, 50).r, im.at(50, 50).r + 20);
  EXPECT_LT(im.at(25, 50).r, im.at(50, 50).r - 40);
}

TEST(Renderer, GhostsBlendOnceAndHideBehindCoincidentSolids) {
  const graphics::raster::Rgba8 white{255, 255, 255, 255};
  const Color blue(0.0f, 0.0f, 1.0f), green(0.1f, 0.7f, 0.2f);
  const float a = 0.3f;
  const Color once = blue * a + Color(1, 1, 1) * (1 - a);
  const Color twice = blue * a + once * (1 - a);

  Scene s = plainScene();
  s.lighting.ambient = 1.0f;  // every surface exactly its colour, whatever its normal
  s.lighting.diffuse = 0.0f;
  // A ghost made of two overlapping solids (a link and its joint sphere): one faint layer.
  Scene ghost = plainScene();
  ghost.addBox(turned(0, Eigen::Vector3d(-0.5, 0.5, 0)), Eigen::Vector3d(0.3, 0.1, 0.1), blue);
  ghost.addSphere(Eigen::Vector3d(-0.5, 0.5, 0), 0.12, blue);
  // A ghost exactly where an opaque solid is (desired pose = actual pose): the solid shows.
  s.addBox(turned(0, Eigen::Vector3d(0.5, -0.5, 0)), Eigen::Vector3d(0.2, 0.2, 0.1), green);
  ghost.addBox(turned(0, Eigen::Vector3d(0.5, -0.5, 0)), Eigen::Vector3d(0.2, 0.2, 0.1), blue);
  GhostStyle style;
  style.opacity = a;
  const Scene scene = overlay(s, ghost, style);

  const Camera cam = topDown(1.0);
  Renderer r(200, 200);
  const graphics::raster::Image im = r.render(scene, cam);
  auto at = [&](const graphics::raster::Image& image, double x, double y) {
    const Eigen::Vector2d p = cam.toPixel(Eigen::Vector3d(x, y, 0), 200, 200);
    return image.at(int(p.x()), int(p.y()));
  };
  EXPECT_TRUE(near(at(im, -0.7, 0.5), toRgba8(once), 2));  // box alone
  EXPECT_TRUE(near(at(im, -0.5, 0.5), toRgba8(once), 2));  // sphere over box
  EXPECT_TRUE(near(at(im, -0.55, 0.45), toRgba8(once), 2));
  EXPECT_TRUE(near(at(im, 0.5, -0.5), toRgba8(green), 2));  // coincident: the solid
  EXPECT_TRUE(near(at(im, 0.0, 0.0), white, 1));
  // Without the single-layer rule the overlap would be `twice`: make sure that is distinct.
  ASSERT_FALSE(near(toRgba8(once), toRgba8(twice), 10));

  // Ghosts of two different groups (say the desired pose and the DEM) do show through each other.
  Scene one = plainScene();
  one.addBox(turned(0, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.3, 0.3, 0.1), blue);
  GhostStyle g1 = style, g2 = style;
  g1.group = 1;
  g2.group = 2;
  Scene base = plainScene();
  base.lighting = s.lighting;
  const graphics::raster::Image both = r.render(overlay(overlay(base, one, g1), one, g2), cam);
  EXPECT_TRUE(near(at(both, 0.0, 0.0), toRgba8(twice), 3));

  // The second group wholly in front of the first (the renderer then keeps the first's depth)
  // or wholly behind it (it restores the opaque depth first): both show through either way.
  for (double dz : {2.0, -2.0}) {
    Scene moved = one;
    for (Solid& solid : moved.solids) solid.transform.pretranslate(Eigen::Vector3d(0, 0, dz));
    const graphics::raster::Image im2 = r.render(overlay(overlay(base, one, g1), moved, g2), cam);
    EXPECT_TRUE(near(at(im2, 0.0, 0.0), toRgba8(twice), 3)) << "dz " << dz;
    EXPECT_TRUE(near(at(im2, 0.5, 0.5), white, 1));
  }
}

TEST(Renderer, SegmentsHaveTheirPixelWidth) {
  Scene s = plainScene();
  const Color black(0, 0, 0);
  s.addSegment(Eigen::Vector3d(-0.8, 0.0, 0), Eigen::Vector3d(0.8, 0.0, 0), black, 4.0f);
  Renderer r(100, 100);
  const graphics::raster::Image im = r.render(s, topDown(1.0));
  // The line y = 0 lies on the boundary between rows 49 and 50: 4 px cover rows 48..51.
  int dark = 0;
  for (int y = 40; y < 60; ++y) {
    if (im.at(50, y).r < 128) ++dark;
  }
  EXPECT_EQ(dark, 4);
  EXPECT_LT(im.at(50, 48).r, 10);
  EXPECT_GT(im.at(50, 46).r, 245);
  EXPECT_GT(im.at(2, 50).r, 245);  // beyond the end point (x = -0.8 is pixel 10)
}

TEST(Renderer, GridIsDrawnBehindTheSolids) {
  Scene s = plainScene();
  s.grid.enabled = true;
  s.grid.spacing = 0.5;
  s.grid.offset = -0.5;
  s.grid.widthPx = 2.0f;
  Renderer r(200, 200);
  const Camera cam = topDown(1.0);  // 100 px per unit, x = 0 at column 100
  const graphics::raster::Image im = r.render(s, cam);
  EXPECT_LT(im.at(150, 30).r, 240);               // the line x = 0.5
  EXPECT_LT(im.at(100, 30).r, im.at(150, 30).r);  // the y axis, darker
  EXPECT_GT(im.at(130, 30).r, 250);               // between lines: background
  EXPECT_GT(im.at(125, 30).r, 250);
  EXPECT_DOUBLE_EQ(gridSpacing(s, cam, 200, 200), 0.5);
  Scene automatic = s;
  automatic.grid.spacing = 0;  // the view is 2 units across: a 0.2 step
  EXPECT_DOUBLE_EQ(gridSpacing(automatic, cam, 200, 200), 0.2);

  // A box over the line x = 0.25 of a finer grid hides it; the line shows beside the box.
  s.grid.spacing = 0.25;
  const Color red(0.8f, 0.1f, 0.1f);
  s.addBox(turned(0, Eigen::Vector3d(0.25, 0.25, 0)), Eigen::Vector3d(0.1, 0.1, 0.1), red);
  const graphics::raster::Image im2 = r.render(s, cam);
  EXPECT_TRUE(near(im2.at(125, 75), toRgba8(red), 2));
  EXPECT_LT(im2.at(125, 30).r, 240);
}

TEST(Renderer, SideBySideViewportsShowTheirOwnScenes) {
  Scene a = plainScene(), b = plainScene();
  const Color red(0.8f, 0.1f, 0.1f), green(0.1f, 0.7f, 0.2f);
  a.addBox(turned(0, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.5, 0.5, 0.1), red);
  b.addBox(turned(0, Eigen::Vector3d::Zero()), Eigen::Vector3d(0.5, 0.5, 0.1), green);
  Renderer r(210, 100);
  const auto vps = sideBySide(210, 100, 2, 10);
  ASSERT_EQ(vps.size(), 2u);
  EXPECT_EQ(vps[0].width, 100);
  EXPECT_EQ(vps[1].x, 110);
  const graphics::raster::Image im =
      renderSideBySide(r, {&a, &b}, {topDown(1.0), topDown(1.0)}, 10);
  EXPECT_TRUE(near(im.at(50, 50), toRgba8(red), 2));
  EXPECT_TRUE(near(im.at(160, 50), toRgba8(green), 2));
  EXPECT_TRUE(near(im.at(105, 50), graphics::raster::Rgba8{214, 217, 222, 255}, 0));  // the gap
  EXPECT_TRUE(near(im.at(5, 50), graphics::raster::Rgba8{255, 255, 255, 255}, 1));    // a's margin
}

// A renderer resized to a smaller frame, or grown to a larger one, draws what a fresh renderer of
// that size draws, to the byte (the report shares one renderer between its frame sizes).
TEST(Renderer, ResizedDrawsWhatAFreshRendererDraws) {
  Scene s = plainScene();
  s.grid.enabled = true;
  const Color red(0.8f, 0.1f, 0.1f), blue(0.0f, 0.0f, 1.0f);
  s.addBox(turned(0.4, Eigen::Vector3d(0.2, -0.1, 0)), Eigen::Vector3d(0.4, 0.2, 0.1), red);
  s.addSphere(Eigen::Vector3d(-0.4, 0.3, 0), 0.25, red);
  s.addSegment(Eigen::Vector3d(-0.8, -0.6, 0.2), Eigen::Vector3d(0.7, 0.5, 0.2), red, 3.0f);
  Scene ghost = plainScene();
  ghost.addBox(turned(-0.3, Eigen::Vector3d(0.1, 0.2, 0)), Eigen::Vector3d(0.4, 0.15, 0.1), blue);
  GhostStyle g;
  g.opacity = 0.3f;
  const Scene scene = overlay(s, ghost, g);
  const Camera cam = topDown(1.0);

  Renderer shared(230, 150);
  for (const auto& [w, h] : {std::pair{120, 90}, std::pair{230, 150}, std::pair{260, 70}}) {
    shared.resize(w, h);
    EXPECT_EQ(shared.width(), w);
    EXPECT_EQ(shared.height(), h);
    Renderer fresh(w, h);
    EXPECT_EQ(shared.render(scene, cam), fresh.render(scene, cam)) << w << "x" << h;
  }
  // Several views in a frame smaller than the buffers.
  shared.resize(150, 60);
  Renderer fresh(150, 60);
  EXPECT_EQ(renderSideBySide(shared, {&scene, &s}, {cam, cam}, 6),
            renderSideBySide(fresh, {&scene, &s}, {cam, cam}, 6));
  EXPECT_THROW(shared.resize(0, 10), RenderError);
}

// More ghost groups than the stencil's 8 bits count: each still blends once, and over the 255th
// group's pixels too (the groups after it start the stencil again from 0).
TEST(Renderer, ManyGhostGroupsEachBlendOnce) {
  const Color blue(0.0f, 0.0f, 1.0f);
  const float a = 0.3f;
  const Color once = blue * a + Color(1, 1, 1) * (1 - a);
  const Color twice = blue * a + once * (1 - a);
  Scene s = plainScene();
  s.lighting.ambient = 1.0f;
  s.lighting.diffuse = 0.0f;
  const int columns = 20, rows = 15;  // 300 groups, one box each in a 10 x 10 px cell
  auto centre = [&](int i) {
    return Eigen::Vector3d(-0.95 + 0.1 * (i % columns), -0.7 + 0.1 * (i / columns), 0);
  };
  auto addGhost = [&](int i, int group) {
    Solid& box = s.addBox(turned(0, centre(i)), Eigen::Vector3d(0.03, 0.03, 0.03), blue);
    box.opacity = a;
    box.ghostGroup = group;
  };
  for (int i = 0; i < columns * rows; ++i) addGhost(i, i + 1);
  addGhost(254, 301);  // over group 255's box
  const Camera cam = topDown(0.75);
  Renderer r(200, 150);
  const graphics::raster::Image im = r.render(s, cam);
  for (int i = 0; i < columns * rows; ++i) {
    const Eigen::Vector2d p = cam.toPixel(centre(i), 200, 150);
    EXPECT_TRUE(near(im.at(int(p.x()), int(p.y())), toRgba8(i == 254 ? twice : once), 2))
        << "group " << i + 1;
  }
}
