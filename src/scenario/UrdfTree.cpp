// The simulated chain of a URDF tree: its base (past a floating `world`), its moving joints, and
// the checks that the rest can be held rigid (branches, locks, the tip).
#include "scenario/UrdfTree.h"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace spacearm::scenario {

namespace {

const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

[[noreturn]] void failJoint(const urdf::Joint& j, const char* inside, const std::string& what) {
  throw UrdfTreeError(true, j.name, inside, what);
}
[[noreturn]] void failLink(const urdf::Link& l, const std::string& what) {
  throw UrdfTreeError(false, l.name, nullptr, what);
}

std::string holdIt(const std::string& joint) {
  return "hold it with [system] lock = [\"" + joint +
         "\"] or end the chain before it with [system] tip = \"LINK\"";
}

class Chooser {
 public:
  Chooser(const urdf::ModelInterface& model, const UrdfArmOptions& options)
      : model_(model), options_(options) {}

  UrdfChain choose() {
    for (const std::string& name : options_.lock) {
      if (!model_.getJoint(name))
        throw UrdfOptionError("lock", "no joint \"" + name + "\" in the URDF file");
      locked_.insert(name);
    }
    UrdfChain chain;
    chain.base = base();
    markMoving(chain.base);
    if (options_.tip.empty()) {
      walk(chain);
    } else {
      chain.tip = model_.getLink(options_.tip).get();
      if (!chain.tip)
        throw UrdfOptionError("tip", "no link \"" + options_.tip + "\" in the URDF file");
      towardsTip(chain);
    }
    return chain;
  }

 private:
  bool moves(const urdf::Joint& j) const {
    return j.type != urdf::Joint::FIXED && !locked_.count(j.name);
  }
  const urdf::Link* child(const urdf::Joint& j) const {
    return model_.getLink(j.child_link_name).get();
  }
  bool branchMoves(const urdf::Joint& j) const { return moves(j) || has_moving_.at(child(j)); }

  // The root, or past a massless `world`: the ground a free-floating system does not have.
  const urdf::Link* base() const {
    const urdf::Link* root = model_.getRoot().get();
    if (root->name != "world" || !massless(*root)) return root;
    if (root->child_joints.size() != 1)
      failLink(*root, "a massless \"world\" holds the robot by one floating joint (it has " +
                          std::to_string(root->child_joints.size()) + " joints)");
    const urdf::Joint& j = *root->child_joints[0];
    if (j.type == urdf::Joint::FLOATING) return child(j);
    const std::string why = j.type == urdf::Joint::FIXED
                                ? "fixes the robot to \"world\": the robot is bolted to the ground"
                                : std::string("joins the robot to \"world\" by a ") +
                                      typeName(j.type) + " joint: the robot is held by the ground";
    failJoint(j, nullptr,
              why +
                  ", and a free-floating system has none; remove the link \"world\" and this "
                  "joint (\"" +
                  j.child_link_name + "\" is then the base), or make the joint floating");
  }

  // has_moving_[link]: a moving joint is below it. Links in preorder, then backwards (no
  // recursion: a file's chain of fixed links may be deep).
  void markMoving(const urdf::Link* base) {
    std::vector<const urdf::Link*> order{base}, stack{base};
    while (!stack.empty()) {
      const urdf::Link* l = stack.back();
      stack.pop_back();
      for (const auto& j : l->child_joints) {
        order.push_back(child(*j));
        stack.push_back(order.back());
      }
    }
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      bool below = false;
      for (const auto& j : (*it)->child_joints) below = below || branchMoves(*j);
      has_moving_[*it] = below;
    }
  }

