// Which joints of a URDF tree move in the simulated chain, and where the chain starts and ends.
// Internal to scenario/.
#pragma once

#include <urdf_model/model.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/UrdfArm.h"

namespace spacearm::scenario {

// A mistake of the tree, named by its link or joint (and the child element, if any, to point at);
// the reader locates it in the file.
class UrdfTreeError : public std::runtime_error {
 public:
  UrdfTreeError(bool joint, std::string name, const char* inside, const std::string& what)
      : std::runtime_error(what), joint(joint), name(std::move(name)), inside(inside) {}
  bool joint;  // a joint's, else a link's
  std::string name;
  const char* inside;  // nullptr: the element itself
};

struct UrdfChain {
  const urdf::Link* base = nullptr;        // the root link, or the child of a floating `world`
  std::vector<const urdf::Joint*> joints;  // the revolute and continuous joints, base to tip
  const urdf::Link* tip = nullptr;         // the named tip, if any
};

// The chain of `model` as `options` choose it: a tree that still branches on moving joints, a
// `world` bolted or jointed to the robot, and a prismatic, planar, floating or mimic joint on the
// chain are UrdfTreeErrors; a tip or lock naming nothing is a UrdfOptionError.
UrdfChain chooseChain(const urdf::ModelInterface& model, const UrdfArmOptions& options);

// Whether a link has no mass (no <inertial>, or a mass of 0: its inertia, if any, is ignored).
bool massless(const urdf::Link& link);

}  // namespace spacearm::scenario
