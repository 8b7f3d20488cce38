// View and projection matrices, projection to pixels, and framing of bounds.
#include "graphics/render/Camera.h"

#include <algorithm>
#include <cmath>

#include "graphics/render/Meshes.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

void Bounds::extend(const Eigen::Vector3d& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Bounds::extend(const Bounds& b) {
  if (b.empty()) return;
  extend(b.min);
  extend(b.max);
}

std::vector<Eigen::Vector3d> Bounds::corners() const {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i) {
    c.emplace_back(i & 1 ? max.x() : min.x(), i & 2 ? max.y() : min.y(), i & 4 ? max.z() : min.z());
  }
  return c;
}

namespace {

// The solid's box before its transform: the unit shape's, or its mesh's (empty without one).
Bounds localBounds(const Solid& s) {
  Bounds local;
  if (s.shape == Shape::Mesh) {
    if (!s.mesh) return local;
    for (const auto& p : s.mesh->positions) local.extend(p.cast<double>());
  } else if (s.shape == Shape::Cone) {
    local.extend(Eigen::Vector3d(-1, 0, -1));
    local.extend(Eigen::Vector3d(1, 1, 1));
  } else {
    local.extend(Eigen::Vector3d::Constant(-1));
    local.extend(Eigen::Vector3d::Constant(1));
  }
  return local;
}

}  // namespace

Bounds boundsOf(const Solid& s) {
  Bounds b;
  const Bounds local = localBounds(s);
  if (local.empty()) return b;
  for (const auto& c : local.corners()) b.extend(s.transform * c);
  return b;
}

Bounds boundsOf(const Scene& scene) {
  Bounds b;
  for (const Solid& s : scene.solids) b.extend(boundsOf(s));
  for (const Segment& s : scene.segments) {
    b.extend(s.a);
    b.extend(s.b);
  }
  return b;
}

Bounds boundsOf(const std::vector<Scene>& scenes) {
  Bounds b;
  for (const Scene& s : scenes) b.extend(boundsOf(s));
  return b;
}

Eigen::Matrix4d Camera::viewMatrix() const {
  const Eigen::Vector3d f = forward();
  Eigen::Vector3d r = f.cross(up);
  if (r.norm() < 1e-12) r = f.unitOrthogonal();
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projectionMatrix(double aspect) const {
  const double n = nearPlane, f = farPlane;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (projection == Projection::Orthographic) {
    const double t = halfHeight, r = halfHeight * aspect;
    p(0, 0) = 1 / r;
    p(1, 1) = 1 / t;
    p(2, 2) = -2 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1;
  } else {
    const double t = 1 / std::tan(fovYDeg * EIGEN_PI / 360.0);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2 * f * n / (f - n);
    p(3, 2) = -1;
  }
  return p;
}

Eigen::Vector2d Camera::toPixel(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Vector4d clip =
      projectionMatrix(static_cast<double>(width) / height) * viewMatrix() * world.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return Eigen::Vector2d((ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height);
}

Eigen::Matrix3d viewBasis(const Framing& framing) {
  const Eigen::Vector3d f = framing.viewDirection.normalized();
  Eigen::Vector3d r = f.cross(framing.up);
  if (r.norm() < 1e-12) r = f.unitOrthogonal();
  r.normalize();
  Eigen::Matrix3d basis;
  basis.row(0) = r.transpose();
  basis.row(1) = r.cross(f).transpose();
  basis.row(2) = f.transpose();
  return basis;
}

Bounds boundsOf(const Scene& scene, const Eigen::Matrix3d& basis) {
  Bounds b;
  for (const Solid& s : scene.solids) {
    const Bounds local = localBounds(s);
    if (local.empty()) continue;
    for (const auto& c : local.corners()) b.extend(basis * (s.transform * c));
  }
  for (const Segment& s : scene.segments) {
    b.extend(basis * s.a);
    b.extend(basis * s.b);
  }
  return b;
}

namespace {

// The camera on points at offsets d (in the framing's basis: right, up, view direction) from c.
Camera frameBox(const Eigen::Vector3d& c, const std::vector<Eigen::Vector3d>& d, double aspect,
                const Framing& framing) {
  if (!(aspect > 0)) throw RenderError("frameBounds: the aspect ratio must be positive");
  if (!(framing.margin >= 0 && framing.margin < 0.45)) {
    throw RenderError("frameBounds: the margin must be in [0, 0.45)");
  }
  Camera cam;
  cam.projection = framing.projection;
  cam.up = framing.up;
  cam.fovYDeg = framing.fovYDeg;
  const Eigen::Vector3d f = viewBasis(framing).row(2).transpose();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  for (const auto& p : d) half = half.cwiseMax(p.cwiseAbs());
  const double hx = half.x(), hy = half.y(), hz = half.z();
  const double fill = 1 - 2 * framing.margin;
  const double extent = std::max({hx, hy, hz, 1e-6});
  cam.target = c;
  if (cam.projection == Projection::Orthographic) {
    cam.halfHeight = std::max({hy, hx / aspect, 1e-6}) / fill;
    const double dist = hz + 2 * extent + 1;
    cam.eye = c - f * dist;
    cam.nearPlane = std::max(1e-3, dist - hz - 0.5 * extent - 0.1);
    // Room behind for a floor grid just below the content.
    cam.farPlane = dist + hz + extent + 1;
  } else {
    // The nearest eye distance at which every corner projects inside the margins.
    const double tanY = std::tan(framing.fovYDeg * EIGEN_PI / 360.0) * fill;
    const double tanX = tanY * aspect;
    double dist = hz + 1e-6;
    for (const auto& p : d)
      dist = std::max({dist, std::abs(p.x()) / tanX - p.z(), std::abs(p.y()) / tanY - p.z()});
    cam.eye = c - f * dist;
    cam.nearPlane = std::max(1e-3, 0.5 * (dist - hz));
    cam.farPlane = dist + hz + 4 * extent + 1;
  }
  return cam;
}

}  // namespace

Camera frameBounds(const Bounds& bounds, double aspect, const Framing& framing) {
  if (bounds.empty()) throw RenderError("frameBounds: the bounds are empty (nothing to frame)");
  // Extents of the bounds in the camera basis about their centre.
  const Eigen::Matrix3d basis = viewBasis(framing);
  const Eigen::Vector3d c = bounds.center();
  std::vector<Eigen::Vector3d> d;
  for (const auto& p : bounds.corners()) d.push_back(basis * (p - c));
  return frameBox(c, d, aspect, framing);
}

Camera frameViewBounds(const Bounds& view_bounds, double aspect, const Framing& framing) {
  if (view_bounds.empty())
    throw RenderError("frameBounds: the bounds are empty (nothing to frame)");
  const Eigen::Matrix3d basis = viewBasis(framing);
  std::vector<Eigen::Vector3d> d;
  for (const auto& p : view_bounds.corners()) d.push_back(p - view_bounds.center());
  return frameBox(basis.transpose() * view_bounds.center(), d, aspect, framing);
}

double niceGridStep(double span, int targetCells) {
  if (!(span > 0) || targetCells < 1) return 1.0;
  const double raw = span / targetCells;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  const double step = m < 1.5 ? 1 : (m < 3.5 ? 2 : (m < 7.5 ? 5 : 10));
  return step * p;
}

}  // namespace spacearm::graphics::render
