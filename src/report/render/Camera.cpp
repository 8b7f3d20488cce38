// View and projection matrices, projection to pixels, and framing of bounds.
#include "report/render/Camera.h"

#include <algorithm>
#include <cmath>

#include "report/render/Meshes.h"
#include "report/render/RenderError.h"

namespace spacearm::render {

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

Bounds boundsOf(const Solid& s) {
  Bounds local, b;
  if (s.shape == Shape::Mesh) {
    if (!s.mesh) return b;
    for (const auto& p : s.mesh->positions) local.extend(p.cast<double>());
  } else if (s.shape == Shape::Cone) {
    local.extend(Eigen::Vector3d(-1, 0, -1));
    local.extend(Eigen::Vector3d(1, 1, 1));
  } else {
    local.extend(Eigen::Vector3d::Constant(-1));
    local.extend(Eigen::Vector3d::Constant(1));
  }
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

Camera frameBounds(const Bounds& bounds, double aspect, const Framing& framing) {
  if (bounds.empty()) throw RenderError("frameBounds: the bounds are empty (nothing to frame)");
  if (!(aspect > 0)) throw RenderError("frameBounds: the aspect ratio must be positive");
  if (!(framing.margin >= 0 && framing.margin < 0.45)) {
    throw RenderError("frameBounds: the margin must be in [0, 0.45)");
  }
  Camera cam;
  cam.projection = framing.projection;
  cam.up = framing.up;
  cam.fovYDeg = framing.fovYDeg;
  const Eigen::Vector3d f = framing.viewDirection.normalized();
  Eigen::Vector3d r = f.cross(framing.up);
  if (r.norm() < 1e-12) r = f.unitOrthogonal();
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);

  // Extents of the bounds in the camera basis about their centre.
  const Eigen::Vector3d c = bounds.center();
  double hx = 0, hy = 0, hz = 0;
  for (const auto& p : bounds.corners()) {
    hx = std::max(hx, std::abs((p - c).dot(r)));
    hy = std::max(hy, std::abs((p - c).dot(u)));
    hz = std::max(hz, std::abs((p - c).dot(f)));
  }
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
    for (const auto& p : bounds.corners()) {
      const Eigen::Vector3d d = p - c;
      const double x = d.dot(r), y = d.dot(u), z = d.dot(f);
      dist = std::max({dist, std::abs(x) / tanX - z, std::abs(y) / tanY - z});
    }
    cam.eye = c - f * dist;
    cam.nearPlane = std::max(1e-3, 0.5 * (dist - hz));
    cam.farPlane = dist + hz + 4 * extent + 1;
  }
  return cam;
}

double niceGridStep(double span, int targetCells) {
  if (!(span > 0) || targetCells < 1) return 1.0;
  const double raw = span / targetCells;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  const double step = m < 1.5 ? 1 : (m < 3.5 ? 2 : (m < 7.5 ? 5 : 10));
  return step * p;
}

}  // namespace spacearm::render