  // A moving joint on the chain: it must turn an arm link by itself.
  void checkOnChain(const urdf::Joint& j) const {
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      if (j.mimic)
        failJoint(j, "mimic",
                  "mimics joint \"" + j.mimic->joint_name +
                      "\": a mimic joint is not simulated (each joint moves by its own torque); " +
                      holdIt(j.name));
      return;
    }
    const std::string type = typeName(j.type);
    if (j.type == urdf::Joint::FLOATING)
      failJoint(j, nullptr,
                "type \"floating\" is the free base only as the one joint of a massless root link "
                "\"world\"; " +
                    holdIt(j.name));
    failJoint(j, nullptr,
              "type \"" + type +
                  "\" is not simulated (only revolute and continuous joints turn an arm link); " +
                  holdIt(j.name));
  }

  // The links that end the moving chains below `j` (at most 3), to suggest as tips.
  std::vector<std::string> ends(const urdf::Joint& j) const {
    std::vector<std::string> found;
    std::vector<const urdf::Joint*> stack{&j};
    while (!stack.empty() && found.size() < 3) {
      const urdf::Joint* at = stack.back();
      stack.pop_back();
      const urdf::Link* l = child(*at);
      if (moves(*at) && !has_moving_.at(l)) found.push_back(l->name);
      for (const auto& c : l->child_joints) stack.push_back(c.get());
    }
    return found;
  }

  [[noreturn]] void failBranches(const urdf::Link& l,
                                 const std::vector<const urdf::Joint*>& branches) const {
    std::string listed;
    std::vector<std::string> tips;
    for (const urdf::Joint* j : branches) {
      const std::vector<std::string> e = ends(*j);
      listed += (listed.empty() ? "\"" : ", \"") + j->name + "\" (to " + quotedList(e) + ")";
      tips.insert(tips.end(), e.begin(), e.end());
    }
    failLink(l, "the tree branches here on moving joints: " + listed +
                    "; the simulated arm is one chain: name its end with [system] tip = \"LINK\" "
                    "(" +
                    quotedList(tips) + ") or hold a branch with [system] lock = [\"JOINT\", ...]");
  }

  void walk(UrdfChain& chain) const {
    for (const urdf::Link* l = chain.base;;) {
      std::vector<const urdf::Joint*> branches;
      for (const auto& j : l->child_joints)
        if (branchMoves(*j)) branches.push_back(j.get());
      if (branches.empty()) return;
      if (branches.size() > 1) failBranches(*l, branches);
      if (moves(*branches[0])) {
        checkOnChain(*branches[0]);
        chain.joints.push_back(branches[0]);
      }
      l = child(*branches[0]);
    }
  }

  // The first moving joint at or below `j`.
  const urdf::Joint* firstMoving(const urdf::Joint& j) const {
    std::vector<const urdf::Joint*> stack{&j};
    while (!stack.empty()) {
      const urdf::Joint* at = stack.back();
      stack.pop_back();
      if (moves(*at)) return at;
      for (const auto& c : child(*at)->child_joints) stack.push_back(c.get());
    }
    return &j;
  }

  void towardsTip(UrdfChain& chain) const {
    std::vector<const urdf::Joint*> path;  // tip to base
    for (const urdf::Link* l = chain.tip; l != chain.base;) {
      if (!l->parent_joint)
        throw UrdfOptionError("tip", "the link \"" + options_.tip + "\" is not below the base \"" +
                                         chain.base->name + "\"");
      path.push_back(l->parent_joint.get());
      l = model_.getLink(l->parent_joint->parent_link_name).get();
    }
    std::reverse(path.begin(), path.end());
    for (std::size_t k = 0; k < path.size(); ++k) {
      const urdf::Link* l = model_.getLink(path[k]->parent_link_name).get();
      for (const auto& j : l->child_joints) {
        if (j.get() == path[k] || !branchMoves(*j)) continue;
        const urdf::Joint& off = *firstMoving(*j);
        failJoint(off, nullptr,
                  std::string("moves (") + typeName(off.type) +
                      ") but is off the chain from the base \"" + chain.base->name +
                      "\" to the tip \"" + chain.tip->name +
                      "\"; hold it with [system] lock = [\"" + off.name +
                      "\", ...] or choose another tip");
      }
      if (moves(*path[k])) {
        checkOnChain(*path[k]);
        chain.joints.push_back(path[k]);
      }
    }
  }

  const urdf::ModelInterface& model_;
  const UrdfArmOptions& options_;
  std::set<std::string> locked_;
  std::unordered_map<const urdf::Link*, bool> has_moving_;
};

}  // namespace

bool massless(const urdf::Link& link) {
  return !link.inertial || link.inertial->mass == 0;
}

UrdfChain chooseChain(const urdf::ModelInterface& model, const UrdfArmOptions& options) {
  return Chooser(model, options).choose();
}

}  // namespace spacearm::scenario
