// An arm described in URDF, read into the model's parameters (independent of the scenario TOML).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/ManipulatorParameters.h"
#include "scenario/ScenarioError.h"

namespace spacearm::scenario {

// The bounds a URDF arm must keep, those of the scenario's own [[system.body]] (docs/command-line.md, "Limits").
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

// The root link is the base; each revolute or continuous joint starts an arm link (its limits
// are ignored); a fixed joint merges its child into the body before it. A massless link on a
// fixed joint at the tip marks the end effector, else the end effector is the last link's centre
// of mass. Every vector is expressed in the base's orientation at zero joint angles.
//
// A mistake in the file is a ScenarioError located in it (`source_name`:LINE:COLUMN, the key
// naming the element); one that belongs to the file as a whole (it cannot be read, is over the
// size limit, or urdfdom refuses it without naming an element) has line 0. The text must be
// well-formed XML within the limits' shape, its DOCTYPE (if any) declaring no entity.
model::ManipulatorParameters parseUrdfArm(std::string_view urdf_text,
                                          const std::string& source_name,
                                          const UrdfArmLimits& limits = {});

// The text of a URDF file: a regular file of at most limits.max_file_bytes (a pipe, a device, a
// folder, a loop of symbolic links or a larger file is refused with the reason, at line 0).
std::string readUrdfFile(const std::string& path, const UrdfArmLimits& limits = {});

// The same, from a file (a missing or unreadable file: line 0).
model::ManipulatorParameters loadUrdfArm(const std::string& path, const UrdfArmLimits& limits = {});

}  // namespace spacearm::scenario
