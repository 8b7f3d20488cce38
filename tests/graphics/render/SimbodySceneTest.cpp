// Scenes from Simbody decorations: primitives placed by the bodies, a known pose's pixels, and
// a reference image of a small arm with its desired-pose ghost. Compiled as C++17 (Simbody).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "TestArm.h"
#include "TestSupport.h"
#include "graphics/render/Compose.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Renderer.h"
#include "graphics/render/SimbodyScene.h"

using namespace spacearm::graphics::render;
namespace graphics = spacearm::graphics;
using spacearm::graphics::render::test::near;
using spacearm::graphics::render::test::readPng;
using spacearm::graphics::render::test::toRgba8;
using spacearm::graphics::render::test::writePng;

namespace {

int count(const Scene& s, Shape shape) {
  int n = 0;
  for (const Solid& x : s.solids) n += x.shape == shape;
  return n;
}

}  // namespace

TEST(SimbodyScene, BodyDecorationsArePlacedByTheBodyTransforms) {
  test::TestArm arm;
  const double x = 0.4, y = -0.2, theta = 0.3, q1 = 0.5, q2 = -0.7;
  arm.pose(x, y, theta, q1, q2);
  DecorationStats stats;
  const Scene s = sceneFromSystem(arm.system, arm.state, DecorationOptions(), &stats);
  // Base brick; two link cylinders; two joint spheres and the tip sphere.
  EXPECT_EQ(count(s, Shape::Box), 1);
  EXPECT_EQ(count(s, Shape::Cylinder), 2);
  EXPECT_EQ(count(s, Shape::Sphere), 3);
  EXPECT_EQ(stats.drawn, 6);
  EXPECT_EQ(stats.skipped, 0);

  // The base brick: centred at (x, y), its x axis turned by theta, half-lengths as decorated.
  const Solid* brick = nullptr;
  const Solid* tip = nullptr;
  std::vector<const Solid*> cylinders;
  for (const Solid& so : s.solids) {
    if (so.shape == Shape::Box) brick = &so;
    if (so.shape == Shape::Cylinder) cylinders.push_back(&so);
    if (so.shape == Shape::Sphere && std::abs(so.transform.linear().col(0).norm() - 0.06) < 1e-12) {
      tip = &so;
    }
  }
  ASSERT_NE(brick, nullptr);
  ASSERT_NE(tip, nullptr);
  EXPECT_NEAR(brick->transform.translation().x(), x, 1e-12);
  EXPECT_NEAR(brick->transform.translation().y(), y, 1e-12);
  const Eigen::Vector3d bx = brick->transform.linear().col(0);
  EXPECT_NEAR(bx.norm(), test::TestArm::kBaseHalf, 1e-12);
  EXPECT_NEAR(std::atan2(bx.y(), bx.x()), theta, 1e-12);
  EXPECT_NEAR(brick->transform.linear().col(2).norm(), 0.12, 1e-12);

  // Forward kinematics by hand.
  const Eigen::Vector2d j1 =
      Eigen::Vector2d(x, y) +
      test::TestArm::kBaseHalf * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  const double a1 = theta + q1, a2 = theta + q1 + q2;
  const Eigen::Vector2d j2 =
      j1 + test::TestArm::kLink1 * Eigen::Vector2d(std::cos(a1), std::sin(a1));
  const Eigen::Vector2d e =
      j2 + test::TestArm::kLink2 * Eigen::Vector2d(std::cos(a2), std::sin(a2));
  EXPECT_NEAR(tip->transform.translation().x(), e.x(), 1e-12);
  EXPECT_NEAR(tip->transform.translation().y(), e.y(), 1e-12);
  // The second link's cylinder: centred between j2 and e, its (unit-shape) y axis along the link
  // with the half length.
  ASSERT_EQ(cylinders.size(), 2u);
  const Solid& c2 = *cylinders[1];
  EXPECT_NEAR((c2.transform.translation().head<2>() - (j2 + e) / 2).norm(), 0, 1e-12);
  const Eigen::Vector3d axis = c2.transform.linear().col(1);
  EXPECT_NEAR(axis.norm(), test::TestArm::kLink2 / 2, 1e-12);
  EXPECT_NEAR(std::abs(axis.head<2>().normalized().dot((e - j2).normalized())), 1, 1e-12);
  EXPECT_NEAR(c2.transform.linear().col(0).norm(), 0.05, 1e-12);
  // The decorated colour.
  EXPECT_NEAR(c2.color.x(), 0.90f, 1e-6);
}

