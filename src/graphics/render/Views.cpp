// The named views' directions, up vectors and projections.
#include "graphics/render/Views.h"

#include <cmath>

namespace spacearm::graphics::render {

Framing topView() {
  return Framing();
}

Framing frontView() {
  Framing f;
  f.viewDirection = Eigen::Vector3d::UnitY();
  f.up = Eigen::Vector3d::UnitZ();
  return f;
}

Framing sideView() {
  Framing f;
  f.viewDirection = -Eigen::Vector3d::UnitX();
  f.up = Eigen::Vector3d::UnitZ();
  return f;
}

Framing isoView() {
  Framing f;
  f.projection = Projection::Perspective;
  f.viewDirection = -Eigen::Vector3d(1, -1, 1).normalized();
  f.up = Eigen::Vector3d::UnitZ();
  return f;
}

Framing angleView(double azimuthDeg, double elevationDeg, Projection projection) {
  const double az = azimuthDeg * EIGEN_PI / 180, el = elevationDeg * EIGEN_PI / 180;
  const Eigen::Vector3d horizontal(std::cos(az), std::sin(az), 0);
  const Eigen::Vector3d toEye = std::cos(el) * horizontal + std::sin(el) * Eigen::Vector3d::UnitZ();
  Framing f;
  f.projection = projection;
  f.viewDirection = -toEye.normalized();
  f.up = std::abs(std::cos(el)) > 1e-6 ? Eigen::Vector3d::UnitZ()
                                       : Eigen::Vector3d(-std::copysign(1.0, el) * horizontal);
  return f;
}

}  // namespace spacearm::graphics::render
