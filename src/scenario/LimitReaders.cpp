// The joint limits of a scenario: per body in [[system.body]], and [control] torque_limit.
#include "scenario/LimitReaders.h"

#include <cmath>

#include "model/JointNames.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

namespace {

constexpr NumberRange kLimitTorque = positiveUpTo(1e12, "N m");

std::optional<double> optionalNumber(const LocatedTable& b, const char* key,
                                     const NumberRange& range) {
  if (!b.has(key)) return std::nullopt;
  return b.number(key, 0, range);
}

// The joint a key of a torque_limit table calls: its number ("3") or its name.
int jointOfKey(const LocatedTable& t, const std::string& key,
               const model::ManipulatorParameters& p) {
  const int n = p.armLinkCount();
  if (const auto k = model::jointByName(p, key)) return *k;
  char* end = nullptr;
  const long j = std::strtol(key.c_str(), &end, 10);
  if (!key.empty() && *end == '\0' && j >= 2 && j <= n + 1) return static_cast<int>(j) - 2;
  const std::string names = model::jointNameList(p);
  t.fail(key, "is not a joint: give an active joint's number, 2 to " + std::to_string(n + 1) +
                  (names.empty() ? std::string() : ", or a name: " + names));
}

}  // namespace

model::JointLimits readJointLimits(const LocatedTable& b) {
  model::JointLimits l;
  l.effort = optionalNumber(b, "effort", kLimitTorque);
  l.lower = optionalNumber(b, "lower", kAnyAngle);
  l.upper = optionalNumber(b, "upper", kAnyAngle);
  l.velocity = optionalNumber(b, "velocity", positiveUpTo(kMaxRate, "rad/s"));
  if (l.lower && l.upper && !(*l.lower <= *l.upper))
    b.fail("upper", "must be at least `lower` (" + shortText(*l.lower) + " rad)");
  return l;
}

void readTorqueLimits(const LocatedTable& t, Scenario& sc) {
  sc.saturate = t.boolean("saturate", true);
  const std::string windup = t.string("anti_windup", "none");
  if (windup != "none" && windup != "clamp")
    t.fail("anti_windup", "must be \"none\" or \"clamp\" (got \"" + windup + "\")");
  sc.anti_windup = windup == "clamp";
  if (sc.anti_windup && !sc.saturate)
    t.fail("anti_windup",
           "\"clamp\" holds an integral while its torque is clipped, and "
           "saturate = false clips none: set saturate = true or leave it out");
  const toml::node* node = t.node("torque_limit");
  if (!node) return;
  const std::size_t n = static_cast<std::size_t>(sc.system.armLinkCount());
  sc.torque_limits.assign(n, std::nullopt);
  if (node->is_array()) {
    const std::vector<double> v = t.numbers("torque_limit", {n}, {}, kLimitTorque);
    for (std::size_t k = 0; k < n; ++k) sc.torque_limits[k] = v[k];
  } else if (const toml::table* table = node->as_table()) {
    const LocatedTable sub = *t.table("torque_limit");
    for (const auto& [key, value] : *table) {
      const std::string name(key.str());
      const int k = jointOfKey(sub, name, sc.system);
      if (sc.torque_limits[static_cast<std::size_t>(k)])
        sub.fail(name, "gives joint " + std::to_string(k + 2) + "'s limit a second time");
      sc.torque_limits[static_cast<std::size_t>(k)] = sub.number(name, 0, kLimitTorque);
    }
  } else {
    const double v = t.number("torque_limit", 0, kLimitTorque);
    sc.torque_limits.assign(n, v);
  }
}

}  // namespace spacearm::scenario
