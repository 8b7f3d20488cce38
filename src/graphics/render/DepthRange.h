// The window depths a set of solids can reach in a view (internal).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

// The window-depth range [0, 1] a set of solids can reach: their boxes' corners, projected.
// Nullopt when a corner lies behind a perspective eye (the range is then unknown).
struct DepthRange {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
};
std::optional<DepthRange> depthRange(const std::vector<const Solid*>& solids,
                                     const Eigen::Matrix4d& viewProj);

}  // namespace spacearm::graphics::render
