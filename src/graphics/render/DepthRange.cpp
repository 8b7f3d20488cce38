// The solids' bounding boxes' corners projected to window depth.
#include "graphics/render/DepthRange.h"

#include <algorithm>

#include "graphics/render/Camera.h"

namespace spacearm::graphics::render {

std::optional<DepthRange> depthRange(const std::vector<const Solid*>& solids,
                                     const Eigen::Matrix4d& viewProj) {
  DepthRange r;
  for (const Solid* s : solids) {
    const Bounds b = boundsOf(*s);
    if (b.empty()) continue;
    for (const Eigen::Vector3d& c : b.corners()) {
      const Eigen::Vector4d clip = viewProj * c.homogeneous();
      if (clip.w() <= 1e-12) return std::nullopt;
      const double z = 0.5 * (clip.z() / clip.w()) + 0.5;
      r.min = std::min(r.min, z);
      r.max = std::max(r.max, z);
    }
  }
  return r;
}

}  // namespace spacearm::graphics::render
