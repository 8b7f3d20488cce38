// Camera projection and framing of a whole motion with margins and a fixed aspect.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "graphics/render/Camera.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Views.h"

using namespace spacearm::graphics::render;

TEST(Camera, DefaultLooksDownMinusZWithYUp) {
  Camera cam;
  cam.halfHeight = 2;
  const Eigen::Vector2d c = cam.toPixel(Eigen::Vector3d(0, 0, 0), 400, 200);
  EXPECT_NEAR(c.x(), 200, 1e-9);
  EXPECT_NEAR(c.y(), 100, 1e-9);
  // +x goes right, +y goes up (smaller row), 1 unit = 50 px (half height 2 over 100 px).
  const Eigen::Vector2d px = cam.toPixel(Eigen::Vector3d(1, 0, 0), 400, 200);
  const Eigen::Vector2d py = cam.toPixel(Eigen::Vector3d(0, 1, 0), 400, 200);
  EXPECT_NEAR(px.x(), 250, 1e-9);
  EXPECT_NEAR(py.y(), 50, 1e-9);
  // Orthographic: depth does not move a point.
  const Eigen::Vector2d pz = cam.toPixel(Eigen::Vector3d(1, 0, -3), 400, 200);
  EXPECT_NEAR(pz.x(), 250, 1e-9);
}

namespace {

// The box of points swept by a link of length 1.5 turning about (0.2, -0.1) from -40 to 130 deg.
Bounds sweep(std::vector<Eigen::Vector3d>& points) {
  Bounds b;
  for (int i = 0; i <= 50; ++i) {
    const double a = (-40 + 170.0 * i / 50) * 3.14159265358979 / 180;
    const Eigen::Vector3d p(0.2 + 1.5 * std::cos(a), -0.1 + 1.5 * std::sin(a), 0.05);
    points.push_back(p);
    b.extend(p);
    b.extend(Eigen::Vector3d(0.2, -0.1, -0.05));
  }
  points.push_back(Eigen::Vector3d(0.2, -0.1, -0.05));
  return b;
}

void expectFramed(const Camera& cam, const std::vector<Eigen::Vector3d>& points, int w, int h,
                  double margin) {
  double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (const auto& p : points) {
    const Eigen::Vector2d q = cam.toPixel(p, w, h);
    minX = std::min(minX, q.x());
    maxX = std::max(maxX, q.x());
    minY = std::min(minY, q.y());
    maxY = std::max(maxY, q.y());
  }
  const double tol = 1e-6;
  EXPECT_GE(minX, margin * w - tol);
  EXPECT_LE(maxX, (1 - margin) * w + tol);
  EXPECT_GE(minY, margin * h - tol);
  EXPECT_LE(maxY, (1 - margin) * h + tol);
  // Tight: some extreme point touches a margin.
  const double slack = std::min({std::abs(minX - margin * w), std::abs(maxX - (1 - margin) * w),
                                 std::abs(minY - margin * h), std::abs(maxY - (1 - margin) * h)});
  EXPECT_LT(slack, 1e-3 * w) << minX << " " << maxX << " " << minY << " " << maxY;
}

}  // namespace

TEST(Camera, FramesAWholeMotionWithMarginsAtAnyAspect) {
  std::vector<Eigen::Vector3d> points;
  const Bounds b = sweep(points);
  for (auto [w, h] : {std::pair{800, 600}, std::pair{300, 600}, std::pair{1000, 200}}) {
    Framing f;
    f.margin = 0.1;
    const Camera cam = frameBounds(b, static_cast<double>(w) / h, f);
    expectFramed(cam, points, w, h, 0.1);
    // The whole box is inside the near/far range.
    for (const auto& c : b.corners()) {
      const double depth = (c - cam.eye).dot(cam.forward());
      EXPECT_GT(depth, cam.nearPlane);
      EXPECT_LT(depth, cam.farPlane);
    }
  }
}

TEST(Camera, PerspectiveFramingKeepsEverythingInViewWithMargins) {
  std::vector<Eigen::Vector3d> points;
  const Bounds b = sweep(points);
  Framing f;
  f.projection = Projection::Perspective;
  f.viewDirection = Eigen::Vector3d(0.3, 0.5, -1);
  f.margin = 0.1;
  const Camera cam = frameBounds(b, 4.0 / 3.0, f);
  expectFramed(cam, b.corners(), 800, 600, 0.1);
  for (const auto& c : b.corners()) {
    const double depth = (c - cam.eye).dot(cam.forward());
    EXPECT_GT(depth, cam.nearPlane);
    EXPECT_LT(depth, cam.farPlane);
  }
}