TEST(SimbodyScene, EveryKindOfDecorationBecomesPrimitives) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  matter.setShowDefaultGeometry(false);
  Body::Rigid b(MassProperties(1, Vec3(0), UnitInertia(1)));
  b.addDecoration(Transform(), DecorativeEllipsoid(Vec3(0.3, 0.2, 0.1)).setColor(Vec3(1, 0, 0)));
  b.addDecoration(Transform(), DecorativeLine(Vec3(0), Vec3(1, 0, 0)).setLineThickness(3));
  b.addDecoration(Transform(), DecorativeFrame(0.5));
  b.addDecoration(Transform(), DecorativePoint(Vec3(0, 1, 0)));
  b.addDecoration(Transform(), DecorativeCone(Vec3(0), UnitVec3(1, 0, 0), 0.4, 0.1));
  b.addDecoration(Transform(), DecorativeArrow(Vec3(0), Vec3(0, 0, 1), 0.2));
  b.addDecoration(Transform(), DecorativeTorus(0.5, 0.05));
  b.addDecoration(Transform(), DecorativeCircle(0.3));
  b.addDecoration(Transform(), DecorativeText("label"));
  b.addDecoration(Transform(), DecorativeSphere(0.1).setRepresentation(DecorativeGeometry::Hide));
  b.addDecoration(Transform(),
                  DecorativeBrick(Vec3(0.1)).setScaleFactors(Vec3(2, 3, 4)).setOpacity(0.5));
  MobilizedBody::Pin body(matter.Ground(), Transform(Vec3(1, 2, 0)), b, Transform());
  State state = system.realizeTopology();
  body.setOneQ(state, 0, EIGEN_PI / 2);

  // Below Position the state cannot be drawn.
  system.realize(state, Stage::Instance);
  try {
    sceneFromSystem(system, state);
    FAIL() << "no exception";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("Stage::Position"), std::string::npos) << e.what();
  }

  system.realize(state, Stage::Position);
  DecorationStats stats;
  const Scene s = sceneFromSystem(system, state, DecorationOptions(), &stats);
  EXPECT_EQ(stats.drawn, 9);
  EXPECT_EQ(stats.hidden, 1);
  EXPECT_EQ(stats.skipped, 1);  // the text
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_FLOAT_EQ(s.segments[0].widthPx, 3.0f);
  // The line from the body origin (1, 2) along the body's x, which the pin turned onto +y.
  EXPECT_NEAR((s.segments[0].a - Eigen::Vector3d(1, 2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.segments[0].b - Eigen::Vector3d(1, 3, 0)).norm(), 0, 1e-12);
  // Frame: 3 rods + 3 cones; cone; arrow: rod + cone; torus mesh; circle disc.
  EXPECT_EQ(count(s, Shape::Mesh), 1);
  EXPECT_EQ(count(s, Shape::Cone), 3 + 1 + 1);
  EXPECT_EQ(count(s, Shape::Cylinder), 3 + 1 + 1);
  EXPECT_EQ(count(s, Shape::Sphere), 2);  // ellipsoid and point
  // The scaled brick: half-lengths 0.1 * (2, 3, 4), half opaque.
  const Solid& brick = s.solids.back();
  ASSERT_EQ(brick.shape, Shape::Box);
  EXPECT_NEAR(brick.transform.linear().col(0).norm(), 0.2, 1e-12);
  EXPECT_NEAR(brick.transform.linear().col(1).norm(), 0.3, 1e-12);
  EXPECT_NEAR(brick.transform.linear().col(2).norm(), 0.4, 1e-12);
  EXPECT_FLOAT_EQ(brick.opacity, 0.5f);

  // Simbody's default geometry (frames of each body) comes in when the matter subsystem asks.
  matter.setShowDefaultGeometry(true);
  state = system.realizeTopology();
  body.setOneQ(state, 0, EIGEN_PI / 2);
  system.realize(state, Stage::Position);
  DecorationStats withDefaults;
  sceneFromSystem(system, state, DecorationOptions(), &withDefaults);
  EXPECT_GT(withDefaults.drawn, stats.drawn);
}

