// Quaternion to rotation angle and to z-y-x roll, pitch and yaw; angle unwrapping.
#include "report/figures/Attitude.h"

#include <algorithm>
#include <cmath>

namespace spacearm::report {

RollPitchYaw rollPitchYaw(double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  // The entries of R = Rz(yaw) Ry(pitch) Rx(roll): R31 = -sin(pitch), R32 / R33 = tan(roll),
  // R21 / R11 = tan(yaw).
  RollPitchYaw a;
  a.roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  a.pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  a.yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return a;
}

double rotationAngle(double w, double x, double y, double z) {
  return 2 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
}

std::vector<double> unwrapAngles(std::vector<double> a) {
  const double twoPi = 2 * 3.14159265358979323846;
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(a[i - 1])) continue;
    a[i] -= twoPi * std::round((a[i] - a[i - 1]) / twoPi);
  }
  return a;
}

}  // namespace spacearm::report
