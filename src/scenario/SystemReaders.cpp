// The [system], [estimate] and [initial] tables: the arm as bodies or a URDF file, the
// controller's model of it, and the state it starts in.
#include "scenario/SystemReaders.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/JoinedText.h"
#include "model/RigidInertia.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/LimitReaders.h"
#include "scenario/ScenarioLimits.h"
#include "scenario/UrdfArm.h"

namespace spacearm::scenario {

namespace {

Eigen::Matrix3d readInertia(const LocatedTable& t, const std::string& key,
                            const Eigen::Matrix3d& dflt) {
  if (!t.has(key)) return dflt;
  // A scalar is the isotropic reading of Table 4; 3 values are principal moments; 6 add products.
  if (!t.isArray(key))
    return model::isotropicInertia(t.number(key, 1, positiveUpTo(kMaxInertia, "kg m^2")));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  const auto v = t.numbers(key, {3, 6}, {}, closed(-kMaxInertia, kMaxInertia, "kg m^2"));
  I.diagonal() << v[0], v[1], v[2];
  if (v.size() == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  return I;
}

Eigen::Vector3d normalizedOnce(const Eigen::Vector3d& v) {
  return std::abs(v.norm() - 1) <= kUnitNormSlack ? v : v.normalized();
}

// A joint axis: any direction, normalised; its norm must be far from 0 so the direction is sure.
Eigen::Vector3d readAxis(const LocatedTable& b) {
  const Eigen::Vector3d axis = b.vec3("axis", Eigen::Vector3d::UnitZ(), closed(-1e6, 1e6));
  if (axis.norm() == 0) b.fail("axis", "must not be the zero vector");
  if (!(axis.norm() >= 1e-6))
    b.fail("axis", "must have a norm of at least 1e-6 (got " + shortText(axis.norm()) + ")");
  return normalizedOnce(axis);
}

// [system.bus]: the spacecraft the URDF's root link is mounted on.
UrdfBus readBus(const LocatedTable& t) {
  t.allowOnly({"mass", "inertia", "com", "xyz", "rpy"});
  if (!t.has("mass")) t.fail(t.where(), t.qualified("mass"), "the bus needs its mass (kg)");
  if (!t.has("inertia"))
    t.fail(t.where(), t.qualified("inertia"),
           "the bus needs its inertia about its centre of mass (kg m^2, bus axes)");
  const NumberRange length = closed(-kMaxLength, kMaxLength, "m");
  UrdfBus bus;
  bus.mass = t.number("mass", 0, positiveUpTo(kMaxMass, "kg"));
  bus.inertia = readInertia(t, "inertia", Eigen::Matrix3d::Zero());
  const std::string problem = model::inertiaProblem(bus.inertia);
  if (!problem.empty()) t.fail("inertia", problem);
  bus.com = t.vec3("com", Eigen::Vector3d::Zero(), length);
  bus.xyz = t.vec3("xyz", Eigen::Vector3d::Zero(), length);
  bus.rpy = t.vec3("rpy", Eigen::Vector3d::Zero(), kAnyAngle);
  return bus;
}

// `tip`, `lock` and [X.bus], which cut a URDF tree into the chain.
UrdfArmOptions readUrdfOptions(const LocatedTable& sys) {
  UrdfArmOptions o;
  o.tip = sys.string("tip", "");
  if (sys.has("tip") && o.tip.empty()) sys.fail("tip", "must name a link of the URDF file");
  // A list of joints held at their zero, or a table of joints and the values they are held at.
  if (const toml::node* lock = sys.node("lock"); lock && lock->is_table()) {
    const LocatedTable held = *sys.table("lock");
    for (const auto& [key, value] : *lock->as_table()) {
      const std::string name(key.str());
      o.lock.push_back(name);
      o.lock_at[name] = held.number(name, 0, closed(-kMaxAngle, kMaxAngle, "rad or m"));
    }
  } else {
    o.lock = sys.strings("lock", 0, {});
  }
  if (const auto bus = sys.table("bus")) o.bus = readBus(*bus);
  return o;
}

// Joint names call joints in [[reference]] and the like: each must be one joint's.
void checkJointNames(const std::vector<LocatedTable>& bodies,
                     const model::ManipulatorParameters& p) {
  for (std::size_t k = 0; k < p.joint_names.size(); ++k) {
    const std::string& name = p.joint_names[k];
    const LocatedTable& b = bodies[k + 1];
    const std::string key = b.has("joint_name") ? "joint_name" : "name";
    if (name.empty()) continue;
    for (std::size_t j = 0; j < k; ++j)
      if (p.joint_names[j] == name)
        b.fail(key, "joint name \"" + name + "\" is already joint " + std::to_string(j + 2) +
                        "'s: each joint's name must be its own");
  }
}

// The [[X.body]] array of a table: the base first, then each arm link.
model::ManipulatorParameters readBodies(const LocatedTable& sys) {
  const auto bodies = sys.tables("body");
  if (bodies.size() < 2)
    sys.fail(sys.where(), sys.qualified("body"),
             "needs the base and at least one arm link ([[system.body]] twice or more)");
  if (bodies.size() > kMaxArmLinks + 1)
    sys.fail(bodies[kMaxArmLinks + 1].where(), sys.qualified("body"),
             "at most " + std::to_string(kMaxArmLinks) + " arm links (got " +
                 std::to_string(bodies.size() - 1) + ")");
  const NumberRange length = closed(-kMaxLength, kMaxLength, "m");
  model::ManipulatorParameters p;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const LocatedTable& b = bodies[i];
    if (i == 0)
      b.allowOnly({"name", "mass", "inertia", "R"});
    else
      b.allowOnly({"name", "joint_name", "mass", "inertia", "L", "R", "axis", "effort", "lower",
                   "upper", "velocity"});
    model::BodyParameters body;
    body.name = b.string("name", "");
    // The joint into an arm link is called by `joint_name`, else by the link's own `name`.
    if (i > 0) p.joint_names.push_back(b.string("joint_name", body.name));
    body.mass = b.number("mass", body.mass, positiveUpTo(kMaxMass, "kg"));
    body.inertia = readInertia(b, "inertia", body.inertia);
    body.L = b.vec3("L", Eigen::Vector3d::Zero(), length);
    body.R = b.vec3("R", Eigen::Vector3d::Zero(), length);
    p.bodies.push_back(body);
    if (i > 0) p.joint_axes.push_back(readAxis(b));
    if (i > 0) p.joint_limits.push_back(readJointLimits(b));
    // Inertia must be that of a rigid body; the location is the inertia key, or the body.
    const std::string problem = model::inertiaProblem(body.inertia);
    if (!problem.empty()) b.fail("inertia", problem);
  }
  checkJointNames(bodies, p);
  const bool limited = std::any_of(p.joint_limits.begin(), p.joint_limits.end(),
                                   [](const model::JointLimits& l) { return l.any(); });
  if (!limited) p.joint_limits.clear();  // none given: as a system without limits
  return p;
}

model::ManipulatorParameters readUrdfWith(const LocatedTable& sys,
                                          std::optional<Scenario::SourceFile>& file,
                                          const std::string& given, const UrdfArmLimits& limits,
                                          const UrdfArmOptions& options);

// The arm of a URDF file, its path relative to the scenario file. An embedded scenario's folder
// is assets/scenarios/ as shipped: a relative path "../robots/NAME.urdf" is the embedded robot
// of that name (so the same text works embedded and from the source tree), any other must be
// absolute. A mistake of the file as a whole is located at `urdf`; one inside it, in the file
// (at the path from the working folder).
model::ManipulatorParameters readUrdf(const LocatedTable& sys,
                                      std::optional<Scenario::SourceFile>& file) {
  const std::string given = sys.string("urdf", "");
  if (given.empty()) sys.fail("urdf", "must name a URDF file");
  if (given.find('\0') != std::string::npos)
    sys.fail("urdf", "a file name cannot hold a NUL character");
  UrdfArmLimits limits;
  limits.max_arm_links = kMaxArmLinks;
  limits.max_mass = kMaxMass;
  limits.max_inertia = kMaxInertia;
  limits.max_length = kMaxLength;
  const UrdfArmOptions options = readUrdfOptions(sys);
  try {
    return readUrdfWith(sys, file, given, limits, options);
  } catch (const UrdfOptionError& e) {
    sys.fail(e.key(), e.what());
  }
}

model::ManipulatorParameters readUrdfWith(const LocatedTable& sys,
                                          std::optional<Scenario::SourceFile>& file,
                                          const std::string& given, const UrdfArmLimits& limits,
                                          const UrdfArmOptions& options) {
  std::filesystem::path path(given);
  if (path.is_relative() && sys.file().rfind("embedded:", 0) == 0) {
    const std::filesystem::path shipped = path.lexically_normal();
    const EmbeddedRobot* robot =
        shipped.parent_path() == "../robots" && shipped.extension() == ".urdf"
            ? embeddedRobot(shipped.stem().string())
            : nullptr;
    if (!robot) {
      const std::string names = base::joined(embeddedRobots(), ", ", [](const EmbeddedRobot& r) {
        return "../robots/" + r.name + ".urdf";
      });
      sys.fail("urdf", "an embedded scenario names a shipped robot (" + names +
                           ") or an absolute path (got \"" + given + "\")");
    }
    file = Scenario::SourceFile{"embedded:robots/" + robot->name + ".urdf", robot->text};
    return parseUrdfArm(robot->text, file->source, limits, options);
  }
  if (path.is_relative()) path = std::filesystem::path(sys.file()).parent_path() / path;
  try {
    // Read once: the text parsed is the text the report hashes.
    std::string text = readUrdfFile(path.string(), limits);
    model::ManipulatorParameters arm = parseUrdfArm(text, path.string(), limits, options);
    file = Scenario::SourceFile{path.lexically_normal().string(), std::move(text)};
    return arm;
  } catch (const ScenarioError& e) {
    if (e.line() > 0) throw;
    // The file as the scenario names it: where to look is the scenario's folder.
    sys.fail("urdf", given + ": " + e.detail());
  }
}

// `tip`, `lock` and `bus` cut a URDF tree: bodies are a chain already.
void needsUrdf(const LocatedTable& t) {
  for (const char* key : {"tip", "lock", "bus"})
    if (t.has(key) && !t.has("urdf"))
      t.fail(key, "cuts a URDF tree into the arm: it needs `urdf` (the bodies of [[" +
                      t.qualified("body") + "]] are the chain already)");
}

}  // namespace

model::ManipulatorParameters readSystem(const LocatedTable& sys,
                                        std::optional<Scenario::SourceFile>& urdf) {
  sys.allowOnly({"name", "body", "urdf", "tip", "lock", "bus"});
  needsUrdf(sys);
  if (sys.has("urdf") && sys.has("body"))
    sys.fail("urdf", "the arm is given twice: `urdf` and [[system.body]] together (keep one)");
  if (sys.has("urdf") && sys.has("name"))
    sys.fail("name", "the URDF file names the robot (<robot name>): keep one");
  model::ManipulatorParameters p = sys.has("urdf") ? readUrdf(sys, urdf) : readBodies(sys);
  if (!sys.has("urdf")) p.name = sys.string("name", "");
  return p;
}

// The controller's estimate: its own bodies, and/or scale factors on the masses and inertias
// ("mapping uncertainties" of the paper).
// The controller's model: its own bodies (as [[estimate.body]] or a URDF file, like [system]),
// else the system's, then scaled.
model::ManipulatorParameters readEstimate(const LocatedTable& t,
                                          const model::ManipulatorParameters& p,
                                          std::optional<Scenario::SourceFile>& urdf) {
  t.allowOnly({"body", "urdf", "tip", "lock", "bus", "base_mass_scale", "base_inertia_scale",
               "link_mass_scale", "link_inertia_scale"});
  needsUrdf(t);
  if (t.has("urdf") && t.has("body"))
    t.fail("urdf", "the model is given twice: `urdf` and [[estimate.body]] together (keep one)");
  model::ManipulatorParameters e = t.has("urdf")   ? readUrdf(t, urdf)
                                   : t.has("body") ? readBodies(t)
                                                   : p;
  if (e.armLinkCount() != p.armLinkCount())
    t.fail(t.has("urdf") ? "urdf" : "body", "must have as many arm links as the system (" +
                                                std::to_string(p.armLinkCount()) + ", got " +
                                                std::to_string(e.armLinkCount()) + ")");
  const NumberRange scale = closed(1e-3, 1e3);
  const double bm = t.number("base_mass_scale", 1, scale),
               bi = t.number("base_inertia_scale", 1, scale),
               lm = t.number("link_mass_scale", 1, scale),
               li = t.number("link_inertia_scale", 1, scale);
  for (std::size_t i = 0; i < e.bodies.size(); ++i) {
    e.bodies[i].mass *= i == 0 ? bm : lm;
    e.bodies[i].inertia *= i == 0 ? bi : li;
  }
  return e;
}

void readInitial(const LocatedTable& init, int n, plant::InitialConditions& ic) {
  init.allowOnly({"q", "dq", "base_attitude", "base_angular_velocity"});
  const auto size = static_cast<std::size_t>(n);
  const auto q = init.numbers("q", {size}, std::vector<double>(size, 0.0), kAnyAngle);
  const auto dq = init.numbers("dq", {size}, std::vector<double>(size, 0.0), kAnyRate);
  ic.q = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
  ic.dq = Eigen::Map<const Eigen::VectorXd>(dq.data(), n);
  const auto a = init.numbers("base_attitude", {4}, {1, 0, 0, 0}, closed(-2, 2));
  const Eigen::Quaterniond qa(a[0], a[1], a[2], a[3]);
  // A unit quaternion, up to the rounding of its printed digits.
  if (!(std::abs(qa.norm() - 1) <= 1e-6))
    init.fail("base_attitude",
              "must be a unit quaternion [w, x, y, z] (norm within 1e-6 of 1; got norm " +
                  shortText(qa.norm()) + ")");
  ic.base_attitude = std::abs(qa.norm() - 1) <= kUnitNormSlack ? qa : qa.normalized();
  ic.base_angular_velocity = init.vec3("base_angular_velocity", Eigen::Vector3d::Zero(), kAnyRate);
}

}  // namespace spacearm::scenario
