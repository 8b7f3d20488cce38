// Gains and constants per active joint: a number for all, an array, or a table by joint.
#include "scenario/JointValues.h"

#include <cmath>
#include <cstdlib>
#include <optional>

#include "model/JointNames.h"

namespace spacearm::scenario {

namespace {

// The joint (index from 0) a table key names: a joint's name, or its number as text ("3").
std::optional<int> jointNamed(const model::ManipulatorParameters& p, const std::string& key) {
  if (const auto k = model::jointByName(p, key)) return k;
  char* end = nullptr;
  const long number = std::strtol(key.c_str(), &end, 10);
  if (!key.empty() && *end == '\0' && number >= 2 && number <= p.armLinkCount() + 1)
    return static_cast<int>(number) - 2;
  return std::nullopt;
}

std::string jointsText(const model::ManipulatorParameters& p) {
  const std::string names = model::jointNameList(p);
  return "2 to " + std::to_string(p.armLinkCount() + 1) + (names.empty() ? "" : ": " + names);
}

}  // namespace

std::vector<double> readJointValues(const LocatedTable& t, const std::string& key,
                                    const model::ManipulatorParameters& p, double& all,
                                    const NumberRange& range) {
  const toml::node* n = t.node(key);
  if (!n) return {};
  const std::size_t joints = static_cast<std::size_t>(p.armLinkCount());
  if (n->is_array()) {
    if (n->as_array()->size() != joints)
      t.fail(key, "needs one number per active joint, " + std::to_string(joints) + " (joints " +
                      jointsText(p) + "), not " + std::to_string(n->as_array()->size()));
    return t.numbers(key, {joints}, {}, range);
  }
  if (!n->is_table()) {
    all = t.number(key, all, range);
    return {};
  }
  const LocatedTable per(*n->as_table(), t.qualified(key), t.file());
  std::vector<double> out(joints, all);
  for (auto&& [name, value] : *n->as_table()) {
    const std::string joint(name.str());
    const std::optional<int> k = jointNamed(p, joint);
    if (!k)
      per.fail(name.source(), per.qualified(joint),
               "is not an active joint (joints " + jointsText(p) + ")");
    out[*k] = per.number(joint, all, range);
  }
  return out;
}

}  // namespace spacearm::scenario
