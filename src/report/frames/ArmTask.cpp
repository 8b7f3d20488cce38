// A task run's marks in the frames: the desired end-effector path (ee_d_*) dashed and its target
// (the desired point at the end) crossed, as the end-effector-path figure marks them.
#include <cmath>

#include "graphics/render/Scene.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

namespace {

// On and off lengths of the path's dashes, frame pixels at the target's depth.
constexpr double kDashOnPx = 9, kDashOffPx = 6;
constexpr double kEdge = 1e-9;  // of the period: a phase this close to a dash's end is at it

// A stroke of the marks, a to b: near-black, 2 px wide.
graphics::render::Segment taskSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return graphics::render::makeSegment(a, b, kTaskMark, 2.0f);
}

}  // namespace

void ArmFrames::Impl::readTask(const sim::Trace& trace) {
  for (const char* c : {"ee_d_x", "ee_d_y", "ee_d_z"})
    if (trace.indexOf(c) < 0) return;
  const auto &x = trace.column("ee_d_x"), &y = trace.column("ee_d_y"), &z = trace.column("ee_d_z");
  for (std::size_t r = 0; r < trace.rowCount(); ++r) {
    const Eigen::Vector3d p(x[r], y[r], z[r]);
    if (p.allFinite()) desiredPath.push_back(p);  // a row without a desired point draws none
  }
  if (desiredPath.empty()) return;
  // An X in the plane facing the frames' camera, as the figures' cross: its arms reach 1.6
  // C0 marker radii from the target, beyond the end effector's ball that ends on it.
  const Eigen::Matrix3d basis = graphics::render::viewBasis(framing);
  const Eigen::Vector3d r = basis.row(0).transpose(), u = basis.row(1).transpose();
  const double reach = 1.6 * ffDrawing->sizes().marker;
  const Eigen::Vector3d c = desiredPath.back(), d1 = reach * (r + u).normalized(),
                        d2 = reach * (r - u).normalized();
  taskCross = {taskSegment(c - d1, c + d1), taskSegment(c - d2, c + d2)};
}

graphics::render::Scene ArmFrames::Impl::taskOutline() const {
  graphics::render::Scene s;
  s.segments = taskCross;
  for (std::size_t k = 1; k < desiredPath.size(); ++k)
    s.segments.push_back(taskSegment(desiredPath[k - 1], desiredPath[k]));
  if (desiredPath.size() == 1) s.segments.push_back(taskSegment(desiredPath[0], desiredPath[0]));
  return s;
}

void ArmFrames::Impl::dashTheTask() {
  if (!task()) return;
  // World length of a frame pixel at the target's depth.
  const double h = opt.height - viewBand;
  double perPx = 2 * camera.halfHeight / h;
  if (camera.projection == graphics::render::Projection::Perspective) {
    const double depth = (desiredPath.back() - camera.eye).dot(camera.forward());
    perPx = 2 * depth * std::tan(camera.fovYDeg * EIGEN_PI / 360.0) / h;
  }
  const double on = kDashOnPx * perPx, period = (kDashOnPx + kDashOffPx) * perPx;
  // Along the path by arc length: the dashes start at its first point and are cut where they
  // turn, so a bent path keeps its shape.
  double at = 0;  // arc length of the current point, modulo the period
  for (std::size_t k = 1; k < desiredPath.size(); ++k) {
    const Eigen::Vector3d a = desiredPath[k - 1], b = desiredPath[k];
    const double len = (b - a).norm();
    double done = 0;
    while (len > 0 && done < len) {
      double phase = std::fmod(at + done, period);
      // A phase a rounding short of a dash's end is at it: the step to the end would be too
      // small to move at + done, and the loop would never end.
      if (phase < on && on - phase < kEdge * period) phase = on;
      if (phase >= on && period - phase < kEdge * period) phase = 0;
      const double step = std::min(len - done, phase < on ? on - phase : period - phase);
      if (phase < on)
        taskPath.push_back(
            taskSegment(a + (b - a) * (done / len), a + (b - a) * ((done + step) / len)));
      done += step;
    }
    at = std::fmod(at + len, period);
  }
}

}  // namespace spacearm::report
