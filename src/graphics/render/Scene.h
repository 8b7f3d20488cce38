// What a frame shows: lit solids, screen-width segments, a floor grid, lighting and background.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace spacearm::graphics::render {

using Color = Eigen::Vector3f;  // linear 0..1 RGB

// A triangle mesh in its own frame; counter-clockwise triangles seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // one per position
  std::vector<std::uint32_t> indices;    // three per triangle
};

// The unit shapes a Solid scales: Box [-1,1]^3; Cylinder radius 1, y in [-1,1] (as Simbody's
// DecorativeCylinder); Sphere radius 1; Cone base radius 1 at y = 0, apex at y = 1; Mesh: the
// solid's own mesh.
enum class Shape { Box, Cylinder, Sphere, Cone, Mesh };

struct Solid {
  Shape shape = Shape::Box;
  // Unit shape -> world: rotation and translation composed with any (non-uniform) scale.
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  std::shared_ptr<const TriangleMesh> mesh;  // Shape::Mesh only
  Color color = Color(0.7f, 0.7f, 0.7f);
  float opacity = 1.0f;    // < 1: drawn as a ghost, after every opaque thing
  int ghostGroup = 0;      // ghosts of one group blend as a single layer
  bool wireframe = false;  // draw triangle edges only
  bool twoSided = false;   // open or inconsistently wound meshes: no back-face culling
};

// A line segment drawn widthPx pixels wide whatever the zoom (Simbody's DecorativeLine).
struct Segment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Color color = Color(0.2f, 0.2f, 0.2f);
  float opacity = 1.0f;
  float widthPx = 2.0f;
};

// A segment from a to b (what Scene::addSegment adds), for a caller that keeps its own.
Segment makeSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Color& color,
                    float widthPx = 2.0f, float opacity = 1.0f);

// A square grid on a plane normal to a world axis (the floor z = const by default), with every
// majorEvery-th line darker and the two world axes in the plane through the origin darker still.
// It covers what the camera sees of the plane.
struct Grid {
  bool enabled = true;
  double spacing = 0;  // world units; 0: a 1-2-5 step giving about 10 cells across the view
  int normal = 2;      // the world axis the plane is normal to: 0 x, 1 y, 2 z
  // The plane's coordinate along that axis. NaN: just below the scene's solids (their least).
  double offset = std::numeric_limits<double>::quiet_NaN();
  int majorEvery = 5;
  bool axes = true;
  Color minor = Color(0.885f, 0.895f, 0.91f);
  Color major = Color(0.79f, 0.80f, 0.82f);
  Color axis = Color(0.60f, 0.62f, 0.66f);
  float widthPx = 1.0f;
};

// One directional light plus ambient, Blinn-Phong, shaded per fragment.
struct Lighting {
  Eigen::Vector3d toLight = Eigen::Vector3d(-0.35, 0.45, 1.0).normalized();  // world frame
  float ambient = 0.40f;
  float diffuse = 0.60f;
  float specular = 0.20f;
  float shininess = 48.0f;
};

struct Scene {
  std::vector<Solid> solids;
  std::vector<Segment> segments;
  Color background = Color(0.985f, 0.985f, 0.98f);
  Grid grid;
  Lighting lighting;

  // Primitives, each placed by a rigid pose (rotation + translation) in the world frame.
  Solid& addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& halfLengths,
                const Color& color, float opacity = 1.0f);
  Solid& addCylinder(const Eigen::Isometry3d& pose, double radius, double halfLength,
                     const Color& color, float opacity = 1.0f);  // axis: the pose's y
  Solid& addSphere(const Eigen::Vector3d& center, double radius, const Color& color,
                   float opacity = 1.0f);
  Solid& addCone(const Eigen::Isometry3d& pose, double baseRadius, double height,
                 const Color& color, float opacity = 1.0f);  // apex along the pose's +y
  Solid& addMesh(const Eigen::Affine3d& transform, std::shared_ptr<const TriangleMesh> mesh,
                 const Color& color, float opacity = 1.0f);
  // A rod of the given radius from a to b (a cylinder), and an arrow with a cone tip.
  Solid& addRod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                const Color& color, float opacity = 1.0f);
  void addArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaftRadius,
                double tipLength, const Color& color, float opacity = 1.0f);
  Segment& addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Color& color,
                      float widthPx = 2.0f, float opacity = 1.0f);
};

// The rotation taking +y to the unit vector dir (any one of them when dir = -y).
Eigen::Matrix3d rotationYTo(const Eigen::Vector3d& dir);

}  // namespace spacearm::graphics::render