// Framed by its box in the camera's own axes, a motion seen obliquely fills the margins in
// perspective and orthographic views alike (the world box's corners would stick out of it: a
// rod along the iso view's line of sight, (1, -1, 0) to (-1, 1, 0), has a world box whose other
// corners (1, 1, 0) and (-1, -1, 0) lie far to its sides on the image).
TEST(Camera, ViewAlignedBoundsFrameAnObliqueViewTightly) {
  Scene rod;
  rod.segments.push_back({Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(-1, 1, 0)});
  const std::vector<Eigen::Vector3d> ends = {rod.segments[0].a, rod.segments[0].b};
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    Framing f = isoView();
    f.projection = p;
    f.margin = 0.1;
    const Camera cam = frameViewBounds(boundsOf(rod, viewBasis(f)), 4.0 / 3.0, f);
    expectFramed(cam, ends, 800, 600, 0.1);
    const Camera loose = frameBounds(boundsOf(rod), 4.0 / 3.0, f);
    const double tight_px =
        (cam.toPixel(ends[0], 800, 600) - cam.toPixel(ends[1], 800, 600)).norm();
    const double loose_px =
        (loose.toPixel(ends[0], 800, 600) - loose.toPixel(ends[1], 800, 600)).norm();
    // Never looser; here, in orthographic, the world box's side corners set the scale.
    EXPECT_GE(tight_px, loose_px - 1e-9);
    if (p == Projection::Orthographic) {
      EXPECT_GT(tight_px, 1.25 * loose_px);
    }
  }
  // The basis: right, up, view direction, orthonormal and right-handed as right x up = -view.
  const Eigen::Matrix3d basis = viewBasis(isoView());
  EXPECT_LT((basis * basis.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT((basis.row(0).cross(basis.row(1)) + basis.row(2)).norm(), 1e-15);
}

TEST(Camera, EmptyBoundsCannotBeFramed) {
  EXPECT_THROW(frameBounds(Bounds(), 1.0), RenderError);
}

TEST(Camera, NiceGridSteps) {
  EXPECT_DOUBLE_EQ(niceGridStep(3.8, 10), 0.5);
  EXPECT_DOUBLE_EQ(niceGridStep(10, 10), 1.0);
  EXPECT_DOUBLE_EQ(niceGridStep(0.23, 10), 0.02);
}

namespace {

// The camera's right, up and forward directions in world coordinates (rows of its view matrix).
struct Basis {
  Eigen::Vector3d right, up, forward;
};
Basis basisOf(const Camera& cam) {
  const Eigen::Matrix4d v = cam.viewMatrix();
  return {v.block<1, 3>(0, 0).transpose(), v.block<1, 3>(1, 0).transpose(),
          -v.block<1, 3>(2, 0).transpose()};
}

void expectBasis(const Framing& f, Projection projection, const Eigen::Vector3d& right,
                 const Eigen::Vector3d& up, const Eigen::Vector3d& forward, const char* name) {
  Bounds b;
  b.extend(Eigen::Vector3d(-1, -0.5, -0.2));
  b.extend(Eigen::Vector3d(2, 1, 0.7));
  const Camera cam = frameBounds(b, 1.6, f);
  const Basis k = basisOf(cam);
  EXPECT_EQ(cam.projection, projection) << name;
  EXPECT_LT((k.right - right).norm(), 1e-12) << name << ": right " << k.right.transpose();
  EXPECT_LT((k.up - up).norm(), 1e-12) << name << ": up " << k.up.transpose();
  EXPECT_LT((k.forward - forward).norm(), 1e-12) << name << ": forward " << k.forward.transpose();
}

}  // namespace

TEST(Views, EachNamedViewLooksTheWayItsNameSays) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  const auto O = Projection::Orthographic, P = Projection::Perspective;
  expectBasis(topView(), O, X, Y, -Z, "top");
  expectBasis(frontView(), O, X, Z, Y, "front");
  expectBasis(sideView(), O, Y, Z, -X, "side");
  // Iso: from the diagonal (1, -1, 1); right is then (1, 1, 0) / sqrt 2, up (-1, 1, 2) / sqrt 6.
  expectBasis(isoView(), P, Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0),
              Eigen::Vector3d(-1, 1, 2) / std::sqrt(6.0),
              -Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0), "iso");
  // Azimuth 30 deg, elevation 20 deg: the eye at (cos 20 cos 30, cos 20 sin 30, sin 20).
  const double c = std::cos(20 * EIGEN_PI / 180), s = std::sin(20 * EIGEN_PI / 180);
  const double ca = std::cos(30 * EIGEN_PI / 180), sa = std::sin(30 * EIGEN_PI / 180);
  expectBasis(angleView(30, 20), P, Eigen::Vector3d(-sa, ca, 0),
              Eigen::Vector3d(-s * ca, -s * sa, c), -Eigen::Vector3d(c * ca, c * sa, s),
              "angles 30 20");
  // Straight down from azimuth -90: the top view's directions, in perspective.
  expectBasis(angleView(-90, 90), P, X, Y, -Z, "angles -90 90");
  // Azimuth -90, elevation 0 is the front view's direction; iso's angles are iso's.
  expectBasis(angleView(-90, 0, O), O, X, Z, Y, "angles -90 0");
  expectBasis(angleView(-45, std::atan(1 / std::sqrt(2.0)) * 180 / EIGEN_PI), P,
              Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0), Eigen::Vector3d(-1, 1, 2) / std::sqrt(6.0),
              -Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0), "angles of iso");
}
