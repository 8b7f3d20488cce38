// The grid's plane met by the view's corner rays, and a step that keeps its lines apart.
#include "graphics/render/GridLayout.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "graphics/render/Camera.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

GridLayout gridLayout(const Scene& scene, const Eigen::Matrix4d& viewProj) {
  GridLayout out;
  const Grid& g = scene.grid;
  if (g.normal < 0 || g.normal > 2) throw RenderError("Grid: normal must be 0 (x), 1 (y) or 2 (z)");
  out.n = g.normal;
  out.a = (out.n + 1) % 3;
  out.b = (out.n + 2) % 3;
  const int n = out.n;
  out.offset = g.offset;
  if (std::isnan(out.offset)) {
    const Bounds b = boundsOf(scene);
    out.offset = b.empty() ? 0.0 : b.min[n] - std::max(1e-3, 0.02 * b.size().maxCoeff());
  }
  // Where the view's corner rays meet the plane (or, for rays that miss it, their far ends).
  const Eigen::Matrix4d inv = viewProj.inverse();
  for (int i = 0; i < 4; ++i) {
    const double x = i & 1 ? 1 : -1, y = i & 2 ? 1 : -1;
    const Eigen::Vector4d n4 = inv * Eigen::Vector4d(x, y, -1, 1);
    const Eigen::Vector4d f4 = inv * Eigen::Vector4d(x, y, 1, 1);
    const Eigen::Vector3d pn = n4.head<3>() / n4.w(), pf = f4.head<3>() / f4.w();
    const double dn = pf[n] - pn[n];
    const double t = std::abs(dn) > 1e-12 ? (out.offset - pn[n]) / dn : -1;
    Eigen::Vector3d p = t >= 0 && t <= 1 ? Eigen::Vector3d(pn + t * (pf - pn)) : pf;
    p[n] = out.offset;
    out.region.extend(p);
  }
  const double span = std::max(out.region.size()[out.a], out.region.size()[out.b]);
  out.step = g.spacing > 0 ? g.spacing : niceGridStep(span, 10);
  while (span / out.step > 400) out.step *= 2;
  return out;
}

}  // namespace spacearm::graphics::render
