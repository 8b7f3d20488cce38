// An end-effector task: a point (and optionally an orientation) reached along a path in time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace spacearm::control {

enum class TaskPath { Linear, Circular };
// rmrc: J*'s pseudo-inverse alone; rns: the joint rates kept in the reaction null space, where
// they leave the base's angular velocity zero (Nenchev et al. 1999).
enum class TaskMode { Rmrc, Rns };

struct EndEffectorTask {
  double start = 0;     // s
  double duration = 1;  // s, > 0: the time law s(t) runs from 0 to 1 over [start, start + duration]
  TaskPath path = TaskPath::Linear;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // linear: the end point in G, m
  // circular: the start point turned by `angle` about the line through `center` along `axis`.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
  double angle = 0;                                 // rad
  // The end effector's final orientation in G (roll, pitch, yaw about fixed x, y, z); none:
  // a position task (3 rows of J*).
  std::optional<Eigen::Vector3d> orientation_rpy;
  TaskMode mode = TaskMode::Rmrc;
  double gain = 2.0;      // K_x, 1/s, on the position and the orientation error
  double damping = 0.05;  // lambda_max of the damped least squares (m/s and rad/s units of J*)
  double damping_threshold = 0.05;  // epsilon: damping only where the smallest singular value < it

  int dimension() const { return orientation_rpy ? 6 : 3; }
};

// The quintic time law: s(t) from 0 to 1 over [start, start + duration], with zero rate and
// acceleration at both ends; s' its rate, 1/s.
struct TimeLaw {
  double s = 0, ds = 0;
};
TimeLaw quinticTimeLaw(double start, double duration, double t);

// The orientation of roll, pitch, yaw about fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationOfRpy(const Eigen::Vector3d& rpy);

// The end effector's desired pose and velocity at t, from its pose at the start (p0, R0).
struct TaskSample {
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // angular velocity in G
};
TaskSample sampleTask(const EndEffectorTask& task, const Eigen::Vector3d& p0,
                      const Eigen::Matrix3d& R0, double t);

// The end point of the task's path from p0 (the target, or the arc's end).
Eigen::Vector3d taskEndPoint(const EndEffectorTask& task, const Eigen::Vector3d& p0);
// The largest speed along the path, m/s (the quintic's peak 15/8 of the mean).
double peakTaskSpeed(const EndEffectorTask& task, const Eigen::Vector3d& p0);

// The orientation error as a rotation vector in G: the turn from R to R_d (|.| is its angle).
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R);

}  // namespace spacearm::control
