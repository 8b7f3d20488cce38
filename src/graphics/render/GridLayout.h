// Where a scene's floor grid lies in a view: its plane, the part of it seen, its step (internal).
#pragma once

#include <Eigen/Core>

#include "graphics/render/Camera.h"

namespace spacearm::graphics::render {

// Where the grid lies: its plane (normal to world axis n, at coordinate offset), the part of it
// the view sees, and its step. Axes a and b span the plane, in the order (n + 1, n + 2) mod 3.
struct GridLayout {
  int n = 2, a = 0, b = 1;
  double offset = 0;
  double step = 1;
  Bounds region;  // on the plane; empty: the view does not see the plane
};

// Throws RenderError for a grid normal other than 0, 1 or 2.
GridLayout gridLayout(const Scene& scene, const Eigen::Matrix4d& viewProj);

}  // namespace spacearm::graphics::render
