// Scene builders: primitives placed by poses, composite rods and arrows.
#include "graphics/render/Scene.h"

#include <cmath>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

Eigen::Affine3d scaled(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  Eigen::Affine3d t(pose.matrix());
  t.linear() = pose.linear() * scale.asDiagonal();
  return t;
}

Solid& push(Scene& s, Shape shape, const Eigen::Affine3d& t, const Color& color, float opacity) {
  Solid solid;
  solid.shape = shape;
  solid.transform = t;
  solid.color = color;
  solid.opacity = opacity;
  s.solids.push_back(solid);
  return s.solids.back();
}

}  // namespace

Eigen::Matrix3d rotationYTo(const Eigen::Vector3d& dir) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d d = dir.normalized();
  if (d.dot(y) < -1.0 + 1e-12) {
    return Eigen::AngleAxisd(EIGEN_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  return Eigen::Quaterniond::FromTwoVectors(y, d).toRotationMatrix();
}

Solid& Scene::addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& halfLengths,
                     const Color& color, float opacity) {
  return push(*this, Shape::Box, scaled(pose, halfLengths), color, opacity);
}

Solid& Scene::addCylinder(const Eigen::Isometry3d& pose, double radius, double halfLength,
                          const Color& color, float opacity) {
  return push(*this, Shape::Cylinder, scaled(pose, Eigen::Vector3d(radius, halfLength, radius)),
              color, opacity);
}

Solid& Scene::addSphere(const Eigen::Vector3d& center, double radius, const Color& color,
                        float opacity) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = center;
  return push(*this, Shape::Sphere, scaled(pose, Eigen::Vector3d::Constant(radius)), color,
              opacity);
}

Solid& Scene::addCone(const Eigen::Isometry3d& pose, double baseRadius, double height,
                      const Color& color, float opacity) {
  return push(*this, Shape::Cone, scaled(pose, Eigen::Vector3d(baseRadius, height, baseRadius)),
              color, opacity);
}

Solid& Scene::addMesh(const Eigen::Affine3d& transform, std::shared_ptr<const TriangleMesh> mesh,
                      const Color& color, float opacity) {
  if (!mesh) throw RenderError("Scene::addMesh: no mesh");
  Solid& s = push(*this, Shape::Mesh, transform, color, opacity);
  s.mesh = std::move(mesh);
  return s;
}

Solid& Scene::addRod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                     const Color& color, float opacity) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d d = b - a;
  if (d.norm() > 0) pose.linear() = rotationYTo(d);
  pose.translation() = (a + b) / 2;
  return addCylinder(pose, radius, d.norm() / 2, color, opacity);
}

void Scene::addArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaftRadius,
                     double tipLength, const Color& color, float opacity) {
  const Eigen::Vector3d d = to - from;
  const double len = d.norm();
  if (len <= 0) return;
  const double tip = std::min(tipLength, len);
  const Eigen::Vector3d u = d / len;
  const Eigen::Vector3d base = to - u * tip;
  if (len - tip > 0) addRod(from, base, shaftRadius, color, opacity);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotationYTo(u);
  pose.translation() = base;
  addCone(pose, std::max(2.5 * shaftRadius, 0.3 * tip), tip, color, opacity);
}

Segment makeSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Color& color,
                    float widthPx, float opacity) {
  Segment s;
  s.a = a;
  s.b = b;
  s.color = color;
  s.widthPx = widthPx;
  s.opacity = opacity;
  return s;
}

Segment& Scene::addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Color& color,
                           float widthPx, float opacity) {
  segments.push_back(makeSegment(a, b, color, widthPx, opacity));
  return segments.back();
}

}  // namespace spacearm::graphics::render
