// The planar-motion test and the view names' framings.
#include "report/frames/FrameView.h"

#include <stdexcept>

#include "graphics/render/Views.h"

namespace spacearm::report {

bool planarMotion(const model::ManipulatorParameters& params,
                  const std::vector<Eigen::Quaterniond>& attitudes) {
  if (params.joint_axes.empty()) return false;
  const Eigen::Vector3d axis = params.joint_axes.front().normalized();
  for (const Eigen::Vector3d& a : params.joint_axes) {
    if (axis.cross(a.normalized()).norm() > kPlanarTolerance) return false;
  }
  for (const Eigen::Quaterniond& q : attitudes) {
    if ((q.normalized() * axis).cross(Eigen::Vector3d::UnitZ()).norm() > kPlanarTolerance) {
      return false;
    }
  }
  return true;
}

graphics::render::Framing frameViewFraming(const FrameView& view, bool planar) {
  if (view.name == "auto")
    return planar ? graphics::render::topView() : graphics::render::isoView();
  if (view.name == "top") return graphics::render::topView();
  if (view.name == "front") return graphics::render::frontView();
  if (view.name == "side") return graphics::render::sideView();
  if (view.name == "iso") return graphics::render::isoView();
  if (view.name == "angles")
    return graphics::render::angleView(view.azimuth_deg, view.elevation_deg);
  throw std::invalid_argument("ArmFrames: unknown view \"" + view.name +
                              "\" (auto, top, front, side, iso or angles)");
}

}  // namespace spacearm::report
