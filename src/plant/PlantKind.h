// Which plant, and from which state: what a scenario says of the plant, without Simbody.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace spacearm::plant {

enum class PlantKind { FreeFloating, Dem };
std::string toString(PlantKind kind);

// The free choices of an initial state. The base's position and linear velocity are not among
// them: they are set so that C0 is at the origin and the total linear momentum is zero.
struct InitialConditions {
  Eigen::VectorXd q;   // active joint angles, rad (empty: zeros)
  Eigen::VectorXd dq;  // active joint rates, rad/s (empty: zeros)
  Eigen::Quaterniond base_attitude = Eigen::Quaterniond::Identity();  // base (or 1') in G
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();    // in G, rad/s
};

}  // namespace spacearm::plant
