// Which plant, and from which state: what a scenario says of the plant, without Simbody.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace spacearm::plant {

enum class PlantKind { FreeFloating, Dem };
std::string toString(PlantKind kind);

// How the base (the DEM: its pivot body) may move. Spatial: six degrees of freedom (Simbody's
// Free; the DEM's pivot a Ball). Planar: in G's xy-plane, turning about z (Planar; the pivot a
// Pin about z): the same motion for an arm that moves in a plane (model::movesInAPlane) with
// inputs in it, in a smaller state (13 numbers instead of 19 for the paper's arm) and with no
// quaternion to keep on the unit sphere.
enum class BaseMotion { Spatial, Planar };

// Whether an attitude is a turn about G's z axis, and an angular velocity along it, exactly:
// what a planar base can take.
bool aboutZ(const Eigen::Quaterniond& attitude);
bool aboutZ(const Eigen::Vector3d& angular_velocity);

// The free choices of an initial state. The base's position and linear velocity are not among
// them: they are set so that C0 is at the origin and the total linear momentum is zero.
struct InitialConditions {
  Eigen::VectorXd q;   // active joint angles, rad (empty: zeros)
  Eigen::VectorXd dq;  // active joint rates, rad/s (empty: zeros)
  Eigen::Quaterniond base_attitude = Eigen::Quaterniond::Identity();  // base (or 1') in G
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();    // in G, rad/s
};

}  // namespace spacearm::plant
