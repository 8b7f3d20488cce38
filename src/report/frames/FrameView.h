// Which camera the arm frames take: the scenario's [report] view, or for "auto" top-down when the
// motion is planar and an axonometric perspective when it is not (docs/frames.md).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "graphics/render/Camera.h"
#include "model/ManipulatorParameters.h"

namespace spacearm::report {

// As the scenario's ReportSettings: "auto", "top", "front", "side", "iso", or "angles" with the
// azimuth and elevation (degrees; render/Views.h).
struct FrameView {
  std::string name = "auto";
  double azimuth_deg = 0, elevation_deg = 90;
};

// Every point of both systems moves in a plane z = const over the recorded motion: all joint
// axes are parallel (within kPlanarTolerance, as unit vectors: the norm of their cross product),
// and the base attitude of every row turns the common axis onto the inertial z axis (either
// sign, within the same tolerance). Then every body's frame differs from the inertial one only
// by a turn about z.
constexpr double kPlanarTolerance = 1e-9;
bool planarMotion(const model::ManipulatorParameters& params,
                  const std::vector<Eigen::Quaterniond>& attitudes);

// The framing a view names; "auto" is topView when planar, else isoView. Throws
// std::invalid_argument for an unknown name.
graphics::render::Framing frameViewFraming(const FrameView& view, bool planar);

}  // namespace spacearm::report
