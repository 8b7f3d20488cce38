// The task's time law and path: where the end effector should be, and how fast, at t.
#include "control/EndEffectorTask.h"

#include <algorithm>
#include <cmath>

namespace spacearm::control {

TimeLaw quinticTimeLaw(double start, double duration, double t) {
  const double tau = std::clamp((t - start) / duration, 0.0, 1.0);
  const double t2 = tau * tau;
  TimeLaw l;
  l.s = t2 * tau * (10 - 15 * tau + 6 * t2);
  l.ds = 30 * t2 * (1 - 2 * tau + t2) / duration;
  return l;
}

Eigen::Matrix3d rotationOfRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd turn(R_d * R.transpose());
  return turn.angle() * turn.axis();
}

TaskSample sampleTask(const EndEffectorTask& task, const Eigen::Vector3d& p0,
                      const Eigen::Matrix3d& R0, double t) {
  const TimeLaw l = quinticTimeLaw(task.start, task.duration, t);
  TaskSample out;
  if (task.path == TaskPath::Linear) {
    const Eigen::Vector3d d = task.target - p0;
    out.x = p0 + l.s * d;
    out.v = l.ds * d;
  } else {
    const Eigen::Vector3d r0 = p0 - task.center;
    const Eigen::Vector3d r = Eigen::AngleAxisd(l.s * task.angle, task.axis) * r0;
    out.x = task.center + r;
    out.v = l.ds * task.angle * task.axis.cross(r);
  }
  out.R = R0;
  if (task.orientation_rpy) {
    // Along the geodesic from R0 to R_d: R(s) = exp(s theta [k]x) R0, in G.
    const Eigen::AngleAxisd turn(rotationOfRpy(*task.orientation_rpy) * R0.transpose());
    out.R = Eigen::AngleAxisd(l.s * turn.angle(), turn.axis()).toRotationMatrix() * R0;
    out.w = l.ds * turn.angle() * turn.axis();
  }
  return out;
}

Eigen::Vector3d taskEndPoint(const EndEffectorTask& task, const Eigen::Vector3d& p0) {
  return sampleTask(task, p0, Eigen::Matrix3d::Identity(), task.start + task.duration).x;
}

double peakTaskSpeed(const EndEffectorTask& task, const Eigen::Vector3d& p0) {
  const double length = task.path == TaskPath::Linear
                            ? (task.target - p0).norm()
                            : std::abs(task.angle) * task.axis.cross(p0 - task.center).norm();
  return 15.0 / 8.0 * length / task.duration;
}

}  // namespace spacearm::control
