// The base attitude as angles: a quaternion's rotation angle and its roll, pitch and yaw.
#pragma once

#include <vector>

namespace spacearm::report {

// z-y-x intrinsic angles (rad): R = Rz(yaw) Ry(pitch) Rx(roll), i.e. yaw about z, then pitch
// about the turned y, then roll about the twice-turned x. pitch in [-pi/2, pi/2], roll and yaw
// in [-pi, pi]. With the base's x along the arm, yaw is the heading of the arm's plane, pitch
// its climb out of the x-y plane and roll the turn about its own x.
struct RollPitchYaw {
  double roll = 0, pitch = 0, yaw = 0;
};
// Of the quaternion (w, x, y, z) after normalising it.
RollPitchYaw rollPitchYaw(double w, double x, double y, double z);

// The angle of the rotation, 2 acos|w| in [0, pi] of the normalised quaternion, computed as
// 2 atan2(|(x, y, z)|, |w|), which keeps its precision near 0.
double rotationAngle(double w, double x, double y, double z);

// The angles with each sample moved by a multiple of 2 pi to within pi of the one before.
std::vector<double> unwrapAngles(std::vector<double> angles);

}  // namespace spacearm::report
