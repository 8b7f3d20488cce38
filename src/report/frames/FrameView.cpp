// The planar-motion test and the view names' framings.
#include "report/frames/FrameView.h"

#include <stdexcept>

#include "report/render/Views.h"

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

render::Framing frameViewFraming(const FrameView& view, bool planar) {
  if (view.name == "auto") return planar ? render::topView() : render::isoView();
  if (view.name == "top") return render::topView();
  if (view.name == "front") return render::frontView();
  if (view.name == "side") return render::sideView();
  if (view.name == "iso") return render::isoView();
  if (view.name == "angles") return render::angleView(view.azimuth_deg, view.elevation_deg);
  throw std::invalid_argument("ArmFrames: unknown view \"" + view.name +
                              "\" (auto, top, front, side, iso or angles)");
}

}  // namespace spacearm::report
