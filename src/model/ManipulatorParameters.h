// The constant description of a free-floating manipulator: base, arm links and joints (Table 4).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace spacearm::model {

// A shape a body is drawn as (a URDF <visual>), placed in the body's frame. Drawing only: the
// dynamics never read it, and sameSystem ignores it.
struct Visual {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  Shape shape = Shape::Box;
  // Box: full edge lengths along the shape's x, y, z; Cylinder: (radius, radius, length) with its
  // axis along the shape's z (URDF's); Sphere: (radius, radius, radius); Mesh: the scale.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::string mesh_file;  // Mesh: the file as resolved from the URDF's folder
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // shape -> body frame (at C_i)
};

// One rigid body of the free-floating system. Its frame sits at its centre of mass; at zero joint
// angles every body frame is parallel to the base frame. Vectors are in the body's own frame.
struct BodyParameters {
  double mass = 1.0;                                            // m_i, kg
  Eigen::Matrix3d inertia = 0.1 * Eigen::Matrix3d::Identity();  // I_i about C_i, kg m^2
  Eigen::Vector3d L = Eigen::Vector3d::Zero();  // J_i -> C_i (unused for the base), m
  Eigen::Vector3d R = Eigen::Vector3d::Zero();  // C_i -> J_{i+1}, or -> end effector, m
  std::string name;  // the link's name (a URDF link, a TOML `name`); empty: none, numbered
  std::vector<Visual> visuals;  // empty: drawn as a stick figure
  // Named frames merged into the body (a URDF's link frames, the body's own first), their
  // origins from C_i. Description only, like the names.
  struct Point {
    std::string name;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  std::vector<Point> points;
};

// What a joint's actuator and stops allow (a URDF <limit>, a TOML setting). The dynamics never
// read them: the controller's torque is clipped to `effort` (control), the angle and rate limits
// are checked and reported, not enforced (no joint stops).
struct JointLimits {
  std::optional<double> effort;        // |u_j| <= effort, N m
  std::optional<double> lower, upper;  // lower <= q_j <= upper, rad
  std::optional<double> velocity;      // |dq_j| <= velocity, rad/s
  bool any() const { return effort || lower || upper || velocity; }
};

// bodies[0] is the base (the paper's link 1), bodies[k] the arm link k+1. joint_axes[k] is the
// axis of joint J_{k+2}, which connects bodies[k] to bodies[k+1], as a unit vector in the frame
// of bodies[k] (equally of bodies[k+1]: a revolute joint leaves its axis fixed in both).
// Names are the system's description, not its dynamics: no equation reads them, and two systems
// that differ only in names are the same system (sameSystem).
struct ManipulatorParameters {
  std::vector<BodyParameters> bodies;
  std::vector<Eigen::Vector3d> joint_axes;
  // joint_names[k]: the name of joint J_{k+2} (a URDF joint, a TOML `joint_name`); shorter than
  // joint_axes, or an entry empty: that joint has none and is known by its number.
  std::vector<std::string> joint_names;
  std::string name;  // the robot's name (a URDF <robot name>); empty: none
  // joint_limits[k]: the limits of joint J_{k+2}; shorter than joint_axes: the rest have none.
  // Like the names, not part of the dynamics (sameSystem ignores them).
  std::vector<JointLimits> joint_limits;

  int armLinkCount() const { return static_cast<int>(bodies.size()) - 1; }
  double totalMass() const;
};

// Table 4 of the paper: a 2-link planar arm along +x on a base, joint axes along z.
ManipulatorParameters table4();

// A planar arm of n equal links (0.5 m, 1 kg, 0.1 kg m^2) on the Table 4 base.
ManipulatorParameters planarChain(int arm_links);

// Isotropic inertia diag(I, I, I), the reading of Table 4's scalar I_i.
Eigen::Matrix3d isotropicInertia(double I);

// The same bodies and axes, number for number (two cases simulate the same system).
bool sameSystem(const ManipulatorParameters& a, const ManipulatorParameters& b);

// Whether the arm moves in G's xy-plane when its inputs do: every joint axis along +-z, and
// every body's centre of mass, joints and end effector (R, L) and principal axes in that plane
// (no products of inertia with z), exactly. The paper's arm is; a 3-D arm is not.
bool movesInAPlane(const ManipulatorParameters& p);

// Problems that make the parameters impossible, each naming the field (empty when valid).
std::vector<std::string> validate(const ManipulatorParameters& p);

}  // namespace spacearm::model
