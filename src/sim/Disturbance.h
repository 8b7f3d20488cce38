// Disturbances of a closed-loop run: torques on joints and external wrenches on the end effector
// or the base, each a step or a sinusoid switched on at a start and off at an end.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "plant/ExternalWrench.h"

namespace spacearm::sim {

// When and how a disturbance acts. It is on from `start` up to `end` (a right-open window, as
// steps switch: on when start <= epoch < end, see plant::DriveInput); both are breakpoints. A
// step has factor 1 while on; a sinusoid sin(angular_frequency (t - start) + phase), its phase
// counted from its own start so that a sinusoid with phase 0 switches on without a jump.
struct DisturbanceTimeLaw {
  enum class Kind { Step, Sinusoid };
  Kind kind = Kind::Step;
  double start = 0;                                      // s
  double end = std::numeric_limits<double>::infinity();  // s
  double angular_frequency = 1;                          // rad/s (sinusoid)
  double phase = 0;                                      // rad (sinusoid)

  bool on(double epoch) const { return start <= epoch && epoch < end; }
  // The factor that scales the disturbance's value at t (0 when off at `epoch`).
  double factor(double t, double epoch) const;
};

// A torque on one active joint: `value` N m times the law's factor (a step's value, a sinusoid's
// amplitude).
struct JointDisturbance {
  double value = 0;
  DisturbanceTimeLaw law;
};

// An external wrench: force and torque (in G) times the law's factor.
struct WrenchDisturbance {
  plant::ExternalWrench wrench;
  DisturbanceTimeLaw law;
};

struct Disturbances {
  std::vector<std::vector<JointDisturbance>> joints;  // per active joint (may be shorter)
  std::vector<WrenchDisturbance> wrenches;

  bool empty() const;
  // The earliest start of any of them, +infinity when there is none.
  double onset() const;
  // Every start and end, sorted and unique (the finite ones).
  std::vector<double> switchTimes() const;
  // The torque on each of n joints at (t, epoch).
  Eigen::VectorXd jointTorques(int n, double t, double epoch) const;
  // The wrenches at (t, epoch), appended to `out` (those off are left out).
  void appendWrenches(double t, double epoch, std::vector<plant::ExternalWrench>& out) const;
};

}  // namespace spacearm::sim
