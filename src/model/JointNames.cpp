// Joint and body labels with their names (JointNames.h).
#include "model/JointNames.h"

#include "model/JointNumbering.h"

namespace spacearm::model {

std::string jointName(const ManipulatorParameters& p, int k) {
  return k >= 0 && static_cast<std::size_t>(k) < p.joint_names.size() ? p.joint_names[k] : "";
}

std::string jointCell(const ManipulatorParameters& p, int k) {
  const std::string name = jointName(p, k);
  return jointLabel(k) + (name.empty() ? "" : " (" + name + ")");
}

std::string jointTitle(const ManipulatorParameters& p, int k) {
  return "joint " + jointCell(p, k);
}

std::optional<int> jointByName(const ManipulatorParameters& p, const std::string& name) {
  for (std::size_t k = 0; k < p.joint_names.size(); ++k)
    if (!name.empty() && p.joint_names[k] == name) return static_cast<int>(k);
  return std::nullopt;
}

std::string jointNameList(const ManipulatorParameters& p) {
  std::string out;
  for (int k = 0; k < p.armLinkCount(); ++k) {
    const std::string name = jointName(p, k);
    if (name.empty()) continue;
    out += (out.empty() ? "" : ", ") + name + " (" + jointLabel(k) + ")";
  }
  return out;
}

std::string bodyTitle(const ManipulatorParameters& p, int i) {
  const std::string what = i == 0 ? "base" : "link " + std::to_string(i + 1);
  const std::string& name =
      i >= 0 && static_cast<std::size_t>(i) < p.bodies.size() ? p.bodies[i].name : "";
  return name.empty() ? what : what + " (" + name + ")";
}

}  // namespace spacearm::model