// A single link of known length along +x at 0 and at 90 degrees: its pixels are where the
// camera's projection puts them.
TEST(SimbodyScene, KnownPoseLightsTheProjectedPixels) {
  const double L = 1.0, w = 0.08;
  const SimTK::Vec3 colour(0.85, 0.35, 0.10);
  test::SingleLink link(L, w, colour);
  Camera cam;
  cam.halfHeight = 1.25;
  cam.eye = Eigen::Vector3d(0, 0, 5);
  cam.nearPlane = 1;
  cam.farPlane = 10;
  const int W = 200, H = 200;
  Renderer r(W, H);
  const graphics::raster::Rgba8 linkColour = toRgba8(Color(0.85f, 0.35f, 0.10f));
  const graphics::raster::Rgba8 bg = toRgba8(Scene().background);

  auto shot = [&](double q) {
    link.pose(q);
    Scene s = sceneFromSystem(link.system, link.state);
    s.grid.enabled = false;
    s.lighting = test::flatLighting();  // the face toward the camera shows its exact colour
    return r.render(s, cam);
  };
  auto pixel = [&](const graphics::raster::Image& im, double x, double y) {
    const Eigen::Vector2d p = cam.toPixel(Eigen::Vector3d(x, y, w), W, H);
    return im.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };

  const graphics::raster::Image at0 = shot(0);
  const graphics::raster::Image at90 = shot(EIGEN_PI / 2);
  // Link centre and near its far end; off the link: background.
  EXPECT_TRUE(near(pixel(at0, L / 2, 0), linkColour, 2));
  EXPECT_TRUE(near(pixel(at0, 0.95 * L, 0), linkColour, 2));
  EXPECT_TRUE(near(pixel(at0, 0, L / 2), bg, 1));
  EXPECT_TRUE(near(pixel(at0, L / 2, 2.5 * w), bg, 1));
  EXPECT_TRUE(near(pixel(at0, 1.05 * L, 0), bg, 1));
  EXPECT_TRUE(near(pixel(at90, 0, L / 2), linkColour, 2));
  EXPECT_TRUE(near(pixel(at90, 0, 0.95 * L), linkColour, 2));
  EXPECT_TRUE(near(pixel(at90, L / 2, 0), bg, 1));
  EXPECT_TRUE(near(pixel(at90, -L / 2, 0), bg, 1));
  // In pixels: at 0 the link runs right from the centre, at 90 up from it.
  EXPECT_TRUE(near(at0.at(W / 2 + 60, H / 2), linkColour, 2));
  EXPECT_TRUE(near(at90.at(W / 2, H / 2 - 60), linkColour, 2));
  EXPECT_TRUE(near(at90.at(W / 2, H / 2 + 60), bg, 1));
}

namespace {

graphics::raster::Image renderReferenceScene() {
  test::TestArm arm;
  arm.pose(0.05, -0.03, -0.15, 0.6, -0.9);
  Scene scene = sceneFromSystem(arm.system, arm.state);
  arm.pose(0.05, -0.03, -0.15, 0.8, -0.5);  // the desired pose
  const Scene desired = sceneFromSystem(arm.system, arm.state);
  scene = overlay(scene, desired);
  const int W = 240, H = 180;
  Bounds b = boundsOf(scene);
  Renderer r(W, H);
  return r.render(scene, frameBounds(b, static_cast<double>(W) / H));
}

}  // namespace

// Compare with a reference PNG kept in the repository, with a per-channel tolerance. On failure
// the actual and difference images are written and their paths printed. To regenerate (after a
// deliberate change, and then look at it): SPACEARM_UPDATE_RENDER_REFERENCE=1.
TEST(SimbodyScene, ArmMatchesTheReferenceImage) {
  const std::string ref =
      std::string(SPACEARM_SOURCE_DIR) + "/tests/graphics/render/reference/arm_ghost.png";
  const graphics::raster::Image actual = renderReferenceScene();
  const char* update = std::getenv("SPACEARM_UPDATE_RENDER_REFERENCE");
  if (update && std::string(update) == "1") {
    writePng(ref, actual);
    GTEST_SKIP() << "wrote the reference " << ref << "; look at it before committing";
  }
  ASSERT_TRUE(std::filesystem::exists(ref)) << ref;
  const graphics::raster::Image expected = readPng(ref);
  test::CompareOptions opt;
  opt.tolerance = 8;
  opt.maxBadFraction = 0.003;
  const test::CompareResult cmp = test::compareImages(expected, actual, opt);
  if (!cmp.passed) {
    const std::string dir = test::outputDir();
    writePng(dir + "/arm_ghost.actual.png", actual);
    writePng(dir + "/arm_ghost.diff.png", cmp.diff);
    ADD_FAILURE() << "the arm frame differs from " << ref << ": " << cmp.summary()
                  << "\n  actual: " << dir << "/arm_ghost.actual.png"
                  << "\n  diff:   " << dir << "/arm_ghost.diff.png";
  }
}
