// A URDF link's <visual> shapes as the model's drawing-only visuals. Internal to scenario/.
#pragma once

#include <urdf_model/link.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"

namespace spacearm::scenario {

// The link's visuals placed by `link_frame` (the link's frame in the root link's, at zero joint
// angles) composed with each visual's <origin>. A mesh's relative file name is resolved from the
// folder of `source_name` (the URDF's path); "file://" is dropped, "package://" is kept as it is
// (it names a ROS package the drawing cannot find, and falls back to the stick figure).
std::vector<model::Visual> urdfVisuals(const urdf::Link& link, const Eigen::Isometry3d& link_frame,
                                       const std::string& source_name);

}  // namespace spacearm::scenario
