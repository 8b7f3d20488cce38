// An arm described in URDF, read into the model's parameters (independent of the scenario TOML).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "model/ManipulatorParameters.h"
#include "scenario/ScenarioError.h"

namespace spacearm::scenario {

// The bounds a URDF arm must keep, those of the scenario's own [[system.body]]
// (docs/command-line.md, "Limits").
struct UrdfArmLimits {
  int max_arm_links = 32;
  double max_mass = 1e9;                      // kg, per link
  double max_inertia = 1e12;                  // kg m^2, per tensor entry
  double max_length = 1e3;                    // m, per component of L and R
  std::uintmax_t max_file_bytes = 16u << 20;  // a URDF names its meshes, it does not hold them
  // The shape of the XML, bounded before any parser builds a tree of it (docs/model.md, "A
  // hostile URDF file"): far above any arm's, far below what exhausts TinyXML's stack (one
  // recursion a level) or its time (each attribute compared with those before it).
  int max_xml_depth = 64;
  int max_xml_attributes = 64;  // on one element; <inertia> has the most a URDF uses, 6
  std::size_t max_xml_elements = 100000;
};

// The spacecraft bus a URDF arm is mounted on ([system.bus]): it joins the root link in the base.
struct UrdfBus {
  double mass = 0;                                    // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about its centre of mass, bus axes
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // its centre of mass in the bus frame, m
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();      // the root link's frame origin, bus frame
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();      // its orientation (URDF's roll-pitch-yaw)
};

// How a published URDF tree is cut into the simulated chain ([system] tip, lock, bus).
struct UrdfArmOptions {
  std::string tip;                // the link that ends the chain; empty: the chain's own end
  std::vector<std::string> lock;  // joints held rigid (merged as fixed) ...
  // ... at these angles (rad; a prismatic joint's offset, m); a locked joint not here: its zero.
  std::map<std::string, double> lock_at;
  std::optional<UrdfBus> bus;
};

// A `tip` or `lock` that names no link or joint of the file: the scenario's key is at fault.
class UrdfOptionError : public std::runtime_error {
 public:
  UrdfOptionError(std::string key, const std::string& what)
      : std::runtime_error(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The root link (or the child of a massless `world` on a floating joint) is the base, with the
// bus if any; each revolute or continuous joint on the chain starts an arm link, its <limit> read
// into joint_limits; every other link is merged, with the joints to it held at zero, into the
// body before it (fixed joints, locked joints, side branches without moving joints, everything
// beyond the tip). The end effector is the tip link's frame origin; without a tip, the massless
// leaf that ends a chain of fixed links after the last joint, else the last link's centre of
// mass. Every vector is expressed in the base's orientation at zero joint angles (the bus's, when
// there is one, else the root link's).
//
// A mistake in the file is a ScenarioError located in it (`source_name`:LINE:COLUMN, the key
// naming the element); one that belongs to the file as a whole (it cannot be read, is over the
// size limit, or urdfdom refuses it without naming an element) has line 0. The text must be
// well-formed XML within the limits' shape, its DOCTYPE (if any) declaring no entity.
model::ManipulatorParameters parseUrdfArm(std::string_view urdf_text,
                                          const std::string& source_name,
                                          const UrdfArmLimits& limits = {},
                                          const UrdfArmOptions& options = {});

// The text of a URDF file: a regular file of at most limits.max_file_bytes (a pipe, a device, a
// folder, a loop of symbolic links or a larger file is refused with the reason, at line 0).
std::string readUrdfFile(const std::string& path, const UrdfArmLimits& limits = {});

// The same, from a file (a missing or unreadable file: line 0).
model::ManipulatorParameters loadUrdfArm(const std::string& path, const UrdfArmLimits& limits = {},
                                         const UrdfArmOptions& options = {});

}  // namespace spacearm::scenario
