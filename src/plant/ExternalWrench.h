// A force and a torque applied from outside the system (a contact, a thruster, a tether), in the
// inertial frame, on the end effector or the base.
#pragma once

#include <Eigen/Core>

namespace spacearm::plant {

enum class WrenchBody {
  EndEffector,  // the force acts at the end-effector point, the torque on the last link
  Base,         // the force acts through the base's centre of mass, the torque on the base
};

struct ExternalWrench {
  WrenchBody body = WrenchBody::EndEffector;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, in G
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, in G
};

}  // namespace spacearm::plant
