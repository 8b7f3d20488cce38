// The camera (orthographic or perspective), world-to-pixel projection, and framing of a motion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

// An axis-aligned box; empty until extended.
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return !(min.array() <= max.array()).all(); }
  void extend(const Eigen::Vector3d& p);
  void extend(const Bounds& b);
  Eigen::Vector3d center() const { return (min + max) / 2; }
  Eigen::Vector3d size() const { return max - min; }
  std::vector<Eigen::Vector3d> corners() const;
};

// Bounds of a solid: its unit shape's box (or its mesh's), transformed.
Bounds boundsOf(const Solid& solid);
// Bounds of everything a scene draws (solids by their transformed unit-shape boxes, segments).
Bounds boundsOf(const Scene& scene);
// Bounds over many scenes, e.g. one per pose of a motion.
Bounds boundsOf(const std::vector<Scene>& scenes);

enum class Projection { Orthographic, Perspective };

struct Camera {
  Projection projection = Projection::Orthographic;
  Eigen::Vector3d eye = Eigen::Vector3d(0, 0, 10);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double halfHeight = 1.0;  // orthographic: half the visible height, world units
  double fovYDeg = 30.0;    // perspective: vertical field of view
  double nearPlane = 0.1, farPlane = 100.0;

  Eigen::Matrix4d viewMatrix() const;                     // world -> eye (OpenGL convention)
  Eigen::Matrix4d projectionMatrix(double aspect) const;  // eye -> clip
  Eigen::Vector3d forward() const { return (target - eye).normalized(); }

  // Pixel coordinates of a world point in a width x height image: x right, y down, the centre of
  // pixel (i, j) at (i + 0.5, j + 0.5).
  Eigen::Vector2d toPixel(const Eigen::Vector3d& world, int width, int height) const;
};

struct Framing {
  Projection projection = Projection::Orthographic;
  Eigen::Vector3d viewDirection = -Eigen::Vector3d::UnitZ();  // down -z onto the x-y plane
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double margin = 0.06;  // fraction of the image width / height kept free on each side
  double fovYDeg = 30.0;
};

// A camera that shows all of `bounds` in an image of the given aspect (width / height) with the
// margins, fixed for a whole motion when bounds cover the whole motion.
Camera frameBounds(const Bounds& bounds, double aspect, const Framing& framing = Framing());

// The framing's camera basis as rows: right, up, and the view direction (all unit).
Eigen::Matrix3d viewBasis(const Framing& framing);

// Bounds of the points of a scene (solids by their transformed box corners, segment ends) in
// the coordinates `basis * p`: with viewBasis, a box aligned with the camera, which fits an
// oblique view tightly where the world box's corners would stick out.
Bounds boundsOf(const Scene& scene, const Eigen::Matrix3d& basis);

// frameBounds for bounds given in viewBasis(framing) coordinates (see boundsOf above).
Camera frameViewBounds(const Bounds& view_bounds, double aspect, const Framing& framing);

// A 1-2-5 step near span / targetCells.
double niceGridStep(double span, int targetCells = 10);

}  // namespace spacearm::graphics::render
