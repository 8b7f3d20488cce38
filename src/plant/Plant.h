// The Simbody system of a plant: the free-floating manipulator or its DEM, from one parameter set.
#pragma once

#include <Simbody.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "plant/JointDrive.h"
#include "plant/PlantKind.h"

namespace spacearm::plant {

// Everything the trace records of one state, in the inertial frame G (origin at C0).
struct PlantReadout {
  Eigen::VectorXd q, dq;
  Eigen::Quaterniond base_attitude;  // w >= 0
  Eigen::Vector3d p_GE;              // end effector
  Eigen::Vector3d p_GC0;             // system centre of mass (DEM: the pivot)
  Eigen::Vector3d L;                 // angular momentum about C0 (DEM: about the pivot)
  double kinetic_energy = 0;
};

class Plant {
 public:
  // The drive is fixed at construction: its integrated state is part of the system's topology.
  // A planar base needs an arm that moves in a plane (throws std::invalid_argument otherwise).
  Plant(PlantKind kind, const model::ManipulatorParameters& params,
        std::shared_ptr<const JointDrive> drive, BaseMotion motion = BaseMotion::Spatial);
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  PlantKind kind() const { return kind_; }
  BaseMotion baseMotion() const { return motion_; }
  int activeJointCount() const { return static_cast<int>(joints_.size()); }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const JointDrive& drive() const { return *drive_; }

  // A state realized to Velocity with C0 at the origin and zero linear momentum. A planar base
  // starts turned and turning about z only (throws std::invalid_argument otherwise).
  SimTK::State makeInitialState(const InitialConditions& ic) const;

  // Inputs to the drive at this state (t, q, dq, z, epoch).
  DriveInput driveInput(const SimTK::State& s) const;
  // The same into `in`, reusing its vectors' storage (for the force, at every stage).
  void fillDriveInput(const SimTK::State& s, DriveInput& in) const;
  double epoch(const SimTK::State& s) const;
  void setEpoch(SimTK::State& s, double epoch) const;
  // The joint torques the drive applies at this state.
  Eigen::VectorXd jointTorques(const SimTK::State& s) const;

  PlantReadout readout(const SimTK::State& s) const;  // needs Stage::Velocity
  // The base's (DEM: the pivot body's) angular velocity in G, rad/s; needs Stage::Velocity.
  Eigen::Vector3d baseAngularVelocity(const SimTK::State& s) const;

  // Scales the base's (free-floating) or the pivot's (DEM) attitude quaternion to unit norm, the
  // only constraint of both trees (e.g. after interpolating a state); a planar base has none.
  void normalizeBaseAttitude(SimTK::State& s) const;

  // Poses the system from joint angles and base attitude alone (for drawing a recorded row): at
  // rest, C0 at the origin, as makeInitialState would. In place: s must be a state of this
  // system (e.g. its default state); nothing is reallocated.
  void setPose(SimTK::State& s, const Eigen::VectorXd& q,
               const Eigen::Quaterniond& base_attitude) const;

 private:
  class DriveForce;

  void buildFreeFloating(const model::ManipulatorParameters& p);
  // The base (DEM: the pivot body) on Ground, as motion_ says.
  SimTK::MobilizedBody mobilizeBase(const SimTK::Body::Rigid& body, const SimTK::Transform& X_BM);
  void checkPlanarAttitude(const Eigen::Quaterniond& attitude, const char* what) const;
  void buildDem(const model::DemParameters& dem);
  void decorate(SimTK::MobilizedBody& body, const SimTK::Vec3& p_B_inboard,
                const SimTK::Vec3& p_B_outboard, int index, bool last);

  PlantKind kind_;
  BaseMotion motion_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::shared_ptr<const JointDrive> drive_;
  SimTK::MobilizedBody base_;  // Free or Planar (free-floating), Ball or Pin (DEM)
  std::vector<SimTK::MobilizedBody::Pin> joints_;
  // Each joint's angle and rate in the state's q and u, fixed once the model is: read and
  // written directly at every stage, instead of looked up through the mobilizer each time.
  std::vector<SimTK::QIndex> joint_q_;
  std::vector<SimTK::UIndex> joint_u_;
  SimTK::Vec3 p_last_E_;               // end effector in the last body's frame
  DriveForce* drive_force_ = nullptr;  // owned by forces_
};

}  // namespace spacearm::plant
